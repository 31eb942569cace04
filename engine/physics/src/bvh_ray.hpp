#pragma once
// Internal to skitter::physics: a ray as the BVH queries use it and the ray/box slab test, shared
// by the single and the batched casts (bvh_traverse.cpp, bvh_batch.cpp) so both compute the same
// bits.

#include <algorithm>
#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/vec3.hpp>

#include "skitter/physics/ray.hpp"

namespace skitter::physics::detail {

// Slab distances are widened by a few ulps so that float rounding cannot make a ray that grazes a
// box face (a ray along a flat terrain's edge, say) miss the box while it hits a triangle inside.
inline constexpr float kSlabFarScale = 1.0f + 4.0f * std::numeric_limits<float>::epsilon();

// Everything a query needs about its ray, computed once.
struct PreparedRay {
  glm::vec3 origin;
  glm::vec3 direction;  // unit length
  glm::vec3 inverse_direction;
  float max_distance;
  // Watertight test (Woop, Benthin, Wald 2013): axis permutation and shear.
  int kx, ky, kz;
  float shear_x, shear_y, shear_z;
};

// Normalises the direction and precomputes the slab and watertight-test terms. False for a
// disabled ray (ray.hpp: non-finite origin or direction, zero or tiny direction, NaN or negative
// max_distance), which hits nothing.
bool prepare_ray(const Ray& ray, PreparedRay* out);

// Where a traversal starts: the node at `child` (count 0) or the leaf's triangles [child, child +
// count), entered at distance t_near. The default is the root.
struct TraversalStart {
  std::uint32_t child = 0;
  std::uint32_t count = 0;
  float t_near = 0.0f;
};

// The ray against four boxes in SoA form (a 4-wide node's children, or any struct with the same
// `float bounds[6][4]` rows: min x, y, z, max x, y, z): near and far planes picked by the sign of
// the direction, all four lanes in one SSE pass. Lane for lane the same arithmetic as the scalar
// fallback, so a box gives the same bits in any lane.
struct SlabTester {
  explicit SlabTester(const PreparedRay& ray)
      : r(ray),
        near_x(ray.inverse_direction.x >= 0.0f ? 0 : 3),
        near_y(ray.inverse_direction.y >= 0.0f ? 1 : 4),
        near_z(ray.inverse_direction.z >= 0.0f ? 2 : 5),
        far_x(3 - near_x),
        far_y(5 - near_y),
        far_z(7 - near_z)
#if defined(__SSE2__)
        ,
        ox(_mm_set1_ps(ray.origin.x)),
        oy(_mm_set1_ps(ray.origin.y)),
        oz(_mm_set1_ps(ray.origin.z)),
        ix(_mm_set1_ps(ray.inverse_direction.x)),
        iy(_mm_set1_ps(ray.inverse_direction.y)),
        iz(_mm_set1_ps(ray.inverse_direction.z)),
        far_scale(_mm_set1_ps(kSlabFarScale))
#endif
  {
  }

  // Bit `lane` is set when the ray enters that child's box within [0, best_t]; t_near gets the
  // entry distances.
  template <typename NodeT>
  int test(const NodeT& node, float best_t, float t_near[4]) const {
#if defined(__SSE2__)
    const __m128 tnx = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[near_x]), ox), ix);
    const __m128 tny = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[near_y]), oy), iy);
    const __m128 tnz = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[near_z]), oz), iz);
    const __m128 tfx = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[far_x]), ox), ix);
    const __m128 tfy = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[far_y]), oy), iy);
    const __m128 tfz = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.bounds[far_z]), oz), iz);
    const __m128 tn = _mm_max_ps(_mm_max_ps(tnx, tny), _mm_max_ps(tnz, _mm_setzero_ps()));
    const __m128 tf = _mm_mul_ps(
        _mm_min_ps(_mm_min_ps(tfx, tfy), _mm_min_ps(tfz, _mm_set1_ps(best_t))), far_scale);
    _mm_store_ps(t_near, tn);
    return _mm_movemask_ps(_mm_cmple_ps(tn, tf));
#else
    int hit_mask = 0;
    for (int lane = 0; lane < 4; ++lane) {
      const float tnx = (node.bounds[near_x][lane] - r.origin.x) * r.inverse_direction.x;
      const float tny = (node.bounds[near_y][lane] - r.origin.y) * r.inverse_direction.y;
      const float tnz = (node.bounds[near_z][lane] - r.origin.z) * r.inverse_direction.z;
      const float tfx = (node.bounds[far_x][lane] - r.origin.x) * r.inverse_direction.x;
      const float tfy = (node.bounds[far_y][lane] - r.origin.y) * r.inverse_direction.y;
      const float tfz = (node.bounds[far_z][lane] - r.origin.z) * r.inverse_direction.z;
      const float tn = std::max(std::max(tnx, tny), std::max(tnz, 0.0f));
      const float tf = std::min(std::min(tfx, tfy), std::min(tfz, best_t)) * kSlabFarScale;
      t_near[lane] = tn;
      if (tn <= tf) hit_mask |= 1 << lane;
    }
    return hit_mask;
#endif
  }

  const PreparedRay& r;
  const int near_x, near_y, near_z, far_x, far_y, far_z;
#if defined(__SSE2__)
  const __m128 ox, oy, oz, ix, iy, iz, far_scale;
#endif
};

}  // namespace skitter::physics::detail
