#pragma once
/// @file
/// A triangle mesh together with its BVH: the static world the legs ray-cast against.

#include <optional>
#include <span>

#include "skitter/physics/bvh.hpp"
#include "skitter/physics/ray.hpp"
#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::physics {

/// A triangle mesh and its BVH: static ground that rays are cast against.
class MeshCollider {
 public:
  /// Validates the mesh (throws std::invalid_argument) and builds its BVH.
  explicit MeshCollider(TriangleMesh mesh);

  const TriangleMesh& mesh() const { return mesh_; }
  const Bvh& bvh() const { return bvh_; }

  std::optional<RayHit> closest_hit(const Ray& ray, const RayCastOptions& options = {}) const {
    return bvh_.closest_hit(ray, options);
  }
  bool any_hit(const Ray& ray, const RayCastOptions& options = {}) const {
    return bvh_.any_hit(ray, options);
  }
  /// Bvh::closest_hits: closest_hit for every ray of a batch, bit for bit.
  void closest_hits(std::span<const Ray> rays, std::span<std::optional<RayHit>> out,
                    const RayCastOptions& options = {}) const {
    bvh_.closest_hits(rays, out, options);
  }

 private:
  TriangleMesh mesh_;
  Bvh bvh_;
};

}  // namespace skitter::physics
