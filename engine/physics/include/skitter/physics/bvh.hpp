#pragma once
/// @file
/// A bounding volume hierarchy over a triangle mesh, for closest-hit and any-hit ray casts and
/// closest-point queries.
///
/// Built with a binned surface area heuristic (16 bins on each axis; leaves of up to 4 triangles,
/// more only where triangles cannot be told apart: equal centroids, or the depth cap) in
/// O(n log n) with no allocation per node, as a binary tree of 32-byte nodes; that tree is then
/// collapsed into 4-wide nodes (four child boxes in SoA form, tested in one SSE pass, children
/// visited nearest first, near/far slab planes picked by the sign of the ray direction). The
/// triangles are copied into leaf order, so the Bvh does not refer to the mesh after the build.
/// Queries are const, thread-safe, allocate nothing (a fixed traversal stack: the build caps the
/// depth) and use a watertight ray/triangle test (see ray.hpp for the hit rules). Degenerate
/// (zero-area) triangles are left out of the tree. A batch of coherent rays (closest_hits) shares
/// the top of the descent and gives the single casts' results bit for bit. closest_point descends
/// the same tree nearest box first (closest_point.hpp has its conventions).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "skitter/physics/closest_point.hpp"
#include "skitter/physics/error.hpp"
#include "skitter/physics/ray.hpp"
#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::physics {

namespace detail {
struct PreparedRay;
struct TraversalStart;
}  // namespace detail

/// An axis-aligned bounding box.
struct Aabb {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
};

/// Bounding volume hierarchy over a triangle mesh, for closest-hit and any-hit ray casts.
class Bvh {
 public:
  static constexpr std::uint32_t kBinCount = 16;
  static constexpr std::uint32_t kMaxLeafTriangles = 4;
  static constexpr std::uint32_t kMaxDepth = 64;

  /// An empty tree: every query misses.
  Bvh() = default;

  /// Validates the mesh (TriangleMesh::validate, throws physics::Error) and builds the tree.
  static Bvh build(const TriangleMesh& mesh);

  /// The nearest hit within [0, ray.max_distance], or nullopt.
  [[nodiscard]] std::optional<RayHit> closest_hit(const Ray& ray,
                                                  const RayCastOptions& options = {}) const;
  /// Whether any triangle is hit within [0, ray.max_distance]; stops at the first one found.
  [[nodiscard]] bool any_hit(const Ray& ray, const RayCastOptions& options = {}) const;
  /// closest_hit for every ray of a batch: out[i] is closest_hit(rays[i], options), bit for bit
  /// (disabled rays give nullopt as there). Throws physics::Error when out.size() !=
  /// rays.size(). Allocates nothing; const and thread-safe like the single casts.
  ///
  /// Meant for many short, spatially coherent rays, such as the legs' foothold probes: each run of
  /// up to 16 consecutive rays whose segments lie within about twice their length of each other
  /// (one creature's probes, say) descends the tree once, as deep as the run's bounding box
  /// allows, and its rays' traversals start there; the runs of a block are descended together,
  /// prefetching, so their cache misses overlap. Rays of infinite reach, lone rays and incoherent
  /// stretches are cast one by one, as closest_hit does. Order rays creature by creature.
  void closest_hits(std::span<const Ray> rays, std::span<std::optional<RayHit>> out,
                    const RayCastOptions& options = {}) const;

  /// The nearest point of the surface to p within [0, max_distance] (both ends included), or
  /// nullopt; nullopt for a non-finite p or a NaN or negative max_distance. Ties at the same
  /// distance go to the lowest source triangle index, so the result is that of scanning every
  /// non-degenerate triangle in index order with closest_point_on_triangle and keeping the first
  /// strictly nearer one, bit for bit. Allocates nothing; const and thread-safe like the ray casts.
  [[nodiscard]] std::optional<ClosestPoint> closest_point(const glm::vec3& p,
                                                          float max_distance) const;

  /// 4-wide nodes in the tree (at least 1 unless empty).
  std::size_t node_count() const { return nodes_.size(); }
  /// Triangles in the tree: the mesh's triangles less the degenerate ones.
  std::size_t triangle_count() const { return triangles_.size(); }
  /// Levels of 4-wide nodes (1 when the root's children are all leaves, 0 when empty); at most
  /// kMaxDepth.
  std::size_t depth() const { return depth_; }
  /// Bounds of the triangles in the tree; all zero when the tree is empty.
  Aabb bounds() const { return bounds_; }

 private:
  /// A 4-wide node: the boxes of up to four children in SoA form (rows min x, y, z, max x, y, z),
  /// so one SIMD pass tests all four. Child `lane` is a leaf with triangles
  /// [child, child + count) when count > 0, else the node at index child; empty lanes have an
  /// inverted box.
  struct alignas(16) Node {
    float bounds[6][4];
    std::uint32_t child[4];
    std::uint32_t count[4];
  };
  struct LeafTriangle {
    glm::vec3 a, b, c;
  };
  /// The query for a prepared ray, from `start` (the root by default). A caller that starts lower
  /// guarantees that a traversal from the root would reach `start` with nothing else left to
  /// visit, so the result is the same.
  template <bool kAnyHit>
  bool traverse(const detail::PreparedRay& ray, const RayCastOptions& options,
                const detail::TraversalStart& start, RayHit* out_hit) const;

  std::vector<Node> nodes_;
  std::vector<LeafTriangle> triangles_;
  std::vector<std::uint32_t> triangle_ids_;  ///< leaf order -> index in the source mesh
  std::size_t depth_ = 0;
  Aabb bounds_;
};

}  // namespace skitter::physics
