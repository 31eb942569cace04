#pragma once
// Hand-built test geometry: an axis rectangle, two triangles, wound to face a given normal.

#include <array>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::testing {

/// The rectangle corner, corner + u, corner + u + v, corner + v, facing `normal`.
inline void add_rect(physics::TriangleMesh& mesh, const glm::vec3& corner, const glm::vec3& u,
                     const glm::vec3& v, const glm::vec3& normal) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {corner, corner + u, corner + u + v, corner + v});
  const bool ccw = glm::dot(glm::cross(u, v), normal) > 0.0f;
  for (const std::uint32_t i : ccw ? std::array<std::uint32_t, 6>{0, 1, 2, 0, 2, 3}
                                   : std::array<std::uint32_t, 6>{0, 2, 1, 0, 3, 2}) {
    mesh.indices.push_back(base + i);
  }
}

}  // namespace skitter::testing
