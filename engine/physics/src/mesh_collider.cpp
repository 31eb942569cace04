#include "skitter/physics/mesh_collider.hpp"

#include <stdexcept>
#include <utility>

#include "bvh_ray.hpp"
#include "skitter/physics/error.hpp"

namespace skitter::physics {

namespace {

TriangleMesh terrain_and_props(const Heightfield& terrain, const TriangleMesh& props) {
  props.validate();
  TriangleMesh mesh = terrain.to_mesh();
  const auto offset = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), props.positions.begin(), props.positions.end());
  mesh.indices.reserve(mesh.indices.size() + props.indices.size());
  for (const std::uint32_t index : props.indices) mesh.indices.push_back(index + offset);
  return mesh;
}

}  // namespace

MeshCollider::MeshCollider(TriangleMesh mesh) : mesh_(std::move(mesh)), bvh_(Bvh::build(mesh_)) {}

MeshCollider::MeshCollider(const Heightfield& terrain, const TriangleMesh& props)
    : mesh_(terrain_and_props(terrain, props)),
      bvh_(Bvh::build(mesh_)),
      grid_(terrain),
      props_bvh_(Bvh::build(props)) {}

std::optional<RayHit> MeshCollider::closest_hit(const Ray& ray,
                                                const RayCastOptions& options) const {
  std::optional<RayHit> hit;
  cast(ray, options, &hit);
  return hit;
}

void MeshCollider::cast(const Ray& ray, const RayCastOptions& options,
                        std::optional<RayHit>* out) const {
  if (grid_.empty()) {
    *out = bvh_.closest_hit(ray, options);
    return;
  }
  out->reset();
  detail::PreparedRay r;
  if (!detail::prepare_ray(ray, &r)) return;
  switch (grid_.closest_hit(r, options, &out->emplace())) {
    case HeightfieldGrid::Cast::kTooLong:
      *out = bvh_.closest_hit(ray, options);
      return;
    case HeightfieldGrid::Cast::kHit:
      break;
    case HeightfieldGrid::Cast::kMiss:
      out->reset();
      break;
  }
  if (props_bvh_.triangle_count() == 0) return;
  Ray nearer = ray;
  if (*out) nearer.max_distance = (*out)->distance;
  if (std::optional<RayHit> prop = props_bvh_.closest_hit(nearer, options)) {
    if (!*out || prop->distance < (*out)->distance) {
      prop->triangle += grid_.triangle_count();
      *out = prop;
    }
  }
}

bool MeshCollider::any_hit(const Ray& ray, const RayCastOptions& options) const {
  if (grid_.empty()) return bvh_.any_hit(ray, options);
  detail::PreparedRay r;
  if (!detail::prepare_ray(ray, &r)) return false;
  switch (grid_.any_hit(r, options)) {
    case HeightfieldGrid::Cast::kTooLong:
      return bvh_.any_hit(ray, options);
    case HeightfieldGrid::Cast::kHit:
      return true;
    case HeightfieldGrid::Cast::kMiss:
      break;
  }
  return props_bvh_.any_hit(ray, options);
}

void MeshCollider::closest_hits(std::span<const Ray> rays, std::span<std::optional<RayHit>> out,
                                const RayCastOptions& options) const {
  if (grid_.empty()) {
    bvh_.closest_hits(rays, out, options);
    return;
  }
  if (out.size() != rays.size()) {
    throw Error("MeshCollider::closest_hits: out.size() != rays.size()");
  }
  for (std::size_t i = 0; i < rays.size(); ++i) cast(rays[i], options, &out[i]);
}

std::optional<ClosestPoint> MeshCollider::closest_point(const glm::vec3& p,
                                                        float max_distance) const {
  // The whole-mesh BVH holds the field's triangles too, numbered as in mesh_.
  return bvh_.closest_point(p, max_distance);
}

}  // namespace skitter::physics
