#pragma once
// Internal to skitter::physics: a ray as the BVH queries use it and the ray/box slab test, shared
// by the single and the batched casts (bvh_traverse.cpp, bvh_batch.cpp) and the heightfield grid
// (heightfield_grid.cpp), so all of them compute the same bits for the same triangle.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/geometric.hpp>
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
// Directions along a coordinate axis (the legs' vertical probes) take a short path with the same
// bits as prepare_ray_general, the arithmetic for every direction.
bool prepare_ray(const Ray& ray, PreparedRay* out);
bool prepare_ray_general(const Ray& ray, PreparedRay* out);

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

// Watertight ray/triangle test. Returns the distance in [0, t_max] or a negative value on a miss.
// Edges are inclusive (u, v or w exactly 0 counts as inside); exact zeros are recomputed in double
// precision, as the paper does, so a ray through a shared edge is decided consistently.
template <int kX, int kY, int kZ>
inline float intersect_triangle(const PreparedRay& r, const glm::vec3& a, const glm::vec3& b,
                                const glm::vec3& c, float t_max, bool hit_back_faces) {
  const glm::vec3 pa = a - r.origin;
  const glm::vec3 pb = b - r.origin;
  const glm::vec3 pc = c - r.origin;
  const float ax = pa[kX] - r.shear_x * pa[kZ];
  const float ay = pa[kY] - r.shear_y * pa[kZ];
  const float bx = pb[kX] - r.shear_x * pb[kZ];
  const float by = pb[kY] - r.shear_y * pb[kZ];
  const float cx = pc[kX] - r.shear_x * pc[kZ];
  const float cy = pc[kY] - r.shear_y * pc[kZ];
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
  if (u == 0.0f || v == 0.0f || w == 0.0f) {
    u = static_cast<float>(static_cast<double>(cx) * by - static_cast<double>(cy) * bx);
    v = static_cast<float>(static_cast<double>(ax) * cy - static_cast<double>(ay) * cx);
    w = static_cast<float>(static_cast<double>(bx) * ay - static_cast<double>(by) * ax);
  }
  const bool any_negative = u < 0.0f || v < 0.0f || w < 0.0f;
  const bool any_positive = u > 0.0f || v > 0.0f || w > 0.0f;
  if (any_negative && any_positive) return -1.0f;
  const float det = u + v + w;
  if (det == 0.0f) return -1.0f;  // in the triangle's plane, or degenerate
  if (det < 0.0f && !hit_back_faces) return -1.0f;
  const float az = r.shear_z * pa[kZ];
  const float bz = r.shear_z * pb[kZ];
  const float cz = r.shear_z * pc[kZ];
  const float t_scaled = u * az + v * bz + w * cz;
  if (det > 0.0f) {
    if (t_scaled < 0.0f || t_scaled > t_max * det) return -1.0f;
  } else {
    if (t_scaled > 0.0f || t_scaled < t_max * det) return -1.0f;
  }
  const float t = t_scaled / det;
  return t <= t_max ? t : -1.0f;
}

// Calls f(integral_constant<kX>, integral_constant<kY>, integral_constant<kZ>) for the ray's axis
// permutation, so the triangle test inside f reads fixed components. (kx, ky) is the cyclic
// successor pair of kz, swapped when the direction along kz is negative.
template <typename F>
decltype(auto) with_ray_axes(const PreparedRay& r, F&& f) {
  using std::integral_constant;
  switch (r.kz * 2 + (r.kx == (r.kz + 1) % 3 ? 0 : 1)) {
    case 0:
      return f(integral_constant<int, 1>{}, integral_constant<int, 2>{},
               integral_constant<int, 0>{});
    case 1:
      return f(integral_constant<int, 2>{}, integral_constant<int, 1>{},
               integral_constant<int, 0>{});
    case 2:
      return f(integral_constant<int, 2>{}, integral_constant<int, 0>{},
               integral_constant<int, 1>{});
    case 3:
      return f(integral_constant<int, 0>{}, integral_constant<int, 2>{},
               integral_constant<int, 1>{});
    case 4:
      return f(integral_constant<int, 0>{}, integral_constant<int, 1>{},
               integral_constant<int, 2>{});
    default:
      return f(integral_constant<int, 1>{}, integral_constant<int, 0>{},
               integral_constant<int, 2>{});
  }
}

// The unit front-face normal of triangle (a, b, c); in double, since the cross product of a huge
// (but valid) triangle would overflow in float.
inline glm::vec3 triangle_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 normal =
      glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
  return glm::vec3(normal / glm::length(normal));
}

// Fills *out with the hit at distance t on a triangle, in place: callers write straight into their
// result, so no copy of a just-written RayHit stalls on store forwarding.
inline void make_hit(const PreparedRay& r, float t, const glm::vec3& normal, std::uint32_t triangle,
                     RayHit* out) {
  out->distance = t;
  out->point = r.origin + t * r.direction;
  out->normal = normal;
  out->triangle = triangle;
}

}  // namespace skitter::physics::detail
