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
  return WorldGeometry{std::move(terrain), std::move(heightfield), std::move(boxes),
                       std::move(mesh),    terrain_triangles,      std::move(props)};
}

physics::MeshCollider world_collider(const WorldGeometry& world) {
  return physics::MeshCollider(world.heightfield, world.props);
}

}  // namespace skitter::game
