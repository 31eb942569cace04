#include "world_geometry.hpp"

#include "solid_faces.hpp"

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
  // creature walking it reaches a structure: its walks are unchanged by the yard. No ground may
  // lie inside a solid, where a cast that starts inside one would find a foothold: the structures
  // stand on a level plinth whose top has holes under them, and the plinth is a slab closed
  // below, over all the ground, with a skirt from its top into the ground around it.
  ClimbingYard yard;
  const float z = kYardZ;
  const Rect2 area{kYardWestX, kYardEastX, z - kYardHalfWidth, z + kYardHalfWidth};
  float lowest = heightfield.height_at(area.x0, area.z0), highest = lowest;
  const int n = 64;  // samples per side: finer than the 0.25 m cells over the 7 m width
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const float h = heightfield.height_at(area.x0 + (area.x1 - area.x0) * i / n,
                                            area.z0 + (area.z1 - area.z0) * j / n);
      lowest = std::min(lowest, h);
      highest = std::max(highest, h);
    }
  }
  const float bottom = highest + kPlinthClearance, f = bottom + kPlinthThickness;
  yard.floor = f;
  yard.blocks.push_back({{area.x0, bottom, area.z0}, {area.x1, f, area.z1}});
  const float wall_x0 = kWallFaceX, wall_x1 = kWallFaceX + kWallThickness;
  const float outer = kArchInnerHalfWidth + kArchLegThickness;
  const float arch_x0 = kArchX - kArchHalfDepth, arch_x1 = kArchX + kArchHalfDepth;
  const WorldBlock wall{{wall_x0, f, z - kWallHalfWidth},
                        {wall_x1, f + kWallHeight, z + kWallHalfWidth}};
  const WorldBlock slab{{wall_x0 - kOverhangDepth, f + kWallHeight, z - kWallHalfWidth},
                        {wall_x1, f + kWallHeight + kSlabThickness, z + kWallHalfWidth}};
  const WorldBlock south{{arch_x0, f, z - outer},
                         {arch_x1, f + kArchHeight, z - kArchInnerHalfWidth}};
  const WorldBlock north{{arch_x0, f, z + kArchInnerHalfWidth},
                         {arch_x1, f + kArchHeight, z + outer}};
  const WorldBlock lintel{{arch_x0, f + kArchHeight, z - outer},
                          {arch_x1, f + kArchHeight + kSlabThickness, z + outer}};
  const WorldBlock pillar{{kPillarX - kPillarHalf, f, z - kPillarHalf},
                          {kPillarX + kPillarHalf, f + kPillarHeight, z + kPillarHalf}};
  yard.blocks.insert(yard.blocks.end(), {wall, slab, south, north, lintel, pillar});
  for (physics::TriangleMesh* m : {&mesh, &props}) {
    // The plinth: its top around the footings, and its sides down into the ground.
    std::vector<Rect2> footings;
    for (const WorldBlock* b : {&wall, &south, &north, &pillar}) {
      footings.push_back(Rect2{b->lo.x, b->hi.x, b->lo.z, b->hi.z});
    }
    add_floor(*m, area, f, footings);
    add_box_faces(*m, {area.x0, lowest - kPlinthClearance, area.z0}, {area.x1, f, area.z1}, true,
                  true);
    add_rect(*m, {area.x0, bottom, area.z0}, {area.x1 - area.x0, 0, 0}, {0, 0, area.z1 - area.z0},
             {0, -1, 0});
    // The wall and the legs end under their slabs, and a slab's underside leaves out what lies on
    // them: no face inside a solid, where a cast that starts in one would find a foothold.
    const auto top_of = [](const WorldBlock& b) { return Rect2{b.lo.x, b.hi.x, b.lo.z, b.hi.z}; };
    add_box_faces(*m, wall.lo, wall.hi, true, true);
    add_box_faces(*m, slab.lo, slab.hi, true);
    add_ceiling(*m, top_of(slab), slab.lo.y, {top_of(wall)});
    add_box_faces(*m, south.lo, south.hi, true, true);
    add_box_faces(*m, north.lo, north.hi, true, true);
    add_box_faces(*m, lintel.lo, lintel.hi, true);
    add_ceiling(*m, top_of(lintel), lintel.lo.y, {top_of(south), top_of(north)});
    add_box_faces(*m, pillar.lo, pillar.hi, true);
  }
  return WorldGeometry{std::move(terrain), std::move(heightfield), std::move(boxes),
                       std::move(yard),    std::move(mesh),        terrain_triangles,
                       box_triangles,      std::move(props)};
}

physics::MeshCollider world_collider(const WorldGeometry& world) {
  return physics::MeshCollider(world.heightfield, world.props);
}

}  // namespace skitter::game
