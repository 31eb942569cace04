#pragma once
// The game's ground, shared by the game and by `skitter-sim walk --terrain world`: the mixed
// heightfield (low hills, a staircase along +Z from z = 6, a ramp along +X at z = -14) at 0.25 m
// cells so the stair edges are sharp, plus a few boxes, and west of the ramp the climbing yard: a
// wall with an overhang, an arch and a pillar. Renderer-free: the game adds colours.
//
// The climbing yard lies along the line z = kYardZ, walked in +X by the climbing demo course
// (autopilot.hpp), on a level stone plinth (x from kYardWestX to kYardEastX, z within
// kYardHalfWidth of kYardZ) kPlinthThickness thick, its underside kPlinthClearance above the
// highest ground under it; its sides go as far into the lowest. Heights are above its top, the
// yard's `floor`:
//   overhang wall  face x = kWallFaceX towards -X, kWallThickness thick, z within kWallHalfWidth
//                  of kYardZ, kWallHeight high; on it a slab kSlabThickness thick whose underside
//                  juts kOverhangDepth out over the face, towards -X
//   arch           two legs kArchLegThickness thick whose inner faces are z = kYardZ -+
//                  kArchInnerHalfWidth, x within kArchHalfDepth of kArchX, kArchHeight high, under
//                  a lintel kSlabThickness thick: the course passes through it along +X
//   pillar         kPillarHalf square half-side, kPillarHeight high, centred at (kPillarX, kYardZ)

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

inline constexpr float kYardZ = -14.0f;
inline constexpr float kYardWestX = -29.0f;
inline constexpr float kYardEastX = -13.5f;
inline constexpr float kYardHalfWidth = 3.5f;
inline constexpr float kPlinthClearance = 0.02f;
inline constexpr float kPlinthThickness = 0.3f;
inline constexpr float kSlabThickness = 0.3f;
inline constexpr float kWallFaceX = -25.0f;
inline constexpr float kWallThickness = 0.4f;
inline constexpr float kWallHalfWidth = 2.0f;
inline constexpr float kWallHeight = 2.5f;
inline constexpr float kOverhangDepth = 1.2f;
inline constexpr float kArchX = -20.0f;
inline constexpr float kArchHalfDepth = 1.0f;
inline constexpr float kArchInnerHalfWidth = 3.0f;
inline constexpr float kArchLegThickness = 0.4f;
inline constexpr float kArchHeight = 2.5f;
inline constexpr float kPillarX = -15.0f;
inline constexpr float kPillarHalf = 0.3f;
inline constexpr float kPillarHeight = 2.4f;

// An axis-aligned solid of a climbing structure.
struct WorldBlock {
  glm::vec3 lo{0.0f}, hi{0.0f};
};

// The climbing yard's floor (the plinth's top) and its solids.
struct ClimbingYard {
  float floor = 0.0f;
  // The plinth, the wall and its slab, the arch's south and north legs and lintel, the pillar.
  std::vector<WorldBlock> blocks;
};

struct WorldGeometry {
  physics::TerrainDesc terrain;
  physics::Heightfield heightfield;
  std::vector<WorldBox> boxes;
  ClimbingYard yard;
  physics::TriangleMesh mesh;  // terrain triangles first, then each box's 12, then the yard's
  std::size_t terrain_triangle_count = 0;
  std::size_t box_triangle_count = 0;  // of the boxes, after the terrain's
  physics::TriangleMesh props;         // the boxes and blocks alone, in the order mesh has them
};

WorldGeometry build_world_geometry(std::uint64_t seed);

// What the creatures walk on: the heightfield, indexed by its grid, and the boxes; hits number the
// triangles as `mesh` does.
physics::MeshCollider world_collider(const WorldGeometry& world);

}  // namespace skitter::game
