#include "skitter/physics/heightfield_grid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "bvh_ray.hpp"

namespace skitter::physics {

namespace {

// How much the footprint is widened, in cells, so that rounding in origin + t * direction cannot
// leave out the cell whose edge the hit lies on; and the relative widening of the height slab.
constexpr float kCellPadding = 1e-3f;
constexpr float kSlabPadding = 1e-5f;

// The ray's parameter interval inside [lo, hi] along one axis, intersected with [*t0, *t1]. Only
// needs to contain the true interval: the padding absorbs rounding, and a direction component of
// 0 (whose inverse prepare_ray makes a huge finite value) still gives a correct, if loose, bound.
void clip_to_slab(float origin, float direction, float inverse_direction, float lo, float hi,
                  float* t0, float* t1) {
  if (direction == 0.0f && (origin < lo || origin > hi)) {
    *t1 = -1.0f;  // parallel and outside: empty
    return;
  }
  float ta = (lo - origin) * inverse_direction;
  float tb = (hi - origin) * inverse_direction;
  if (ta > tb) std::swap(ta, tb);
  *t0 = std::max(*t0, ta);
  *t1 = std::min(*t1, tb);
}

}  // namespace

HeightfieldGrid::HeightfieldGrid(const Heightfield& field)
    : cells_(field.cells_per_side()),
      min_x_(field.vertex_position(0, 0).x),
      min_z_(field.vertex_position(0, 0).z),
      cell_size_(field.cell_size()),
      inverse_cell_size_(1.0f / field.cell_size()),
      min_y_(field.min_height()),
      max_y_(field.max_height()) {
  const int side = field.vertices_per_side();
  vertices_.reserve(static_cast<std::size_t>(side) * side);
  for (int iz = 0; iz < side; ++iz) {
    for (int ix = 0; ix < side; ++ix) vertices_.push_back(field.vertex_position(ix, iz));
  }
}

std::uint32_t HeightfieldGrid::triangle_count() const {
  return 2u * static_cast<std::uint32_t>(cells_) * static_cast<std::uint32_t>(cells_);
}

HeightfieldGrid::Cast HeightfieldGrid::footprint(const detail::PreparedRay& r,
                                                 CellRange* out) const {
  const float size = cell_size_ * static_cast<float>(cells_);
  const float slab_pad = kSlabPadding * (1.0f + std::max(std::fabs(min_y_), std::fabs(max_y_)));
  const float edge_pad = kCellPadding * cell_size_;
  float t0 = 0.0f;
  float t1 = r.max_distance;
  clip_to_slab(r.origin.y, r.direction.y, r.inverse_direction.y, min_y_ - slab_pad,
               max_y_ + slab_pad, &t0, &t1);
  clip_to_slab(r.origin.x, r.direction.x, r.inverse_direction.x, min_x_ - edge_pad,
               min_x_ + size + edge_pad, &t0, &t1);
  clip_to_slab(r.origin.z, r.direction.z, r.inverse_direction.z, min_z_ - edge_pad,
               min_z_ + size + edge_pad, &t0, &t1);
  if (!(t0 <= t1)) return Cast::kMiss;
  if (!std::isfinite(t1)) return Cast::kTooLong;
  const float x0 = r.origin.x + t0 * r.direction.x;
  const float x1 = r.origin.x + t1 * r.direction.x;
  const float z0 = r.origin.z + t0 * r.direction.z;
  const float z1 = r.origin.z + t1 * r.direction.z;
  const float last_cell = static_cast<float>(cells_ - 1);
  const auto cell_of = [&](float v, float origin) {
    // Clamped before truncating, so truncation is floor. v is finite or infinite here, never NaN:
    // the ray is finite and t0 <= t1 are finite.
    const float u = (v - origin) * inverse_cell_size_;
    return u > 0.0f ? static_cast<int>(std::min(u, last_cell)) : 0;
  };
  out->ix0 = cell_of(std::min(x0, x1) - edge_pad, min_x_);
  out->ix1 = cell_of(std::max(x0, x1) + edge_pad, min_x_);
  out->iz0 = cell_of(std::min(z0, z1) - edge_pad, min_z_);
  out->iz1 = cell_of(std::max(z0, z1) + edge_pad, min_z_);
  const int count = (out->ix1 - out->ix0 + 1) * (out->iz1 - out->iz0 + 1);
  return count <= kMaxCells ? Cast::kHit : Cast::kTooLong;
}

template <bool kAnyHit>
HeightfieldGrid::Cast HeightfieldGrid::cast(const detail::PreparedRay& r,
                                            const RayCastOptions& options, RayHit* out_hit) const {
  CellRange cells;
  if (cells_ == 0) return Cast::kMiss;
  if (const Cast c = footprint(r, &cells); c != Cast::kHit) return c;
  const int side = cells_ + 1;
  const glm::vec3* v = vertices_.data();
  float best_t = r.max_distance;
  std::uint32_t best = 0;
  const glm::vec3* best_abc[3] = {nullptr, nullptr, nullptr};
  const bool back = options.hit_back_faces;
  const bool hit = detail::with_ray_axes(r, [&](auto kx, auto ky, auto kz) {
    constexpr int kX = decltype(kx)::value;
    constexpr int kY = decltype(ky)::value;
    constexpr int kZ = decltype(kz)::value;
    bool found = false;
    for (int iz = cells.iz0; iz <= cells.iz1; ++iz) {
      for (int ix = cells.ix0; ix <= cells.ix1; ++ix) {
        // The cell's halves as Heightfield::to_mesh() winds them: (v00, v01, v11), (v00, v11, v10).
        const std::size_t v00 = static_cast<std::size_t>(iz) * side + ix;
        const glm::vec3* corner[4] = {v + v00, v + v00 + side, v + v00 + side + 1, v + v00 + 1};
        const auto first = static_cast<std::uint32_t>(2 * (iz * cells_ + ix));
        for (int half = 0; half < 2; ++half) {
          const glm::vec3& a = *corner[0];
          const glm::vec3& b = *corner[1 + half];
          const glm::vec3& c = *corner[2 + half];
          const float t = detail::intersect_triangle<kX, kY, kZ>(r, a, b, c, best_t, back);
          if (t < 0.0f) continue;
          if constexpr (kAnyHit) return true;
          found = true;
          best_t = t;
          best = first + static_cast<std::uint32_t>(half);
          best_abc[0] = &a;
          best_abc[1] = &b;
          best_abc[2] = &c;
        }
      }
    }
    return found;
  });
  if (!hit) return Cast::kMiss;
  if constexpr (!kAnyHit) {
    detail::make_hit(r, best_t, detail::triangle_normal(*best_abc[0], *best_abc[1], *best_abc[2]),
                     best, out_hit);
  }
  return Cast::kHit;
}

HeightfieldGrid::Cast HeightfieldGrid::closest_hit(const detail::PreparedRay& ray,
                                                   const RayCastOptions& options,
                                                   RayHit* out_hit) const {
  return cast<false>(ray, options, out_hit);
}

HeightfieldGrid::Cast HeightfieldGrid::any_hit(const detail::PreparedRay& ray,
                                               const RayCastOptions& options) const {
  return cast<true>(ray, options, nullptr);
}

}  // namespace skitter::physics
