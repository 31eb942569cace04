// Bvh::closest_point: a descent of the 4-wide tree, nearest box first, pruning boxes farther than
// the best point found so far.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/vec3.hpp>

#include "bvh_ray.hpp"
#include "skitter/core/math.hpp"
#include "skitter/physics/bvh.hpp"
#include "skitter/physics/closest_point.hpp"

namespace skitter::physics {

namespace {

// Squared distance in one fixed order of float operations, shared by boxes and triangles: with
// the point of a triangle inside that triangle's box (closest_point_on_triangle clamps it), each
// per-axis gap to the box is at most the gap to the point and rounding is monotonic, so a box's
// squared distance never exceeds that of any triangle in it, bit for bit. Pruning boxes strictly
// farther than the best is then exact.
inline float squared_length(float dx, float dy, float dz) {
  return (dx * dx + dy * dy) + dz * dz;
}

// Squared distances from p to the four child boxes of a node, and the mask of the lanes that are
// real children (empty lanes have an inverted box) no farther than best_d2.
template <typename NodeT>
int box_distances(const NodeT& node, const glm::vec3& p, float best_d2, float out_d2[4]) {
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps();
  __m128 sum = zero;
  __m128 real = _mm_castsi128_ps(_mm_set1_epi32(-1));
  for (int axis = 0; axis < 3; ++axis) {
    const __m128 lo = _mm_load_ps(node.bounds[axis]);
    const __m128 hi = _mm_load_ps(node.bounds[3 + axis]);
    const __m128 v = _mm_set1_ps(p[axis]);
    const __m128 gap = _mm_max_ps(_mm_max_ps(_mm_sub_ps(lo, v), _mm_sub_ps(v, hi)), zero);
    sum = _mm_add_ps(sum, _mm_mul_ps(gap, gap));
    real = _mm_and_ps(real, _mm_cmple_ps(lo, hi));
  }
  _mm_store_ps(out_d2, sum);
  return _mm_movemask_ps(_mm_and_ps(real, _mm_cmple_ps(sum, _mm_set1_ps(best_d2))));
#else
  int mask = 0;
  for (int lane = 0; lane < 4; ++lane) {
    float gap[3];
    bool real = true;
    for (int axis = 0; axis < 3; ++axis) {
      const float lo = node.bounds[axis][lane];
      const float hi = node.bounds[3 + axis][lane];
      gap[axis] = std::max(std::max(lo - p[axis], p[axis] - hi), 0.0f);
      real = real && lo <= hi;
    }
    // 0 + x is exact, so this is the SSE path's sum, lane for lane.
    out_d2[lane] = squared_length(gap[0], gap[1], gap[2]);
    if (real && out_d2[lane] <= best_d2) mask |= 1 << lane;
  }
  return mask;
#endif
}

}  // namespace

std::optional<ClosestPoint> Bvh::closest_point(const glm::vec3& p, float max_distance) const {
  if (nodes_.empty() || !core::is_finite(p)) return std::nullopt;
  if (std::isnan(max_distance) || max_distance < 0.0f) return std::nullopt;

  // Widened so that every squared distance whose square root rounds to <= max_distance is
  // visited; the exact test is on the distance at the end.
  constexpr float kLimitScale = 1.0f + 4.0f * std::numeric_limits<float>::epsilon();
  float best_d2 = max_distance * max_distance * kLimitScale;
  bool found = false;
  std::uint32_t best = 0;  // index in triangles_
  glm::vec3 best_point(0.0f);

  // Each visit pops one entry and pushes at most four, and the depth is at most kMaxDepth.
  struct Entry {
    std::uint32_t child;
    std::uint32_t count;  // > 0: a leaf's triangle count
    float d2;
  };
  std::array<Entry, 3 * kMaxDepth + 1> stack;
  std::size_t stack_size = 0;
  stack[stack_size++] = Entry{0, 0, 0.0f};

  while (stack_size > 0) {
    const Entry entry = stack[--stack_size];
    if (entry.d2 > best_d2) continue;
    if (entry.count > 0) {
      for (std::uint32_t i = entry.child, end = entry.child + entry.count; i < end; ++i) {
        const LeafTriangle& tri = triangles_[i];
        const glm::vec3 q = closest_point_on_triangle(p, tri.a, tri.b, tri.c);
        const float d2 = squared_length(p.x - q.x, p.y - q.y, p.z - q.z);
        if (d2 > best_d2) continue;
        // Equal distances: the lowest source index wins, whatever the visiting order.
        if (found && d2 == best_d2 && triangle_ids_[i] > triangle_ids_[best]) continue;
        best_d2 = d2;
        best = i;
        best_point = q;
        found = true;
      }
      continue;
    }
    const Node& node = nodes_[entry.child];
    alignas(16) float d2[4];
    const int mask = box_distances(node, p, best_d2, d2);
    // Push the children in reach, farthest first, so the nearest is popped next.
    Entry children[4];
    int child_count = 0;
    for (int lane = 0; lane < 4; ++lane) {
      if (!(mask & (1 << lane))) continue;
      const Entry e{node.child[lane], node.count[lane], d2[lane]};
#if defined(__SSE2__)
      // Bound by memory latency, as the ray casts are: start fetching every child to be visited.
      const char* next = e.count > 0 ? reinterpret_cast<const char*>(&triangles_[e.child])
                                     : reinterpret_cast<const char*>(&nodes_[e.child]);
      _mm_prefetch(next, _MM_HINT_T0);
      _mm_prefetch(next + 64, _MM_HINT_T0);
#endif
      int j = child_count++;
      while (j > 0 && children[j - 1].d2 < e.d2) {
        children[j] = children[j - 1];
        --j;
      }
      children[j] = e;
    }
    for (int i = 0; i < child_count; ++i) stack[stack_size++] = children[i];
  }

  if (!found) return std::nullopt;
  // Distances beyond about 1.8e19 overflow the float square to infinity.
  const float distance = std::sqrt(best_d2);
  if (!(distance <= max_distance)) return std::nullopt;
  const LeafTriangle& tri = triangles_[best];
  return ClosestPoint{best_point, detail::triangle_normal(tri.a, tri.b, tri.c), distance,
                      triangle_ids_[best]};
}

}  // namespace skitter::physics
