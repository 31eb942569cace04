#pragma once
/// @file
/// A triangle mesh together with its BVH: the static world the legs ray-cast against, with
/// nearest-surface-point queries.

#include <optional>
#include <span>

#include "skitter/physics/bvh.hpp"
#include "skitter/physics/closest_point.hpp"
#include "skitter/physics/error.hpp"
#include "skitter/physics/heightfield_grid.hpp"
#include "skitter/physics/ray.hpp"
#include "skitter/physics/terrain.hpp"
#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::physics {

/// A triangle mesh and its BVH: static ground that rays are cast against.
///
/// Built from a Heightfield (and any props standing on it), it also keeps the field's
/// HeightfieldGrid: a short or steep ray, such as a foothold probe, is then answered from the few
/// cells under it and a BVH of the props alone, several times faster than a descent of the whole
/// tree, with the same hits (heightfield_grid.hpp says what may differ on a shared edge).
class MeshCollider {
 public:
  /// Validates the mesh (throws physics::Error) and builds its BVH.
  explicit MeshCollider(TriangleMesh mesh);
  /// The field's mesh (Heightfield::to_mesh()) followed by the props' triangles, whose indices
  /// are offset by the field's triangle count in hits. Throws physics::Error for bad props.
  explicit MeshCollider(const Heightfield& terrain, const TriangleMesh& props = {});

  const TriangleMesh& mesh() const { return mesh_; }
  /// The BVH of the whole mesh.
  const Bvh& bvh() const { return bvh_; }
  /// The heightfield's grid; empty for a collider built from a plain mesh.
  const HeightfieldGrid& grid() const { return grid_; }

  [[nodiscard]] std::optional<RayHit> closest_hit(const Ray& ray,
                                                  const RayCastOptions& options = {}) const;
  [[nodiscard]] bool any_hit(const Ray& ray, const RayCastOptions& options = {}) const;
  /// closest_hit for every ray of a batch, bit for bit (Bvh::closest_hits without a grid).
  /// Throws physics::Error when out.size() != rays.size().
  void closest_hits(std::span<const Ray> rays, std::span<std::optional<RayHit>> out,
                    const RayCastOptions& options = {}) const;
  /// The nearest point of the whole mesh (props included) to p within [0, max_distance]: the
  /// BVH's Bvh::closest_point, whose conventions and tie rule it keeps.
  [[nodiscard]] std::optional<ClosestPoint> closest_point(const glm::vec3& p,
                                                          float max_distance) const;

 private:
  /// closest_hit, written into *out.
  void cast(const Ray& ray, const RayCastOptions& options, std::optional<RayHit>* out) const;

  TriangleMesh mesh_;
  Bvh bvh_;
  HeightfieldGrid grid_;
  Bvh props_bvh_;  ///< the props alone, in their own numbering
};

}  // namespace skitter::physics
