#include "spider_texture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <stb_image_write.h>

#include "spider_mesh.hpp"

namespace skitter::spider_asset {
namespace {

using Colour = glm::vec3;  // 0..255

constexpr float kPi = 3.14159265358979f;

// Eye directions on the head's unit sphere (before the ellipsoid scaling), and their angular
// radii: two big front eyes and two smaller side eyes per side... mirrored left/right.
struct Eye {
  glm::vec3 direction;
  float radius;
};
std::array<Eye, 4> eyes() {
  return {Eye{glm::normalize(glm::vec3(0.30f, 0.32f, 0.90f)), 0.17f},
          Eye{glm::normalize(glm::vec3(-0.30f, 0.32f, 0.90f)), 0.17f},
          Eye{glm::normalize(glm::vec3(0.62f, 0.45f, 0.64f)), 0.10f},
          Eye{glm::normalize(glm::vec3(-0.62f, 0.45f, 0.64f)), 0.10f}};
}

// Where on the head's sphere (u, v) of the head region looks, and how far from the nearest eye
// centre, relative to that eye's radius (< 1 inside).
float eye_distance(float u, float v) {
  const glm::vec3 d = sphere_direction(u, v);
  float best = 1e9f;
  for (const Eye& eye : eyes()) {
    const float angle = std::acos(std::clamp(glm::dot(d, eye.direction), -1.0f, 1.0f));
    best = std::min(best, angle / eye.radius);
  }
  return best;
}

// Distance (in radians) from x to the nearest multiple of step.
float to_grid(float x, float step) {
  const float m = std::fmod(std::abs(x), step);
  return std::min(m, step - m);
}

Colour body_colour(float u, float v) {
  const glm::vec3 d = sphere_direction(u, v);
  const float theta = kPi * v;
  const float phi = 2.0f * kPi * (u - 0.5f);
  const Colour metal(72, 78, 90);
  const Colour seam(30, 33, 40);
  const Colour bevel(118, 126, 140);
  const Colour accent(224, 128, 36);
  Colour c = metal;
  // Spine stripe along the top, front to back.
  if (d.y > 0.25f && std::abs(d.x) < 0.07f) return accent;
  if (d.y > 0.25f && std::abs(d.x) < 0.09f) return seam;
  // Panels: meridians every 45 degrees and three parallels.
  const float meridian = to_grid(phi + kPi / 8.0f, kPi / 4.0f) * std::sin(theta);
  const float parallel = std::min(
      {std::abs(theta - 0.32f * kPi), std::abs(theta - 0.5f * kPi), std::abs(theta - 0.68f * kPi)});
  const float line = std::min(meridian, parallel);
  if (theta > 0.12f * kPi && theta < 0.88f * kPi) {
    if (line < 0.018f) return seam;
    if (line < 0.036f) c = bevel;
  }
  // Rivets near each panel corner.
  const float rivet_phi = to_grid(phi + kPi / 8.0f - 0.12f, kPi / 4.0f) * std::sin(theta);
  const float rivet_theta =
      std::min(std::abs(theta - 0.32f * kPi - 0.07f), std::abs(theta - 0.68f * kPi + 0.07f));
  if (rivet_phi * rivet_phi + rivet_theta * rivet_theta < 0.025f * 0.025f) return bevel;
  // A faint vertical shading band gives the panels some depth under flat lighting.
  c *= 0.9f + 0.1f * std::cos(8.0f * phi);
  return c;
}

Colour leg_colour(float u, float v) {
  const Colour metal(178, 184, 194);
  const Colour groove(104, 110, 120);
  const Colour accent(224, 128, 36);
  // Grooved rings along the leg, an accent band near the foot.
  const float ring = std::abs(std::fmod(v * 14.0f, 1.0f) - 0.5f);
  if (v > 0.86f && v < 0.9f) return accent;
  if (ring > 0.46f) return groove;
  // A darker stripe along the underside (u = 0.75 is the side away from the knee's arch).
  const float stripe = std::abs(u - 0.75f);
  if (stripe < 0.04f) return groove;
  return metal;
}

Colour head_colour(float u, float v, bool emissive) {
  const float e = eye_distance(u, v);
  const Colour glow(255, 48, 24);
  const Colour core(255, 190, 140);
  if (e < 0.35f) return core;
  if (e < 1.0f) return glow * (1.0f - 0.35f * (e - 0.35f));
  if (emissive) return Colour(0.0f);
  if (e < 1.25f) return Colour(12, 12, 16);  // eye socket rim
  const Colour shell(44, 48, 56);
  const glm::vec3 d = sphere_direction(u, v);
  // Mandible plates: a seam across the lower face.
  if (d.z > 0.3f && std::abs(d.y + 0.25f) < 0.04f) return Colour(24, 26, 30);
  return shell;
}

bool inside(const AtlasRegion& r, float u, float v) {
  return u >= r.u0 && u < r.u1 && v >= r.v0 && v < r.v1;
}

// Texture coordinates in [0, 1] inside a region, undoing spider_mesh's 4-texel margin.
void local_uv(const AtlasRegion& r, float u, float v, float& lu, float& lv) {
  constexpr float kMargin = 4.0f / 256.0f;
  lu = std::clamp((u - r.u0 - kMargin) / (r.u1 - r.u0 - 2.0f * kMargin), 0.0f, 1.0f);
  lv = std::clamp((v - r.v0 - kMargin) / (r.v1 - r.v0 - 2.0f * kMargin), 0.0f, 1.0f);
}

RgbImage paint(bool emissive) {
  RgbImage image;
  image.width = kTextureSize;
  image.height = kTextureSize;
  image.rgb.assign(static_cast<std::size_t>(kTextureSize * kTextureSize * 3), 0);
  for (int y = 0; y < kTextureSize; ++y) {
    for (int x = 0; x < kTextureSize; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / kTextureSize;
      const float v = (static_cast<float>(y) + 0.5f) / kTextureSize;
      float lu = 0.0f;
      float lv = 0.0f;
      Colour c(0.0f);
      if (inside(kBodyRegion, u, v)) {
        local_uv(kBodyRegion, u, v, lu, lv);
        if (!emissive) c = body_colour(lu, lv);
      } else if (inside(kLegRegion, u, v)) {
        local_uv(kLegRegion, u, v, lu, lv);
        if (!emissive) c = leg_colour(lu, lv);
      } else if (inside(kHeadRegion, u, v)) {
        local_uv(kHeadRegion, u, v, lu, lv);
        c = head_colour(lu, lv, emissive);
      }
      const auto i = static_cast<std::size_t>((y * kTextureSize + x) * 3);
      for (int k = 0; k < 3; ++k) {
        image.rgb[i + static_cast<std::size_t>(k)] =
            static_cast<std::uint8_t>(std::lround(std::clamp(c[k], 0.0f, 255.0f)));
      }
    }
  }
  return image;
}

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

RgbImage paint_base_colour() {
  return paint(false);
}
RgbImage paint_emissive() {
  return paint(true);
}

std::vector<std::uint8_t> encode_png(const RgbImage& image) {
  std::vector<std::uint8_t> png;
  if (stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 3, image.rgb.data(),
                             image.width * 3) == 0) {
    throw std::runtime_error("skitter-spider-gen: PNG encoding failed");
  }
  return png;
}

}  // namespace skitter::spider_asset
