#include "skitter/physics/bvh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "skitter/core/math.hpp"

namespace skitter::physics {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Slab distances are widened by a few ulps so that float rounding cannot make a ray that grazes a
// box face (a ray along a flat terrain's edge, say) miss the box while it hits a triangle inside.
constexpr float kSlabFarScale = 1.0f + 4.0f * std::numeric_limits<float>::epsilon();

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

// Directions below this length are "no direction": no hit.
constexpr float kMinDirectionLength = 1e-20f;

// A direction component this small is replaced by a signed tiny value before inverting, so the
// inverse is finite and the slab test never computes 0 * inf.
constexpr float kMinInverseComponent = 1e-20f;

// SAH costs, relative: one node traversal vs one triangle test.
constexpr float kTraversalCost = 1.0f;
constexpr float kTriangleCost = 1.0f;

struct PrimRef {
  glm::vec3 lo;
  std::uint32_t id;
  glm::vec3 hi;
  std::uint32_t pad;
};

struct Box {
  glm::vec3 lo{kInfinity};
  glm::vec3 hi{-kInfinity};
  void grow(const glm::vec3& p_lo, const glm::vec3& p_hi) {
    lo = glm::min(lo, p_lo);
    hi = glm::max(hi, p_hi);
  }
  void grow(const Box& b) { grow(b.lo, b.hi); }
  float half_area() const {
    const glm::vec3 e = hi - lo;
    return (e.x < 0.0f) ? 0.0f : e.x * e.y + e.y * e.z + e.z * e.x;
  }
};

struct Bin {
  Box bounds;
  Box centroids;  // bounds of (lo + hi), i.e. twice the centroids
  std::uint32_t count = 0;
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
  std::uint32_t left_count = 0;
  float scale = 0.0f;  // bin scale on axis
};

// The bin of a (doubled) centroid coordinate; the same function bins and partitions, so both
// always agree.
inline std::uint32_t bin_of(float centroid2, float lo, float scale) {
  const float f = (centroid2 - lo) * scale;
  const auto k = static_cast<std::int32_t>(f);
  return static_cast<std::uint32_t>(
      std::clamp(k, 0, static_cast<std::int32_t>(Bvh::kBinCount) - 1));
}

Split find_split(const PrimRef* prims, const BuildTask& task) {
  Split best;
  const glm::vec3 extent = task.centroids.hi - task.centroids.lo;
  std::array<std::array<Bin, Bvh::kBinCount>, 3> bins{};
  glm::vec3 scale(0.0f);
  for (int axis = 0; axis < 3; ++axis) {
    // Slightly under kBinCount / extent so the largest centroid lands in the last bin.
    if (extent[axis] > 0.0f) scale[axis] = (Bvh::kBinCount * (1.0f - 1e-6f)) / extent[axis];
  }
  for (std::uint32_t i = task.begin; i < task.end; ++i) {
    const PrimRef& p = prims[i];
    const glm::vec3 c2 = p.lo + p.hi;
    for (int axis = 0; axis < 3; ++axis) {
      Bin& bin = bins[axis][bin_of(c2[axis], task.centroids.lo[axis], scale[axis])];
      bin.bounds.grow(p.lo, p.hi);
      bin.centroids.grow(c2, c2);
      ++bin.count;
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!(extent[axis] > 0.0f)) continue;
    const auto& b = bins[axis];
    // Right-to-left sweep: cost of everything from bin k to the end.
    std::array<float, Bvh::kBinCount> right_cost{};
    Box acc;
    std::uint32_t count = 0;
    for (std::uint32_t k = Bvh::kBinCount - 1; k > 0; --k) {
      acc.grow(b[k].bounds);
      count += b[k].count;
      right_cost[k] = acc.half_area() * static_cast<float>(count);
    }
    Box left;
    count = 0;
    for (std::uint32_t k = 1; k < Bvh::kBinCount; ++k) {
      left.grow(b[k - 1].bounds);
      count += b[k - 1].count;
      const float cost = left.half_area() * static_cast<float>(count) + right_cost[k];
      if (count > 0 && count < task.end - task.begin && cost < best.cost) {
        best.cost = cost;
        best.axis = axis;
        best.bin = k;
        best.scale = scale[axis];
      }
    }
  }
  if (best.axis >= 0) {
    const auto& b = bins[best.axis];
    for (std::uint32_t k = 0; k < Bvh::kBinCount; ++k) {
      if (k < best.bin) {
        best.left_bounds.grow(b[k].bounds);
        best.left_centroids.grow(b[k].centroids);
        best.left_count += b[k].count;
      } else {
        best.right_bounds.grow(b[k].bounds);
        best.right_centroids.grow(b[k].centroids);
      }
    }
  }
  return best;
}

Box bounds_of(const PrimRef* prims, std::uint32_t begin, std::uint32_t end, Box* out_centroids) {
  Box bounds, centroids;
  for (std::uint32_t i = begin; i < end; ++i) {
    bounds.grow(prims[i].lo, prims[i].hi);
    const glm::vec3 c2 = prims[i].lo + prims[i].hi;
    centroids.grow(c2, c2);
  }
  *out_centroids = centroids;
  return bounds;
}

// Everything a query needs about its ray, computed once.
struct PreparedRay {
  glm::vec3 origin;
  glm::vec3 direction;
  glm::vec3 inverse_direction;
  float max_distance;
  // Watertight test (Woop, Benthin, Wald 2013): axis permutation and shear.
  int kx, ky, kz;
  float shear_x, shear_y, shear_z;
};

bool prepare(const Ray& ray, PreparedRay* out) {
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
  const glm::vec3 a = glm::abs(dir);
  int kz = (a.x > a.y) ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
  int kx = (kz + 1) % 3;
  int ky = (kx + 1) % 3;
  if (dir[kz] < 0.0f) std::swap(kx, ky);  // keeps the winding, so det > 0 means a front face
  out->kx = kx;
  out->ky = ky;
  out->kz = kz;
  out->shear_x = dir[kx] / dir[kz];
  out->shear_y = dir[ky] / dir[kz];
  out->shear_z = 1.0f / dir[kz];
  return true;
}

// Watertight ray/triangle test. Returns the distance in [0, t_max] or a negative value on a miss.
// Edges are inclusive (u, v or w exactly 0 counts as inside); exact zeros are recomputed in double
// precision, as the paper does, so a ray through a shared edge is decided consistently.
inline float intersect_triangle(const PreparedRay& r, const glm::vec3& a, const glm::vec3& b,
                                const glm::vec3& c, float t_max, bool hit_back_faces) {
  const glm::vec3 pa = a - r.origin;
  const glm::vec3 pb = b - r.origin;
  const glm::vec3 pc = c - r.origin;
  const float ax = pa[r.kx] - r.shear_x * pa[r.kz];
  const float ay = pa[r.ky] - r.shear_y * pa[r.kz];
  const float bx = pb[r.kx] - r.shear_x * pb[r.kz];
  const float by = pb[r.ky] - r.shear_y * pb[r.kz];
  const float cx = pc[r.kx] - r.shear_x * pc[r.kz];
  const float cy = pc[r.ky] - r.shear_y * pc[r.kz];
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
  const float az = r.shear_z * pa[r.kz];
  const float bz = r.shear_z * pb[r.kz];
  const float cz = r.shear_z * pc[r.kz];
  const float t_scaled = u * az + v * bz + w * cz;
  if (det > 0.0f) {
    if (t_scaled < 0.0f || t_scaled > t_max * det) return -1.0f;
  } else {
    if (t_scaled > 0.0f || t_scaled < t_max * det) return -1.0f;
  }
  const float t = t_scaled / det;
  return t <= t_max ? t : -1.0f;
}

// Entry distance of the ray into the node's box, or +inf when it misses it within [0, t_max].
template <typename NodeT>
inline float intersect_box(const PreparedRay& r, const NodeT& node, float t_max) {
  const float tx0 = (node.min[0] - r.origin.x) * r.inverse_direction.x;
  const float tx1 = (node.max[0] - r.origin.x) * r.inverse_direction.x;
  const float ty0 = (node.min[1] - r.origin.y) * r.inverse_direction.y;
  const float ty1 = (node.max[1] - r.origin.y) * r.inverse_direction.y;
  const float tz0 = (node.min[2] - r.origin.z) * r.inverse_direction.z;
  const float tz1 = (node.max[2] - r.origin.z) * r.inverse_direction.z;
  const float t_near = std::max(std::max(std::min(tx0, tx1), std::min(ty0, ty1)),
                                std::max(std::min(tz0, tz1), 0.0f));
  const float t_far = std::min(std::min(std::max(tx0, tx1), std::max(ty0, ty1)),
                               std::min(std::max(tz0, tz1), t_max)) *
                      kSlabFarScale;
  return t_near <= t_far ? t_near : kInfinity;
}

}  // namespace

Bvh Bvh::build(const TriangleMesh& mesh) {
  static_assert(sizeof(Node) == 32, "BVH nodes are meant to be 32 bytes");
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
    if (!(glm::length(n) > 0.0)) continue;
    prims.push_back(PrimRef{glm::min(a, glm::min(b, c)), static_cast<std::uint32_t>(t),
                            glm::max(a, glm::max(b, c)), 0});
  }
  if (prims.empty()) return bvh;

  const auto prim_count = static_cast<std::uint32_t>(prims.size());
  bvh.nodes_.reserve(2 * static_cast<std::size_t>(prim_count));
  bvh.nodes_.push_back(Node{});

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
    Node& node = bvh.nodes_[task.node];
    for (int axis = 0; axis < 3; ++axis) {
      node.min[axis] = pad_down(task.bounds.lo[axis]);
      node.max[axis] = pad_up(task.bounds.hi[axis]);
    }
    const std::uint32_t count = task.end - task.begin;
    Split split;
    if (count > 1 && task.depth < kMaxDepth) split = find_split(prims.data(), task);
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
    const float lo = task.centroids.lo[axis];
    const float scale = split.scale;
    PrimRef* mid = std::partition(
        prims.data() + task.begin, prims.data() + task.end,
        [&](const PrimRef& p) { return bin_of(p.lo[axis] + p.hi[axis], lo, scale) < split.bin; });
    const auto middle = static_cast<std::uint32_t>(mid - prims.data());
    const auto left = static_cast<std::uint32_t>(bvh.nodes_.size());
    node.first = left;
    node.count = 0;
    bvh.nodes_.push_back(Node{});  // invalidates `node`
    bvh.nodes_.push_back(Node{});
    stack[stack_size++] = BuildTask{
        left + 1, middle, task.end, task.depth + 1, split.right_bounds, split.right_centroids};
    stack[stack_size++] = BuildTask{left,           task.begin,        middle,
                                    task.depth + 1, split.left_bounds, split.left_centroids};
  }
  bvh.depth_ = max_depth;
  bvh.bounds_ = Aabb{root_bounds.lo, root_bounds.hi};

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

template <bool kAnyHit>
bool Bvh::traverse(const Ray& ray, const RayCastOptions& options, RayHit* out_hit) const {
  if (nodes_.empty()) return false;
  PreparedRay r;
  if (!prepare(ray, &r)) return false;

  float best_t = r.max_distance;
  std::uint32_t best_triangle = std::numeric_limits<std::uint32_t>::max();

  struct Entry {
    std::uint32_t node;
    float t_near;
  };
  std::array<Entry, kMaxDepth> stack;
  std::size_t stack_size = 0;

  if (intersect_box(r, nodes_[0], best_t) == kInfinity) return false;
  std::uint32_t current = 0;
  for (;;) {
    const Node& node = nodes_[current];
    if (node.count > 0) {
      for (std::uint32_t i = node.first, end = node.first + node.count; i < end; ++i) {
        const LeafTriangle& tri = triangles_[i];
        const float t = intersect_triangle(r, tri.a, tri.b, tri.c, best_t, options.hit_back_faces);
        if (t >= 0.0f) {
          if constexpr (kAnyHit) return true;
          best_t = t;
          best_triangle = i;
        }
      }
    } else {
      std::uint32_t near_child = node.first;
      std::uint32_t far_child = node.first + 1;
      float t_near = intersect_box(r, nodes_[near_child], best_t);
      float t_far = intersect_box(r, nodes_[far_child], best_t);
      if (t_far < t_near) {
        std::swap(near_child, far_child);
        std::swap(t_near, t_far);
      }
      if (t_near != kInfinity) {
        if (t_far != kInfinity) stack[stack_size++] = Entry{far_child, t_far};
        current = near_child;
        continue;
      }
    }
    // Pop the next subtree that can still hold a closer hit.
    bool found = false;
    while (stack_size > 0) {
      const Entry e = stack[--stack_size];
      if (e.t_near <= best_t) {
        current = e.node;
        found = true;
        break;
      }
    }
    if (!found) break;
  }
  if (best_triangle == std::numeric_limits<std::uint32_t>::max()) return false;
  const LeafTriangle& tri = triangles_[best_triangle];
  out_hit->distance = best_t;
  out_hit->point = r.origin + best_t * r.direction;
  // In double: the cross product of a huge (but valid) triangle would overflow in float.
  const glm::dvec3 normal =
      glm::cross(glm::dvec3(tri.b) - glm::dvec3(tri.a), glm::dvec3(tri.c) - glm::dvec3(tri.a));
  out_hit->normal = glm::vec3(normal / glm::length(normal));
  out_hit->triangle = triangle_ids_[best_triangle];
  return true;
}

std::optional<RayHit> Bvh::closest_hit(const Ray& ray, const RayCastOptions& options) const {
  RayHit hit;
  if (traverse<false>(ray, options, &hit)) return hit;
  return std::nullopt;
}

bool Bvh::any_hit(const Ray& ray, const RayCastOptions& options) const {
  return traverse<true>(ray, options, nullptr);
}

}  // namespace skitter::physics
