#pragma once
/// @file
/// An indexed triangle mesh: the input of the BVH, and what the terrain generator produces.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "skitter/physics/error.hpp"

namespace skitter::physics {

/// An indexed triangle mesh: positions and three indices per triangle.
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  /// Three indices into positions per triangle. Counter-clockwise seen from the front side.
  std::vector<std::uint32_t> indices;

  std::size_t triangle_count() const { return indices.size() / 3; }

  /// Throws physics::Error naming the first problem found: an index count that is not a
  /// multiple of 3, an index out of range, or a non-finite position. Degenerate (zero-area)
  /// triangles are valid: queries simply never hit them.
  void validate() const;
};

/// Appends a closed box (8 vertices, 12 triangles, front faces outward) centred at `center`, with
/// half sizes `half_extents`, turned by `yaw_radians` about +Y. Throws physics::Error for a
/// non-finite argument or a half extent that is not > 0.
void append_box(TriangleMesh& mesh, const glm::vec3& center, const glm::vec3& half_extents,
                float yaw_radians);

}  // namespace skitter::physics
