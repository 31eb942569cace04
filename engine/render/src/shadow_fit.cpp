#include "shadow_fit.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

namespace skitter::render::detail {

void Box3::add(const glm::vec3& p) {
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

void Box3::add_transformed(const Box3& box, const glm::mat4& transform) {
  if (box.empty()) return;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                      (corner & 4) ? box.hi.z : box.lo.z);
    add(glm::vec3(transform * glm::vec4(p, 1.0f)));
  }
}

Box3 intersect(const Box3& a, const Box3& b) {
  return {glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)};
}

glm::mat4 light_rotation(const glm::vec3& direction) {
  // Any fixed reference not parallel to the light gives a basis that only turns with the sun.
  const glm::vec3 reference =
      std::abs(direction.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 x = glm::normalize(glm::cross(reference, direction));
  const glm::vec3 y = glm::cross(direction, x);
  glm::mat4 m(1.0f);
  for (int i = 0; i < 3; ++i) {  // rows x, y, direction (glm is column-major: m[column][row])
    m[i][0] = x[i];
    m[i][1] = y[i];
    m[i][2] = direction[i];
  }
  return m;
}

Box3 frustum_bounds(const glm::mat4& to_box, const Camera& camera, float distance) {
  const glm::mat4 inverse = glm::inverse(camera.projection * camera.view);
  auto world_at = [&](float x, float y, float z) {
    const glm::vec4 p = inverse * glm::vec4(x, y, z, 1.0f);
    return glm::vec3(p) / p.w;
  };
  auto depth_of = [&](const glm::vec3& p) { return -(camera.view * glm::vec4(p, 1.0f)).z; };
  Box3 box;
  for (int corner = 0; corner < 4; ++corner) {
    const float x = (corner & 1) ? 1.0f : -1.0f, y = (corner & 2) ? 1.0f : -1.0f;
    const glm::vec3 near = world_at(x, y, 0.0f), far = world_at(x, y, 1.0f);
    // View depth is linear along the edge from the near to the far corner.
    const float dn = depth_of(near), df = depth_of(far);
    const float t = df > dn ? std::clamp((distance - dn) / (df - dn), 0.0f, 1.0f) : 1.0f;
    box.add(glm::vec3(to_box * glm::vec4(near, 1.0f)));
    box.add(glm::vec3(to_box * glm::vec4(near + t * (far - near), 1.0f)));
  }
  return box;
}

ShadowFit fit_shadow_map(const glm::mat4& light_rotation, const Box3& casters,
                         const Box3& receivers, std::uint32_t size) {
  ShadowFit fit;
  if (casters.empty() || receivers.empty()) return fit;
  const float x_lo = std::max(casters.lo.x, receivers.lo.x);
  const float x_hi = std::min(casters.hi.x, receivers.hi.x);
  const float y_lo = std::max(casters.lo.y, receivers.lo.y);
  const float y_hi = std::min(casters.hi.y, receivers.hi.y);
  if (!(x_lo < x_hi && y_lo < y_hi)) return fit;
  const float texels = float(size);
  const float extent = std::max(x_hi - x_lo, y_hi - y_lo) * texels / (texels - 2.0f);
  const float side = std::exp2(std::ceil(std::log2(extent)));
  const float texel = side / texels;
  const float x0 = std::floor(x_lo / texel) * texel;
  const float y0 = std::floor(y_lo / texel) * texel;
  // Depth over the casters: a receiver nearer the sun than every caster is lit (clamped to 0), one
  // past them all compares as the far end.
  const float pad = 0.01f * (casters.hi.z - casters.lo.z) + 1e-3f;
  const float z0 = casters.lo.z - pad, z1 = casters.hi.z + pad;
  glm::mat4 projection(1.0f);
  projection[0][0] = 2.0f / side;
  projection[1][1] = 2.0f / side;
  projection[2][2] = 1.0f / (z1 - z0);
  projection[3][0] = -2.0f * x0 / side - 1.0f;
  projection[3][1] = -2.0f * y0 / side - 1.0f;
  projection[3][2] = -z0 / (z1 - z0);
  fit.valid = true;
  fit.view_projection = projection * light_rotation;
  fit.texel_metres = texel;
  fit.region = {{x0, y0, z0}, {x0 + side, y0 + side, z1}};
  return fit;
}

}  // namespace skitter::render::detail
