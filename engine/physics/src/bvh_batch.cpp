// Bvh::closest_hits: a batch of closest-hit casts whose coherent runs share the top of the descent.
//
// The batch is cut into runs of consecutive rays whose segments (origin to origin + max_distance *
// direction) lie close together, one creature's foothold probes typically. Each run is bounded by
// the padded box around its segments. Going down from the root while exactly one child box of a
// node overlaps that box gives a path that every ray of the run would take anyway: a child box the
// padded box misses is one no ray of the run can enter (the slab test's rounding is a few ulps of
// the distances, the pad is far larger). So each ray checks that it enters every box on the path,
// as a traversal from the root would, all of them at once (four levels per SSE pass, with the same
// slab arithmetic), and is traversed from the path's end. Its result is bit for bit the one
// closest_hit gives, since it is the same traversal less the nodes whose other children it skips.
//
// The runs of a block are descended together, level by level, each level prefetched while the
// other runs are worked on, and carried on below the shared path (prefetching whatever overlaps the
// run's box), so that the rays' traversals find their nodes and triangles in cache: the misses of
// different creatures overlap instead of following one another.
//
// What shares nothing goes the way closest_hit goes: disabled rays, unbounded rays (infinite
// max_distance), runs of a single ray, and all rays for a while after a block without any run of
// two, so that a batch of incoherent rays costs about what the single casts cost.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "bvh_ray.hpp"
#include "skitter/physics/bvh.hpp"
#include "skitter/physics/error.hpp"

namespace skitter::physics {

namespace {

// Rays are prepared and descended a block at a time: up to kBlockRays rays in up to kMaxRuns runs.
constexpr std::size_t kBlockRays = 64;
constexpr std::size_t kMaxRuns = 16;
// A run: up to kMaxRunRays consecutive rays whose segments fit in a box of at most
// kMaxRunExtentPerReach times their longest reach on each axis.
constexpr std::size_t kMaxRunRays = 16;
constexpr float kMaxRunExtentPerReach = 2.0f;
// Levels of the shared path kept (deeper ones are left to the rays' own traversals).
constexpr std::size_t kMaxPathLevels = 16;
// After a block that formed no run of two or more rays, this many rays are cast one by one, as
// closest_hit would, before runs are tried again: incoherent rays then pay little for the search.
constexpr std::size_t kDirectRaysAfterIncoherentBlock = 8 * kBlockRays;
// Below the shared path, at most this many overlapping inner nodes are prefetched per level.
constexpr std::size_t kMaxFrontier = 8;

// A run's box is padded by this much of its coordinates and reach, plus an absolute bit: far above
// the slab test's rounding (a few ulps of the distances), far below a node's size.
constexpr float kRunPadRelative = 1e-4f;
constexpr float kRunPadAbsolute = 1e-4f;

constexpr float kInfinity = std::numeric_limits<float>::infinity();

inline void prefetch(const void* p) {
#if defined(__SSE2__)
  _mm_prefetch(static_cast<const char*>(p), _MM_HINT_T0);
#else
  (void)p;
#endif
}

// Four boxes in the SoA rows of a 4-wide node, for SlabTester: the boxes of four path levels.
struct BoxQuad {
  alignas(16) float bounds[6][4];
};

// The lanes of `node` whose boxes overlap [lo, hi] (the inverted boxes of empty lanes never do).
template <typename NodeT>
unsigned overlapping_lanes(const NodeT& node, const glm::vec3& lo, const glm::vec3& hi) {
#if defined(__SSE2__)
  __m128 overlap = _mm_and_ps(_mm_cmple_ps(_mm_load_ps(node.bounds[0]), _mm_set1_ps(hi.x)),
                              _mm_cmpge_ps(_mm_load_ps(node.bounds[3]), _mm_set1_ps(lo.x)));
  overlap = _mm_and_ps(overlap, _mm_cmple_ps(_mm_load_ps(node.bounds[1]), _mm_set1_ps(hi.y)));
  overlap = _mm_and_ps(overlap, _mm_cmpge_ps(_mm_load_ps(node.bounds[4]), _mm_set1_ps(lo.y)));
  overlap = _mm_and_ps(overlap, _mm_cmple_ps(_mm_load_ps(node.bounds[2]), _mm_set1_ps(hi.z)));
  overlap = _mm_and_ps(overlap, _mm_cmpge_ps(_mm_load_ps(node.bounds[5]), _mm_set1_ps(lo.z)));
  return static_cast<unsigned>(_mm_movemask_ps(overlap));
#else
  unsigned mask = 0;
  for (int lane = 0; lane < 4; ++lane) {
    bool overlap = true;
    for (int axis = 0; axis < 3; ++axis) {
      overlap =
          overlap && node.bounds[axis][lane] <= hi[axis] && node.bounds[3 + axis][lane] >= lo[axis];
    }
    if (overlap) mask |= 1u << lane;
  }
  return mask;
#endif
}

// A run of consecutive bounded rays, its box, and its descent. Set up field by field (start_run,
// start_descent): the arrays are only read where written.
struct Run {
  std::size_t first;  // index in the block's list of deferred rays
  std::size_t count;
  glm::vec3 lo;  // box of the segments
  glm::vec3 hi;
  float reach;  // longest max_distance
  // The shared path: the box of the child taken on each level, four levels a quad, and where it
  // ends (the root when path_length is 0). `open` while it may still grow.
  std::array<BoxQuad, kMaxPathLevels / 4> path;
  std::size_t path_length;
  std::uint32_t end_child;
  std::uint32_t end_count;
  bool open;
  // Inner nodes overlapping the box on the next level, prefetched.
  std::array<std::uint32_t, kMaxFrontier> frontier;
  std::size_t frontier_size;
};

// Component-wise minimum and maximum, written so that they compile to minss and maxss: the rays'
// coordinates come in any order, and branches on them would mispredict.
inline glm::vec3 min3(const glm::vec3& a, const glm::vec3& b) {
  return glm::vec3(std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z));
}
inline glm::vec3 max3(const glm::vec3& a, const glm::vec3& b) {
  return glm::vec3(std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z));
}

// The box of a prepared ray's segment; false (and an empty box) when it is unbounded.
bool segment_box(const detail::PreparedRay& r, glm::vec3* out_lo, glm::vec3* out_hi) {
  if (!(r.max_distance < kInfinity)) {
    *out_lo = glm::vec3(kInfinity);
    *out_hi = glm::vec3(-kInfinity);
    return false;
  }
  const glm::vec3 end = r.origin + r.max_distance * r.direction;
  *out_lo = min3(r.origin, end);
  *out_hi = max3(r.origin, end);
  return true;
}

// A run of the one ray `first`, with its segment box.
void start_run(std::size_t first, const glm::vec3& lo, const glm::vec3& hi, float reach, Run* out) {
  out->first = first;
  out->count = 1;
  out->lo = lo;
  out->hi = hi;
  out->reach = reach;
}

// Whether segments of this reach spread over [lo, hi] are close enough to share a run.
bool compact(const glm::vec3& lo, const glm::vec3& hi, float reach) {
  const glm::vec3 extent = hi - lo;
  const float limit = kMaxRunExtentPerReach * reach;
  return extent.x <= limit && extent.y <= limit && extent.z <= limit;
}

// Pads the run's box and sets it up to descend from the root; false when it will not descend.
bool start_descent(Run* run) {
  run->path_length = 0;
  run->end_child = 0;
  run->end_count = 0;
  run->open = false;
  run->frontier_size = 0;
  const glm::vec3 magnitude = max3(glm::abs(run->lo), glm::abs(run->hi));
  const float size = std::max(magnitude.x, std::max(magnitude.y, magnitude.z));
  const float pad = kRunPadRelative * (size + run->reach) + kRunPadAbsolute;
  if (!std::isfinite(pad)) return false;
  run->lo -= pad;
  run->hi += pad;
  run->open = true;
  run->frontier[0] = 0;
  run->frontier_size = 1;
  return true;
}

// One level of a run's descent: opens the frontier nodes (prefetched the round before), extends
// the shared path while it is the only node and one lane of it overlaps, and prefetches whatever
// overlaps on the next level: inner nodes, or a leaf's triangles and their ids.
template <typename NodeT, typename TriangleT>
void descend_one_level(const NodeT* nodes, const TriangleT* triangles,
                       const std::uint32_t* triangle_ids, Run* run) {
  std::array<std::uint32_t, kMaxFrontier> next;
  std::size_t next_size = 0;
  for (std::size_t f = 0; f < run->frontier_size; ++f) {
    const NodeT& node = nodes[run->frontier[f]];
    const unsigned mask = overlapping_lanes(node, run->lo, run->hi);
    if (run->open) {
      run->open = false;
      if (mask != 0 && (mask & (mask - 1)) == 0 && run->path_length < kMaxPathLevels) {
        const int lane = std::countr_zero(mask);
        BoxQuad& quad = run->path[run->path_length / 4];
        for (int row = 0; row < 6; ++row) {
          quad.bounds[row][run->path_length % 4] = node.bounds[row][lane];
        }
        ++run->path_length;
        run->end_child = node.child[lane];
        run->end_count = node.count[lane];
        run->open = node.count[lane] == 0;  // a path ends at a leaf
      }
    }
    for (int lane = 0; lane < 4; ++lane) {
      if (!(mask & (1u << lane))) continue;
      const std::uint32_t child = node.child[lane];
      if (node.count[lane] > 0) {
        const char* first = reinterpret_cast<const char*>(triangles + child);
        const char* last = reinterpret_cast<const char*>(triangles + child + node.count[lane]) - 1;
        for (const char* p = first; p < last; p += 64) prefetch(p);
        prefetch(last);
        prefetch(triangle_ids + child);
      } else if (next_size < kMaxFrontier) {
        prefetch(nodes + child);
        prefetch(reinterpret_cast<const char*>(nodes + child) + 64);
        next[next_size++] = child;
      }
    }
  }
  run->frontier = next;
  run->frontier_size = next_size;
}

// Fills the path's unused lanes of its last quad with boxes every ray enters.
void close_path(Run* run) {
  if (run->path_length % 4 == 0) return;
  BoxQuad& quad = run->path[run->path_length / 4];
  for (std::size_t lane = run->path_length % 4; lane < 4; ++lane) {
    for (int row = 0; row < 3; ++row) {
      quad.bounds[row][lane] = -kInfinity;
      quad.bounds[3 + row][lane] = kInfinity;
    }
  }
}

// Whether the ray enters every box on the run's path within [0, max_distance], as a traversal
// from the root would check on its way down (slab test, then the popped entry's t_near against the
// best distance so far, which is still max_distance). Sets the distance at which it enters the
// last one.
bool enters_path(const detail::PreparedRay& r, const Run& run, float* out_t_near) {
  const detail::SlabTester slabs(r);
  alignas(16) float t_near[4];
  for (std::size_t level = 0; level < run.path_length; level += 4) {
    if (slabs.test(run.path[level / 4], r.max_distance, t_near) != 0xf) return false;
    for (int lane = 0; lane < 4; ++lane) {
      if (t_near[lane] > r.max_distance) return false;
    }
  }
  *out_t_near = t_near[(run.path_length - 1) % 4];
  return true;
}

}  // namespace

void Bvh::closest_hits(std::span<const Ray> rays, std::span<std::optional<RayHit>> out,
                       const RayCastOptions& options) const {
  if (out.size() != rays.size()) {
    throw Error("Bvh::closest_hits: out.size() != rays.size()");
  }
  if (nodes_.empty()) {
    std::fill(out.begin(), out.end(), std::nullopt);
    return;
  }
  const auto cast = [this, &options](const detail::PreparedRay& r, std::optional<RayHit>* out_hit) {
    RayHit hit;
    *out_hit = std::nullopt;
    if (traverse<false>(r, options, detail::TraversalStart{}, &hit)) *out_hit = hit;
  };
  std::array<detail::PreparedRay, kBlockRays> prepared;
  std::array<std::size_t, kBlockRays> deferred;  // the bounded rays of the block, by index
  std::array<Run, kMaxRuns> runs;
  std::size_t begin = 0;
  std::size_t direct = 0;
  while (begin < rays.size()) {
    if (direct > 0) {
      const std::size_t end = begin + std::min(direct, rays.size() - begin);
      for (; begin < end; ++begin) {
        detail::PreparedRay r;
        out[begin] = std::nullopt;
        if (detail::prepare_ray(rays[begin], &r)) cast(r, &out[begin]);
      }
      direct = 0;
      continue;
    }

    // Prepare a block of rays. Disabled and unbounded rays are done at once (nothing to share);
    // the others are deferred and cut into runs.
    const std::size_t limit = std::min(kBlockRays, rays.size() - begin);
    std::size_t block = 0;
    std::size_t deferred_count = 0;
    std::size_t run_count = 0;
    for (; block < limit; ++block) {
      // Prepared in the next free slot, kept there if deferred.
      detail::PreparedRay& r = prepared[deferred_count];
      std::optional<RayHit>& result = out[begin + block];
      if (!detail::prepare_ray(rays[begin + block], &r)) {
        result = std::nullopt;
        continue;
      }
      glm::vec3 lo, hi;
      if (!segment_box(r, &lo, &hi)) {
        cast(r, &result);
        continue;
      }
      if (run_count > 0 && runs[run_count - 1].count < kMaxRunRays) {
        Run& run = runs[run_count - 1];
        const glm::vec3 union_lo = min3(run.lo, lo), union_hi = max3(run.hi, hi);
        const float union_reach = std::max(run.reach, r.max_distance);
        if (compact(union_lo, union_hi, union_reach)) {
          run.lo = union_lo;
          run.hi = union_hi;
          run.reach = union_reach;
          ++run.count;
          deferred[deferred_count++] = block;
          continue;
        }
      }
      if (run_count > 0 && runs[run_count - 1].count == 1) {
        // A run of one ray shares nothing: cast it now, from the root, and take its slot.
        const std::size_t j = runs[--run_count].first;
        cast(prepared[j], &out[begin + deferred[j]]);
        prepared[j] = prepared[deferred_count];
        deferred_count = j;
      }
      if (run_count == kMaxRuns) break;  // the block ends before this ray
      start_run(deferred_count, lo, hi, prepared[deferred_count].max_distance, &runs[run_count++]);
      deferred[deferred_count++] = block;
    }
    if (run_count > 0 && runs[run_count - 1].count == 1) {
      const std::size_t j = runs[--run_count].first;
      cast(prepared[j], &out[begin + deferred[j]]);
    }
    if (run_count == 0) direct = kDirectRaysAfterIncoherentBlock;

    // Descend all runs level by level.
    std::size_t descending = 0;
    for (std::size_t k = 0; k < run_count; ++k) descending += start_descent(&runs[k]);
    while (descending > 0) {
      descending = 0;
      for (std::size_t k = 0; k < run_count; ++k) {
        if (runs[k].frontier_size == 0) continue;
        descend_one_level(nodes_.data(), triangles_.data(), triangle_ids_.data(), &runs[k]);
        descending += runs[k].frontier_size > 0;
      }
    }

    // Cast each run's rays from the end of its path.
    for (std::size_t k = 0; k < run_count; ++k) {
      Run& run = runs[k];
      close_path(&run);
      for (std::size_t j = run.first; j < run.first + run.count; ++j) {
        const detail::PreparedRay& r = prepared[j];
        std::optional<RayHit>& result = out[begin + deferred[j]];
        result = std::nullopt;
        detail::TraversalStart start;
        if (run.path_length > 0) {
          if (!enters_path(r, run, &start.t_near)) continue;  // it misses everything
          start.child = run.end_child;
          start.count = run.end_count;
        }
        RayHit hit;
        if (traverse<false>(r, options, start, &hit)) result = hit;
      }
    }
    begin += block;
  }
}

}  // namespace skitter::physics
