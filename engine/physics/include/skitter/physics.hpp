#pragma once
/// @file
/// Everything in skitter::physics: rays and ray/triangle tests, closest points, triangle meshes,
/// the BVH, the MeshCollider the legs cast against, and heightfield terrain. Link
/// `skitter::physics`.

#include "skitter/physics/bvh.hpp"
#include "skitter/physics/closest_point.hpp"
#include "skitter/physics/error.hpp"
#include "skitter/physics/heightfield_grid.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/ray.hpp"
#include "skitter/physics/terrain.hpp"
#include "skitter/physics/triangle_mesh.hpp"

/// Static collision geometry and ray casts: what the legs stand on.
namespace skitter::physics {}
