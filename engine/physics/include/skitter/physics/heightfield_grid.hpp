#pragma once
/// @file
/// A heightfield's cells as a ray-cast index, for MeshCollider.
///
/// A ray can only hit a heightfield triangle inside the cells under its XZ footprint: the part of
/// the ray between the field's lowest and highest vertex. For a short or steep ray, such as a
/// foothold probe, that is one cell (a few near a cell edge), found by arithmetic instead of a tree
/// descent. Those cells' triangles are tested with the BVH's watertight test on the same vertices,
/// so a hit has the same bits as the BVH's; only which of two triangles that share the hit edge is
/// reported may differ. Rays whose footprint covers more than kMaxCells cells are left to the BVH.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "skitter/physics/ray.hpp"
#include "skitter/physics/terrain.hpp"

namespace skitter::physics {

namespace detail {
struct PreparedRay;
}  // namespace detail

class MeshCollider;

/// The cells of a Heightfield and its vertices, as a ray-cast index (see the file comment).
class HeightfieldGrid {
 public:
  /// The most cells a ray's footprint may cover for the grid to answer it.
  static constexpr int kMaxCells = 16;

  /// Indexes nothing.
  HeightfieldGrid() = default;
  /// Copies the field's vertices, as Heightfield::to_mesh() places them.
  explicit HeightfieldGrid(const Heightfield& field);

  bool empty() const { return cells_ == 0; }
  int cells_per_side() const { return cells_; }
  /// The field's triangles: 2 * cells_per_side()^2, numbered as in Heightfield::to_mesh().
  std::uint32_t triangle_count() const;

 private:
  friend class MeshCollider;

  /// What a grid cast found: a hit, a miss, or that the ray is the BVH's to cast.
  enum class Cast { kMiss, kHit, kTooLong };

  /// The closest hit among the footprint's triangles; any_hit stops at the first.
  Cast closest_hit(const detail::PreparedRay& ray, const RayCastOptions& options,
                   RayHit* out_hit) const;
  Cast any_hit(const detail::PreparedRay& ray, const RayCastOptions& options) const;

  struct CellRange {
    int ix0, ix1, iz0, iz1;
  };
  /// The cells under the ray's footprint; kTooLong for more than kMaxCells, kMiss for none.
  Cast footprint(const detail::PreparedRay& ray, CellRange* out) const;
  template <bool kAnyHit>
  Cast cast(const detail::PreparedRay& ray, const RayCastOptions& options, RayHit* out_hit) const;

  std::vector<glm::vec3> vertices_;  ///< (cells + 1)^2, row-major from (-size/2, -size/2)
  int cells_ = 0;
  float min_x_ = 0.0f;
  float min_z_ = 0.0f;
  float cell_size_ = 0.0f;
  float inverse_cell_size_ = 0.0f;
  float min_y_ = 0.0f;
  float max_y_ = 0.0f;
};

}  // namespace skitter::physics
