#include "skitter/physics/mesh_collider.hpp"

#include <utility>

namespace skitter::physics {

MeshCollider::MeshCollider(TriangleMesh mesh) : mesh_(std::move(mesh)), bvh_(Bvh::build(mesh_)) {}

}  // namespace skitter::physics
