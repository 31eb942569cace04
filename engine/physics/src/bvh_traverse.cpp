// Bvh queries: ray preparation, the watertight ray/triangle test and the 4-wide traversal.

#include "skitter/physics/bvh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "bvh_ray.hpp"
#include "skitter/core/math.hpp"

namespace skitter::physics {

namespace {

// Directions below this length are "no direction": no hit.
constexpr float kMinDirectionLength = 1e-20f;

// A direction component this small is replaced by a signed tiny value before inverting, so the
// inverse is finite and the slab test never computes 0 * inf.
constexpr float kMinInverseComponent = 1e-20f;

}  // namespace

namespace {

// The watertight test's axis permutation: kz the dominant axis of the unit direction, (kx, ky) its
// cyclic successors, swapped when the direction along kz is negative so the winding is kept and
// det > 0 still means a front face.
void set_axes(const glm::vec3& dir, detail::PreparedRay* out) {
  const glm::vec3 a = glm::abs(dir);
  int kz = (a.x > a.y) ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
  int kx = (kz + 1) % 3;
  int ky = (kx + 1) % 3;
  if (dir[kz] < 0.0f) std::swap(kx, ky);
  out->kx = kx;
  out->ky = ky;
  out->kz = kz;
}

// The one non-zero component of a direction along a coordinate axis, or -1. Zeros of either sign
// count as zero.
int single_axis(const glm::vec3& d) {
  const bool zx = d.x == 0.0f;
  const bool zy = d.y == 0.0f;
  const bool zz = d.z == 0.0f;
  if (zy && zz && !zx) return 0;
  if (zx && zz && !zy) return 1;
  if (zx && zy && !zz) return 2;
  return -1;
}

}  // namespace

bool detail::prepare_ray(const Ray& ray, PreparedRay* out) {
  const int axis = single_axis(ray.direction);
  if (axis < 0) return prepare_ray_general(ray, out);
  if (!core::is_finite(ray.origin)) return false;
  if (std::isnan(ray.max_distance) || ray.max_distance < 0.0f) return false;
  const float c = ray.direction[axis];
  if (!std::isfinite(c) || !(std::fabs(c) > kMinDirectionLength)) return false;
  // What prepare_ray_general computes for such a direction, written out: the unit direction is
  // +-1 and signed zeros, the reciprocals +-1 and +-1 / kMinInverseComponent, the shears signed
  // zeros and +-1 (division by +-1 is exact, and IEEE division is symmetric in sign).
  constexpr float kHugeInverse = 1.0f / kMinInverseComponent;
  glm::vec3 dir(std::copysign(0.0f, ray.direction.x), std::copysign(0.0f, ray.direction.y),
                std::copysign(0.0f, ray.direction.z));
  dir[axis] = std::copysign(1.0f, c);
  out->origin = ray.origin;
  out->direction = dir;
  out->max_distance = ray.max_distance;
  for (int i = 0; i < 3; ++i) {
    out->inverse_direction[i] = i == axis ? dir[i] : std::copysign(kHugeInverse, dir[i]);
  }
  set_axes(dir, out);
  out->shear_x = dir[out->kx] * dir[axis];
  out->shear_y = dir[out->ky] * dir[axis];
  out->shear_z = dir[axis];
  return true;
}

bool detail::prepare_ray_general(const Ray& ray, PreparedRay* out) {
  if (!core::is_finite(ray.origin)) return false;
  if (std::isnan(ray.max_distance) || ray.max_distance < 0.0f) return false;
  // Scale by the largest component first, so huge finite directions normalise too.
  const glm::vec3 abs_dir = glm::abs(ray.direction);
  const float largest = std::max(abs_dir.x, std::max(abs_dir.y, abs_dir.z));
  if (!core::is_finite(ray.direction) || !(largest > kMinDirectionLength)) return false;
  const glm::vec3 dir = glm::normalize(ray.direction / largest);
  out->origin = ray.origin;
  out->direction = dir;
  out->max_distance = ray.max_distance;
  for (int axis = 0; axis < 3; ++axis) {
    const float d = std::fabs(dir[axis]) < kMinInverseComponent
                        ? std::copysign(kMinInverseComponent, dir[axis])
                        : dir[axis];
    out->inverse_direction[axis] = 1.0f / d;
  }
  set_axes(dir, out);
  out->shear_x = dir[out->kx] / dir[out->kz];
  out->shear_y = dir[out->ky] / dir[out->kz];
  out->shear_z = 1.0f / dir[out->kz];
  return true;
}

namespace {

using detail::PreparedRay;

// The traversal loop, compiled once per axis permutation of the watertight test so that the
// triangle test reads fixed components. It starts with `start` on the stack (the root, or see
// Bvh::traverse).
template <bool kAnyHit, int kX, int kY, int kZ, typename NodeT, typename TriangleT>
bool traverse_nodes(const NodeT* nodes, const TriangleT* triangles, const PreparedRay& r,
                    const detail::TraversalStart& start, bool hit_back_faces, float* io_best_t,
                    std::uint32_t* out_best_triangle) {
  float best_t = *io_best_t;
  bool found_any = false;
  const detail::SlabTester slabs(r);

  // Each visit pushes at most three entries and the depth is at most kMaxDepth.
  struct Entry {
    std::uint32_t child;
    std::uint32_t count;  // > 0: a leaf's triangle count
    float t_near;
  };
  std::array<Entry, 3 * Bvh::kMaxDepth + 1> stack;
  std::size_t stack_size = 0;
  stack[stack_size++] = Entry{start.child, start.count, start.t_near};

  while (stack_size > 0) {
    const Entry entry = stack[--stack_size];
    if (entry.t_near > best_t) continue;
    if (entry.count > 0) {
      for (std::uint32_t i = entry.child, end = entry.child + entry.count; i < end; ++i) {
        const TriangleT& tri = triangles[i];
        const float t =
            detail::intersect_triangle<kX, kY, kZ>(r, tri.a, tri.b, tri.c, best_t, hit_back_faces);
        if (t >= 0.0f) {
          if constexpr (kAnyHit) return true;
          best_t = t;
          *out_best_triangle = i;
          found_any = true;
        }
      }
      continue;
    }
    const NodeT& node = nodes[entry.child];
    alignas(16) float t_near[4];
    const int hit_mask = slabs.test(node, best_t, t_near);
    if (hit_mask == 0) continue;
    // Push the children hit, farthest first, so the nearest is popped next.
    Entry hits[4];
    int hit_count = 0;
    for (int lane = 0; lane < 4; ++lane) {
      if (!(hit_mask & (1 << lane))) continue;
      Entry e{node.child[lane], node.count[lane], t_near[lane]};
#if defined(__SSE2__)
      // Traversal is bound by memory latency: start fetching every child that will be visited.
      if (e.count > 0) {
        _mm_prefetch(reinterpret_cast<const char*>(triangles + e.child), _MM_HINT_T0);
        _mm_prefetch(reinterpret_cast<const char*>(triangles + e.child) + 64, _MM_HINT_T0);
      } else {
        _mm_prefetch(reinterpret_cast<const char*>(nodes + e.child), _MM_HINT_T0);
        _mm_prefetch(reinterpret_cast<const char*>(nodes + e.child) + 64, _MM_HINT_T0);
      }
#endif
      int j = hit_count++;
      while (j > 0 && hits[j - 1].t_near < e.t_near) {
        hits[j] = hits[j - 1];
        --j;
      }
      hits[j] = e;
    }
    for (int i = 0; i < hit_count; ++i) stack[stack_size++] = hits[i];
  }
  *io_best_t = best_t;
  return found_any;
}

}  // namespace

template <bool kAnyHit>
bool Bvh::traverse(const PreparedRay& r, const RayCastOptions& options,
                   const detail::TraversalStart& start, RayHit* out_hit) const {
  if (nodes_.empty()) return false;
  float best_t = r.max_distance;
  std::uint32_t best = 0;
  const Node* nodes = nodes_.data();
  const LeafTriangle* tris = triangles_.data();
  const bool back = options.hit_back_faces;
  const bool hit = detail::with_ray_axes(r, [&](auto kx, auto ky, auto kz) {
    return traverse_nodes<kAnyHit, decltype(kx)::value, decltype(ky)::value, decltype(kz)::value>(
        nodes, tris, r, start, back, &best_t, &best);
  });
  if (!hit || kAnyHit) return hit;
  const LeafTriangle& tri = triangles_[best];
  detail::make_hit(r, best_t, detail::triangle_normal(tri.a, tri.b, tri.c), triangle_ids_[best],
                   out_hit);
  return true;
}

template bool Bvh::traverse<false>(const PreparedRay&, const RayCastOptions&,
                                   const detail::TraversalStart&, RayHit*) const;
template bool Bvh::traverse<true>(const PreparedRay&, const RayCastOptions&,
                                  const detail::TraversalStart&, RayHit*) const;

std::optional<RayHit> Bvh::closest_hit(const Ray& ray, const RayCastOptions& options) const {
  PreparedRay r;
  if (!detail::prepare_ray(ray, &r)) return std::nullopt;
  RayHit hit;
  if (traverse<false>(r, options, detail::TraversalStart{}, &hit)) return hit;
  return std::nullopt;
}

bool Bvh::any_hit(const Ray& ray, const RayCastOptions& options) const {
  PreparedRay r;
  return detail::prepare_ray(ray, &r) &&
         traverse<true>(r, options, detail::TraversalStart{}, nullptr);
}

}  // namespace skitter::physics
