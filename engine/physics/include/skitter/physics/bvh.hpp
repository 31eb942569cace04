#pragma once
/// @file
/// A bounding volume hierarchy over a triangle mesh, for closest-hit and any-hit ray casts.
///
/// Built with a binned surface area heuristic (16 bins on each axis, leaves of up to 4 triangles)
/// in O(n log n) with no allocation per node. The tree is flattened into 32-byte nodes whose two
/// children sit next to each other; the triangles are copied into leaf order, so the Bvh does not
/// refer to the mesh after the build. Queries are const, thread-safe, allocate nothing (a fixed
/// traversal stack: the build caps the depth) and use a watertight ray/triangle test (see ray.hpp
/// for the hit rules). Degenerate (zero-area or non-finite) triangles are left out of the tree.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "skitter/physics/ray.hpp"
#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::physics {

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

  /// Validates the mesh (TriangleMesh::validate, throws std::invalid_argument) and builds the tree.
  static Bvh build(const TriangleMesh& mesh);

  /// The nearest hit within [0, ray.max_distance], or nullopt.
  std::optional<RayHit> closest_hit(const Ray& ray, const RayCastOptions& options = {}) const;
  /// Whether any triangle is hit within [0, ray.max_distance]; stops at the first one found.
  bool any_hit(const Ray& ray, const RayCastOptions& options = {}) const;

  std::size_t node_count() const { return nodes_.size(); }
  /// Triangles in the tree: the mesh's triangles less the degenerate ones.
  std::size_t triangle_count() const { return triangles_.size(); }
  /// Levels of the tree (1 for a single leaf, 0 when empty); at most kMaxDepth.
  std::size_t depth() const { return depth_; }
  /// Bounds of the triangles in the tree; all zero when the tree is empty.
  Aabb bounds() const { return bounds_; }

 private:
  /// Inner node: count == 0, children at first and first + 1. Leaf: triangles [first, first+count).
  struct Node {
    float min[3];
    std::uint32_t first;
    float max[3];
    std::uint32_t count;
  };
  struct LeafTriangle {
    glm::vec3 a, b, c;
  };
  template <bool kAnyHit>
  bool traverse(const Ray& ray, const RayCastOptions& options, RayHit* out_hit) const;

  std::vector<Node> nodes_;
  std::vector<LeafTriangle> triangles_;
  std::vector<std::uint32_t> triangle_ids_;  ///< leaf order -> index in the source mesh
  std::size_t depth_ = 0;
  Aabb bounds_;
};

}  // namespace skitter::physics
