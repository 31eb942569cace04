#pragma once
// The game's ground, shared by the game and by `skitter-sim walk --terrain world`: the mixed
// heightfield (low hills, a staircase along +Z from z = 6, a ramp along +X at z = -14) at 0.25 m
// cells so the stair edges are sharp, plus a few boxes. Renderer-free: the game adds colours.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/terrain.hpp"
#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::game {

struct WorldBox {
  glm::vec3 center{0.0f};  // the box's centre, resting on the ground
  glm::vec3 half_extents{0.5f};
  float yaw = 0.0f;
};

struct WorldGeometry {
  physics::TerrainDesc terrain;
  physics::Heightfield heightfield;
  std::vector<WorldBox> boxes;
  physics::TriangleMesh mesh;  // terrain triangles first, then each box's 12
  std::size_t terrain_triangle_count = 0;
  physics::TriangleMesh props;  // the boxes alone, in the order mesh has them
};

WorldGeometry build_world_geometry(std::uint64_t seed);

// What the creatures walk on: the heightfield, indexed by its grid, and the boxes; hits number the
// triangles as `mesh` does.
physics::MeshCollider world_collider(const WorldGeometry& world);

}  // namespace skitter::game
