// Bvh::build: binned SAH over a binary tree, then collapsed into 4-wide nodes. The queries are in
// bvh_traverse.cpp.

#include "skitter/physics/bvh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace skitter::physics {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Node boxes are padded outward a little: a ray lying exactly in a box face (a downward ray along
// the terrain's border, whose zero direction components become tiny ones) stays inside the slab,
// and a flat box (zero height) still has a thickness.
constexpr float kBoxPadRelative = 8.0f * std::numeric_limits<float>::epsilon();
constexpr float kBoxPadAbsolute = 1e-6f;
inline float pad_down(float v) {
  return v - (std::fabs(v) * kBoxPadRelative + kBoxPadAbsolute);
}
inline float pad_up(float v) {
  return v + (std::fabs(v) * kBoxPadRelative + kBoxPadAbsolute);
}

// SAH costs, relative: one node traversal vs one triangle test.
constexpr float kTraversalCost = 1.0f;
constexpr float kTriangleCost = 1.0f;

struct PrimRef {
  glm::vec3 lo;
  std::uint32_t id;
  glm::vec3 hi;
  std::uint32_t pad;
};
static_assert(sizeof(PrimRef) == 32);

// Four floats, the last one ignored: box corners for the builder's inner loops, in SSE registers
// where available.
#if defined(__SSE2__)
struct F4 {
  __m128 v;
  static F4 splat(float x) { return F4{_mm_set1_ps(x)}; }
  static F4 make(float x, float y, float z) { return F4{_mm_set_ps(0.0f, z, y, x)}; }
  // The x, y, z of a PrimRef corner; the fourth lane (the id or padding) is cleared.
  static F4 load3(const glm::vec3* p) {
    const __m128 mask = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    return F4{_mm_and_ps(_mm_loadu_ps(&p->x), mask)};
  }
  float operator[](int i) const {
    alignas(16) float out[4];
    _mm_store_ps(out, v);
    return out[i];
  }
  friend F4 operator+(F4 a, F4 b) { return F4{_mm_add_ps(a.v, b.v)}; }
  friend F4 operator-(F4 a, F4 b) { return F4{_mm_sub_ps(a.v, b.v)}; }
  friend F4 operator*(F4 a, F4 b) { return F4{_mm_mul_ps(a.v, b.v)}; }
  friend F4 min(F4 a, F4 b) { return F4{_mm_min_ps(a.v, b.v)}; }
  friend F4 max(F4 a, F4 b) { return F4{_mm_max_ps(a.v, b.v)}; }
  // Truncation towards zero of each lane, clamped to [0, limit].
  void bins(float limit, std::int32_t out[4]) const {
    const __m128 clamped = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(limit));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_cvttps_epi32(clamped));
  }
};
#else
struct F4 {
  float v[4];
  static F4 splat(float x) { return F4{{x, x, x, x}}; }
  static F4 make(float x, float y, float z) { return F4{{x, y, z, 0.0f}}; }
  static F4 load3(const glm::vec3* p) { return F4{{p->x, p->y, p->z, 0.0f}}; }
  float operator[](int i) const { return v[i]; }
  template <typename Op>
  static F4 lanes(F4 a, F4 b, Op op) {
    return F4{{op(a.v[0], b.v[0]), op(a.v[1], b.v[1]), op(a.v[2], b.v[2]), op(a.v[3], b.v[3])}};
  }
  friend F4 operator+(F4 a, F4 b) {
    return lanes(a, b, [](float x, float y) { return x + y; });
  }
  friend F4 operator-(F4 a, F4 b) {
    return lanes(a, b, [](float x, float y) { return x - y; });
  }
  friend F4 operator*(F4 a, F4 b) {
    return lanes(a, b, [](float x, float y) { return x * y; });
  }
  friend F4 min(F4 a, F4 b) {
    return lanes(a, b, [](float x, float y) { return y < x ? y : x; });
  }
  friend F4 max(F4 a, F4 b) {
    return lanes(a, b, [](float x, float y) { return y > x ? y : x; });
  }
  void bins(float limit, std::int32_t out[4]) const {
    for (int i = 0; i < 4; ++i) out[i] = static_cast<std::int32_t>(std::clamp(v[i], 0.0f, limit));
  }
};
#endif

struct Box {
  F4 lo = F4::splat(kInfinity);
  F4 hi = F4::splat(-kInfinity);
  void grow(F4 p_lo, F4 p_hi) {
    lo = min(lo, p_lo);
    hi = max(hi, p_hi);
  }
  void grow(const Box& b) { grow(b.lo, b.hi); }
  float half_area() const {
    const F4 e = hi - lo;
    const float ex = e[0], ey = e[1], ez = e[2];
    return (ex < 0.0f) ? 0.0f : ex * ey + ey * ez + ez * ex;
  }
  glm::vec3 lo3() const { return glm::vec3(lo[0], lo[1], lo[2]); }
  glm::vec3 hi3() const { return glm::vec3(hi[0], hi[1], hi[2]); }
};

struct Bin {
  struct RawBox {
    F4 lo, hi;
  };
  RawBox bounds_raw;
  RawBox centroids_raw;  // bounds of (lo + hi), i.e. twice the centroids
  std::uint32_t count;
  void reset() {
    bounds_raw = centroids_raw = RawBox{F4::splat(kInfinity), F4::splat(-kInfinity)};
    count = 0;
  }
  void add(F4 lo, F4 hi, F4 c2) {
    bounds_raw.lo = min(bounds_raw.lo, lo);
    bounds_raw.hi = max(bounds_raw.hi, hi);
    centroids_raw.lo = min(centroids_raw.lo, c2);
    centroids_raw.hi = max(centroids_raw.hi, c2);
    ++count;
  }
  Box bounds() const { return Box{bounds_raw.lo, bounds_raw.hi}; }
  Box centroids() const { return Box{centroids_raw.lo, centroids_raw.hi}; }
};

struct BuildTask {
  std::uint32_t node;
  std::uint32_t begin;
  std::uint32_t end;
  std::uint32_t depth;
  Box bounds;
  Box centroids;
};

struct Split {
  int axis = -1;
  std::uint32_t bin = 0;  // primitives with bin index < bin go left
  float cost = kInfinity;
  Box left_bounds, right_bounds, left_centroids, right_centroids;
  float scale = 0.0f;     // bin scale on axis
  float last_bin = 0.0f;  // bin count - 1
};

// Bin indices of a (doubled) centroid on all three axes. The same function bins and partitions,
// so both always agree.
inline void bins_of(F4 centroid2, F4 lo, F4 scale, float last_bin, std::int32_t out[4]) {
  ((centroid2 - lo) * scale).bins(last_bin, out);
}

Split find_split(const PrimRef* prims, const BuildTask& task) {
  Split best;
  const std::uint32_t count_total = task.end - task.begin;
  // Small nodes get fewer bins: binning cost stays proportional to the primitives.
  const std::uint32_t bin_count = std::min(Bvh::kBinCount, std::max(2u, count_total));
  const float last_bin = static_cast<float>(bin_count - 1);
  const F4 extent = task.centroids.hi - task.centroids.lo;
  float scale_lanes[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (int axis = 0; axis < 3; ++axis) {
    // Slightly under bin_count / extent so the largest centroid lands in the last bin.
    if (extent[axis] > 0.0f) {
      scale_lanes[axis] = (static_cast<float>(bin_count) * (1.0f - 1e-6f)) / extent[axis];
    }
  }
  const F4 scale = F4::make(scale_lanes[0], scale_lanes[1], scale_lanes[2]);
  // Left uninitialised on purpose (Bin's members have no initialisers): only the bin_count bins in
  // use are reset, which matters for the many small nodes.
  static_assert(std::is_trivially_default_constructible_v<Bin>);
  std::array<std::array<Bin, Bvh::kBinCount>, 3> bins;
  for (auto& axis_bins : bins) {
    for (std::uint32_t k = 0; k < bin_count; ++k) axis_bins[k].reset();
  }
  for (std::uint32_t i = task.begin; i < task.end; ++i) {
    const PrimRef& p = prims[i];
    const F4 lo = F4::load3(&p.lo);
    const F4 hi = F4::load3(&p.hi);
    const F4 c2 = lo + hi;
    std::int32_t k[4];
    bins_of(c2, task.centroids.lo, scale, last_bin, k);
    for (int axis = 0; axis < 3; ++axis) {
      bins[axis][k[axis]].add(lo, hi, c2);
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!(extent[axis] > 0.0f)) continue;
    const auto& b = bins[axis];
    // Right-to-left sweep: cost of everything from bin k to the end.
    std::array<float, Bvh::kBinCount> right_cost{};
    Box acc;
    std::uint32_t count = 0;
    for (std::uint32_t k = bin_count - 1; k > 0; --k) {
      acc.grow(b[k].bounds());
      count += b[k].count;
      right_cost[k] = acc.half_area() * static_cast<float>(count);
    }
    Box left;
    count = 0;
    for (std::uint32_t k = 1; k < bin_count; ++k) {
      left.grow(b[k - 1].bounds());
      count += b[k - 1].count;
      const float cost = left.half_area() * static_cast<float>(count) + right_cost[k];
      if (count > 0 && count < count_total && cost < best.cost) {
        best.cost = cost;
        best.axis = axis;
        best.bin = k;
        best.scale = scale_lanes[axis];
        best.last_bin = last_bin;
      }
    }
  }
  if (best.axis >= 0) {
    const auto& b = bins[best.axis];
    for (std::uint32_t k = 0; k < bin_count; ++k) {
      if (k < best.bin) {
        best.left_bounds.grow(b[k].bounds());
        best.left_centroids.grow(b[k].centroids());
      } else {
        best.right_bounds.grow(b[k].bounds());
        best.right_centroids.grow(b[k].centroids());
      }
    }
  }
  return best;
}

Box bounds_of(const PrimRef* prims, std::uint32_t begin, std::uint32_t end, Box* out_centroids) {
  Box bounds, centroids;
  for (std::uint32_t i = begin; i < end; ++i) {
    const F4 lo = F4::load3(&prims[i].lo);
    const F4 hi = F4::load3(&prims[i].hi);
    bounds.grow(lo, hi);
    centroids.grow(lo + hi, lo + hi);
  }
  *out_centroids = centroids;
  return bounds;
}

}  // namespace

namespace {

// The binary tree the SAH build makes. Inner: count == 0, children at first and first + 1.
// Leaf: triangles [first, first + count).
struct BinaryNode {
  float min[3];
  std::uint32_t first;
  float max[3];
  std::uint32_t count;
};

float half_area(const BinaryNode& n) {
  const float ex = n.max[0] - n.min[0], ey = n.max[1] - n.min[1], ez = n.max[2] - n.min[2];
  return ex * ey + ey * ez + ez * ex;
}

// Turns the binary subtree at `root` into 4-wide node `index` of `out` and its descendants: each
// 4-wide node takes the binary node's children and keeps opening the largest inner one until it has
// four. Returns the depth of the 4-wide subtree. Empty slots get an inverted box (min +inf, max
// -inf) that no ray enters.
template <typename NodeT>
std::size_t collapse(const std::vector<BinaryNode>& binary, std::uint32_t root, std::uint32_t index,
                     std::vector<NodeT>* out) {
  std::array<std::uint32_t, 4> slots{};
  std::uint32_t used = 0;
  if (binary[root].count > 0) {
    slots[used++] = root;  // a tree that is a single leaf
  } else {
    slots[used++] = binary[root].first;
    slots[used++] = binary[root].first + 1;
    while (used < 4) {
      int widest = -1;
      float widest_area = -1.0f;
      for (std::uint32_t i = 0; i < used; ++i) {
        const BinaryNode& n = binary[slots[i]];
        if (n.count == 0 && half_area(n) > widest_area) {
          widest_area = half_area(n);
          widest = static_cast<int>(i);
        }
      }
      if (widest < 0) break;
      const std::uint32_t opened = slots[widest];
      slots[widest] = binary[opened].first;
      slots[used++] = binary[opened].first + 1;
    }
  }
  {
    NodeT& node = (*out)[index];
    for (int lane = 0; lane < 4; ++lane) {
      for (int axis = 0; axis < 3; ++axis) {
        node.bounds[axis][lane] = kInfinity;
        node.bounds[3 + axis][lane] = -kInfinity;
      }
      node.child[lane] = 0;
      node.count[lane] = 0;
    }
  }
  // The inner children are allocated side by side, so siblings share cache lines and pages.
  auto next = static_cast<std::uint32_t>(out->size());
  for (std::uint32_t lane = 0; lane < used; ++lane) {
    const BinaryNode& n = binary[slots[lane]];
    NodeT& node = (*out)[index];
    for (int axis = 0; axis < 3; ++axis) {
      node.bounds[axis][lane] = n.min[axis];
      node.bounds[3 + axis][lane] = n.max[axis];
    }
    node.child[lane] = n.count > 0 ? n.first : next++;
    node.count[lane] = n.count;
  }
  out->resize(next);  // invalidates references into out
  std::size_t depth = 1;
  for (std::uint32_t lane = 0; lane < used; ++lane) {
    if (binary[slots[lane]].count > 0) continue;
    const std::uint32_t child = (*out)[index].child[lane];
    depth = std::max(depth, 1 + collapse(binary, slots[lane], child, out));
  }
  return depth;
}

}  // namespace

Bvh Bvh::build(const TriangleMesh& mesh) {
  static_assert(sizeof(BinaryNode) == 32, "binary build nodes are meant to be 32 bytes");
  static_assert(sizeof(Node) == 128, "4-wide nodes are meant to be 128 bytes (two cache lines)");
  mesh.validate();
  Bvh bvh;
  const std::size_t triangle_count = mesh.triangle_count();

  std::vector<PrimRef> prims;
  prims.reserve(triangle_count);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const glm::vec3& a = mesh.positions[mesh.indices[3 * t + 0]];
    const glm::vec3& b = mesh.positions[mesh.indices[3 * t + 1]];
    const glm::vec3& c = mesh.positions[mesh.indices[3 * t + 2]];
    // Zero-area triangles are never hit: leave them out. In double, like the hit normal, so every
    // triangle in the tree has a normal of non-zero length.
    const glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
    if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0) continue;
    prims.push_back(PrimRef{glm::min(a, glm::min(b, c)), static_cast<std::uint32_t>(t),
                            glm::max(a, glm::max(b, c)), 0});
  }
  if (prims.empty()) return bvh;

  const auto prim_count = static_cast<std::uint32_t>(prims.size());
  std::vector<BinaryNode> binary;
  binary.reserve(2 * static_cast<std::size_t>(prim_count));
  binary.push_back(BinaryNode{});

  // Depth-first with an explicit stack: the stack holds at most one pending sibling per level.
  std::array<BuildTask, kMaxDepth + 1> stack;
  std::size_t stack_size = 0;
  Box root_bounds;
  {
    BuildTask root{0, 0, prim_count, 1, {}, {}};
    root.bounds = bounds_of(prims.data(), 0, prim_count, &root.centroids);
    root_bounds = root.bounds;
    stack[stack_size++] = root;
  }
  std::size_t max_depth = 0;
  while (stack_size > 0) {
    const BuildTask task = stack[--stack_size];
    max_depth = std::max<std::size_t>(max_depth, task.depth);
    BinaryNode& node = binary[task.node];
    for (int axis = 0; axis < 3; ++axis) {
      node.min[axis] = pad_down(task.bounds.lo[axis]);
      node.max[axis] = pad_up(task.bounds.hi[axis]);
    }
    const std::uint32_t count = task.end - task.begin;
    Split split;
    if (count > kMaxLeafTriangles && task.depth < kMaxDepth) split = find_split(prims.data(), task);
    const float leaf_cost = kTriangleCost * static_cast<float>(count);
    const float split_cost =
        kTraversalCost + kTriangleCost * split.cost / std::max(task.bounds.half_area(), 1e-30f);
    const bool make_leaf =
        split.axis < 0 || (count <= kMaxLeafTriangles && leaf_cost <= split_cost);
    if (make_leaf) {
      node.first = task.begin;
      node.count = count;
      continue;
    }
    // Partition the range by the split bin; the bins already hold both children's bounds.
    const int axis = split.axis;
    float scale_lanes[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    scale_lanes[axis] = split.scale;
    const F4 scale = F4::make(scale_lanes[0], scale_lanes[1], scale_lanes[2]);
    const F4 lo = task.centroids.lo;
    const auto goes_left = [&](const PrimRef& p) {
      std::int32_t k[4];
      bins_of(F4::load3(&p.lo) + F4::load3(&p.hi), lo, scale, split.last_bin, k);
      return static_cast<std::uint32_t>(k[axis]) < split.bin;
    };
    PrimRef* mid = std::partition(prims.data() + task.begin, prims.data() + task.end, goes_left);
    const auto middle = static_cast<std::uint32_t>(mid - prims.data());
    const auto left = static_cast<std::uint32_t>(binary.size());
    node.first = left;
    node.count = 0;
    binary.push_back(BinaryNode{});  // invalidates `node`
    binary.push_back(BinaryNode{});
    stack[stack_size++] = BuildTask{
        left + 1, middle, task.end, task.depth + 1, split.right_bounds, split.right_centroids};
    stack[stack_size++] = BuildTask{left,           task.begin,        middle,
                                    task.depth + 1, split.left_bounds, split.left_centroids};
  }
  (void)max_depth;
  bvh.nodes_.reserve(binary.size() / 2 + 1);
  bvh.nodes_.resize(1);
  bvh.depth_ = collapse(binary, 0, 0, &bvh.nodes_);
  bvh.bounds_ = Aabb{root_bounds.lo3(), root_bounds.hi3()};

  bvh.triangles_.reserve(prims.size());
  bvh.triangle_ids_.reserve(prims.size());
  for (const PrimRef& p : prims) {
    bvh.triangles_.push_back(LeafTriangle{mesh.positions[mesh.indices[3 * p.id + 0]],
                                          mesh.positions[mesh.indices[3 * p.id + 1]],
                                          mesh.positions[mesh.indices[3 * p.id + 2]]});
    bvh.triangle_ids_.push_back(p.id);
  }
  return bvh;
}

}  // namespace skitter::physics
