// skitter-spider-preview: a tiny CPU rasteriser that draws the generated spider mesh to PNG, to
// look at the asset without a GPU. Draws the rest pose and a pose with leg 0 lifted (skinned on the
// CPU through compute_joint_globals and linear blend skinning), each from three views.
//   skitter-spider-preview [--legs N] --out FILE.png

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <stb_image_write.h>

#include "skitter/anim/leg_chain.hpp"
#include "skitter/anim/spider_rig.hpp"
#include "spider_mesh.hpp"
#include "spider_texture.hpp"

namespace {

using namespace skitter;

constexpr int kTile = 360;

struct Canvas {
  int width, height;
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
};

std::vector<spider_asset::SkinnedVertex> skin(const anim::SpiderRig& rig,
                                              const spider_asset::SpiderMesh& mesh,
                                              const anim::SpiderPose& pose) {
  std::array<glm::mat4, anim::kMaxRigJoints> globals{};
  std::array<glm::mat4, anim::kMaxRigJoints> matrices{};
  if (!anim::compute_joint_globals(rig, pose, globals) ||
      !anim::compute_skin_matrices(rig, globals, matrices)) {
    throw std::runtime_error("spider_preview: the pose cannot be skinned");
  }
  std::vector<spider_asset::SkinnedVertex> out = mesh.vertices;
  for (auto& v : out) {
    glm::mat4 m(0.0f);
    for (int k = 0; k < 4; ++k) m += v.weights[k] * matrices[v.joints[k]];
    v.position = glm::vec3(m * glm::vec4(v.position, 1.0f));
    v.normal = glm::normalize(glm::vec3(m * glm::vec4(v.normal, 0.0f)));
  }
  return out;
}

void draw(Canvas& canvas, int tile_x, int tile_y,
          const std::vector<spider_asset::SkinnedVertex>& vs,
          const std::vector<std::uint32_t>& indices, const spider_asset::RgbImage& texture,
          float azimuth, float elevation) {
  const glm::vec3 eye_dir(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                          std::cos(elevation) * std::cos(azimuth));
  const glm::mat4 view = glm::lookAt(eye_dir * 3.0f, glm::vec3(0, -0.1f, 0), glm::vec3(0, 1, 0));
  const float scale = kTile / 1.5f;  // 1.5 m across a tile
  const glm::vec3 light = glm::normalize(glm::vec3(0.4f, 1.0f, 0.6f));
  const auto project = [&](const glm::vec3& p) {
    const glm::vec3 v = glm::vec3(view * glm::vec4(p, 1.0f));
    return glm::vec3(tile_x * kTile + kTile / 2 + v.x * scale,
                     tile_y * kTile + kTile / 2 - v.y * scale, -v.z);
  };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const auto& a = vs[indices[t]];
    const auto& b = vs[indices[t + 1]];
    const auto& c = vs[indices[t + 2]];
    const glm::vec3 pa = project(a.position), pb = project(b.position), pc = project(c.position);
    const float area = (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
    if (area >= 0.0f) continue;  // back face (screen y points down)
    const int x0 =
        std::max(tile_x * kTile, static_cast<int>(std::floor(std::min({pa.x, pb.x, pc.x}))));
    const int x1 = std::min(tile_x * kTile + kTile - 1,
                            static_cast<int>(std::ceil(std::max({pa.x, pb.x, pc.x}))));
    const int y0 =
        std::max(tile_y * kTile, static_cast<int>(std::floor(std::min({pa.y, pb.y, pc.y}))));
    const int y1 = std::min(tile_y * kTile + kTile - 1,
                            static_cast<int>(std::ceil(std::max({pa.y, pb.y, pc.y}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const float px = x + 0.5f, py = y + 0.5f;
        const float w0 = ((pb.x - px) * (pc.y - py) - (pb.y - py) * (pc.x - px)) / area;
        const float w1 = ((pc.x - px) * (pa.y - py) - (pc.y - py) * (pa.x - px)) / area;
        const float w2 = 1.0f - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const float z = w0 * pa.z + w1 * pb.z + w2 * pc.z;
        const std::size_t i = static_cast<std::size_t>(y) * canvas.width + x;
        if (z >= canvas.depth[i]) continue;
        canvas.depth[i] = z;
        const glm::vec3 n = glm::normalize(w0 * a.normal + w1 * b.normal + w2 * c.normal);
        const glm::vec2 uv = w0 * a.uv + w1 * b.uv + w2 * c.uv;
        const int tx = std::clamp(static_cast<int>(uv.x * texture.width), 0, texture.width - 1);
        const int ty = std::clamp(static_cast<int>(uv.y * texture.height), 0, texture.height - 1);
        const float shade = 0.3f + 0.7f * std::max(0.0f, glm::dot(n, light));
        for (int k = 0; k < 3; ++k) {
          const float base =
              texture.rgb[(static_cast<std::size_t>(ty) * texture.width + tx) * 3 + k];
          canvas.rgb[i * 3 + k] = static_cast<std::uint8_t>(std::min(255.0f, base * shade));
        }
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  int legs = 4;
  std::string out = "spider_preview.png";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--legs") legs = std::atoi(argv[i + 1]);
    if (arg == "--out") out = argv[i + 1];
  }
  const anim::SpiderConfig config = anim::default_spider_config(legs);
  const anim::SpiderRig rig(config);
  const spider_asset::SpiderMesh mesh = spider_asset::build_spider_mesh(config, rig);
  const spider_asset::RgbImage texture = spider_asset::paint_base_colour();

  anim::SpiderPose rest = anim::rest_pose(config);
  anim::SpiderPose lifted = rest;
  {
    // Leg 0 mid-step: the foot raised and forward; leg 1 pulled in under the body.
    anim::LegChainJob job;
    job.layout = &config.legs[0];
    job.foot_target = config.legs[0].home_local + glm::vec3(0.0f, 0.18f, 0.12f);
    if (!job.Run()) throw std::runtime_error("spider_preview: leg 0 cannot be solved");
    lifted.legs[0] = job.output;
    job.layout = &config.legs[1];
    job.foot_target = config.legs[1].home_local * glm::vec3(0.6f, 1.0f, 0.6f);
    if (!job.Run()) throw std::runtime_error("spider_preview: leg 1 cannot be solved");
    lifted.legs[1] = job.output;
  }
  Canvas canvas{3 * kTile, 2 * kTile, {}, {}};
  canvas.rgb.assign(static_cast<std::size_t>(canvas.width * canvas.height * 3), 235);
  canvas.depth.assign(static_cast<std::size_t>(canvas.width * canvas.height),
                      std::numeric_limits<float>::infinity());
  const std::array<std::array<float, 2>, 3> views = {{{0.6f, 0.45f}, {0.0f, 0.05f}, {0.0f, 1.5f}}};
  const std::array<anim::SpiderPose, 2> poses = {rest, lifted};
  for (int row = 0; row < 2; ++row) {
    const auto vs = skin(rig, mesh, poses[row]);
    for (int col = 0; col < 3; ++col) {
      draw(canvas, col, row, vs, mesh.indices, texture, views[col][0], views[col][1]);
    }
  }
  stbi_write_png(out.c_str(), canvas.width, canvas.height, 3, canvas.rgb.data(), canvas.width * 3);
  std::printf("wrote %s (%zu vertices, %zu triangles)\n", out.c_str(), mesh.vertices.size(),
              mesh.indices.size() / 3);
  return 0;
}
