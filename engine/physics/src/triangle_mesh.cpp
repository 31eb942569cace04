#include "skitter/physics/triangle_mesh.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "skitter/core/math.hpp"
#include "skitter/physics/error.hpp"

namespace skitter::physics {

void TriangleMesh::validate() const {
  if (indices.size() % 3 != 0) {
    throw Error("TriangleMesh: index count " + std::to_string(indices.size()) +
                " is not a multiple of 3");
  }
  if (positions.size() > std::size_t{0xffffffffu}) {
    throw Error("TriangleMesh: more than 2^32 - 1 positions");
  }
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!core::is_finite(positions[i])) {
      throw Error("TriangleMesh: position " + std::to_string(i) + " is not finite");
    }
  }
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= positions.size()) {
      throw Error("TriangleMesh: index " + std::to_string(i) + " (value " +
                  std::to_string(indices[i]) + ") is out of range for " +
                  std::to_string(positions.size()) + " positions");
    }
  }
}

void append_box(TriangleMesh& mesh, const glm::vec3& center, const glm::vec3& half_extents,
                float yaw_radians) {
  if (!core::is_finite(center)) throw Error("append_box: center is not finite");
  if (!core::is_finite(half_extents) || !(half_extents.x > 0.0f) || !(half_extents.y > 0.0f) ||
      !(half_extents.z > 0.0f)) {
    throw Error("append_box: half_extents must be finite and > 0");
  }
  if (!std::isfinite(yaw_radians)) throw Error("append_box: yaw is not finite");

  const float c = std::cos(yaw_radians);
  const float s = std::sin(yaw_radians);
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  // Corner i has x, y, z signs from bits 0, 1, 2 (set = +).
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 local((i & 1) ? half_extents.x : -half_extents.x,
                          (i & 2) ? half_extents.y : -half_extents.y,
                          (i & 4) ? half_extents.z : -half_extents.z);
    // Rotation about +Y (right-handed): x' = c x + s z, z' = -s x + c z.
    mesh.positions.emplace_back(center.x + c * local.x + s * local.z, center.y + local.y,
                                center.z - s * local.x + c * local.z);
  }
  // Each face as a quad, counter-clockwise seen from outside; split into (0,1,2) and (0,2,3).
  static constexpr std::uint32_t kFaces[6][4] = {
      {1, 3, 7, 5},  // +X
      {0, 4, 6, 2},  // -X
      {2, 6, 7, 3},  // +Y
      {0, 1, 5, 4},  // -Y
      {4, 5, 7, 6},  // +Z
      {0, 2, 3, 1},  // -Z
  };
  for (const auto& face : kFaces) {
    for (std::uint32_t corner : {face[0], face[1], face[2], face[0], face[2], face[3]}) {
      mesh.indices.push_back(base + corner);
    }
  }
}

}  // namespace skitter::physics
