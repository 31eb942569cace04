#include "world_geometry.hpp"

#include <algorithm>

namespace skitter::game {

WorldGeometry build_world_geometry(std::uint64_t seed) {
  physics::TerrainDesc terrain = physics::TerrainDesc::mixed(seed);
  terrain.cells_per_side = 256;  // 0.25 m cells over 64 m
  physics::Heightfield heightfield(terrain);
  physics::TriangleMesh mesh = heightfield.to_mesh();
  const std::size_t terrain_triangles = mesh.triangle_count();

  // (x, z, half extents, yaw): a low box on the demo course to walk over, the rest beside it.
  struct Placement {
    float x, z;
    glm::vec3 half;
    float yaw;
  };
  const Placement placements[] = {
      {-6.0f, -6.0f, glm::vec3(0.45f, 0.1f, 0.45f), 0.3f},
      {6.5f, -4.0f, glm::vec3(0.5f, 0.25f, 0.5f), 0.0f},
      {7.5f, -6.0f, glm::vec3(0.35f, 0.35f, 0.35f), 0.6f},
      {-9.0f, -3.0f, glm::vec3(0.8f, 0.3f, 0.4f), -0.4f},
  };
  std::vector<WorldBox> boxes;
  physics::TriangleMesh props;
  for (const Placement& p : placements) {
    // Rest on the lowest ground under the footprint so no corner floats.
    float ground = heightfield.height_at(p.x, p.z);
    for (const float dx : {-p.half.x, p.half.x}) {
      for (const float dz : {-p.half.z, p.half.z})
        ground = std::min(ground, heightfield.height_at(p.x + dx, p.z + dz));
    }
    const WorldBox box{glm::vec3(p.x, ground + p.half.y, p.z), p.half, p.yaw};
    physics::append_box(mesh, box.center, box.half_extents, box.yaw);
    physics::append_box(props, box.center, box.half_extents, box.yaw);
    boxes.push_back(box);
  }
  const std::size_t box_triangles = mesh.triangle_count() - terrain_triangles;

  // The climbing yard, far enough west of the ground demo course (x >= -9) that no ray of a
  // creature walking it reaches a structure: its walks are unchanged by the yard. Each solid
  // stands on the highest ground under it: a face below the ground would give feet footholds
  // inside the hill (found by casts that start under it).
  ClimbingYard yard;
  auto lowest_ground = [&](float x0, float x1, float z0, float z1) {
    float ground = heightfield.height_at(x0, z0);
    const int n = 8;  // samples per side: the cells are 0.25 m, the footprints up to 4.8 m
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        ground =
            std::min(ground, heightfield.height_at(x0 + (x1 - x0) * i / n, z0 + (z1 - z0) * j / n));
      }
    }
    return ground;
  };
  const float z = kYardZ;
  {
    const float x0 = kWallFaceX - kOverhangDepth, x1 = kWallFaceX + kWallThickness;
    const float b = lowest_ground(x0, x1, z - kWallHalfWidth, z + kWallHalfWidth);
    yard.wall_base = b;
    yard.blocks.push_back(
        {{kWallFaceX, b, z - kWallHalfWidth}, {x1, b + kWallHeight, z + kWallHalfWidth}});
    yard.blocks.push_back({{x0, b + kWallHeight, z - kWallHalfWidth},
                           {x1, b + kWallHeight + kSlabThickness, z + kWallHalfWidth}});
  }
  {
    const float x0 = kArchX - kArchHalfDepth, x1 = kArchX + kArchHalfDepth;
    const float outer = kArchInnerHalfWidth + kArchLegThickness;
    const float b = lowest_ground(x0, x1, z - outer, z + outer);
    yard.arch_base = b;
    yard.blocks.push_back({{x0, b, z - outer}, {x1, b + kArchHeight, z - kArchInnerHalfWidth}});
    yard.blocks.push_back({{x0, b, z + kArchInnerHalfWidth}, {x1, b + kArchHeight, z + outer}});
    yard.blocks.push_back(
        {{x0, b + kArchHeight, z - outer}, {x1, b + kArchHeight + kSlabThickness, z + outer}});
  }
  {
    const float x0 = kPillarX - kPillarHalf, x1 = kPillarX + kPillarHalf;
    const float b = lowest_ground(x0, x1, z - kPillarHalf, z + kPillarHalf);
    yard.pillar_base = b;
    yard.blocks.push_back({{x0, b, z - kPillarHalf}, {x1, b + kPillarHeight, z + kPillarHalf}});
  }
  for (const WorldBlock& block : yard.blocks) {
    const glm::vec3 centre = 0.5f * (block.lo + block.hi), half = 0.5f * (block.hi - block.lo);
    physics::append_box(mesh, centre, half, 0.0f);
    physics::append_box(props, centre, half, 0.0f);
  }
  return WorldGeometry{std::move(terrain), std::move(heightfield), std::move(boxes),
                       std::move(yard),    std::move(mesh),        terrain_triangles,
                       box_triangles,      std::move(props)};
}

physics::MeshCollider world_collider(const WorldGeometry& world) {
  return physics::MeshCollider(world.heightfield, world.props);
}

}  // namespace skitter::game
