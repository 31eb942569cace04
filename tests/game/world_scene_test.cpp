#include "world_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "skitter/render/camera.hpp"

namespace skitter::game {
namespace {

TEST(WorldChunks, CoverEveryTerrainAndBoxTriangleOnce) {
  const WorldGeometry world = build_world_geometry(1);
  const auto chunks = world_chunks(world, 32);
  // 256 cells a side in chunks of 32: an 8 x 8 grid.
  ASSERT_EQ(chunks.size(), 64u);
  std::size_t triangles = 0;
  for (const WorldChunk& c : chunks) {
    triangles += c.mesh.indices.size() / 3 - c.skirt_triangles + c.props.indices.size() / 3;
    EXPECT_NO_THROW(c.mesh.validate());
    if (!c.props.positions.empty()) {
      EXPECT_NO_THROW(c.props.validate());
    }
    for (const glm::vec3& p : c.mesh.positions) {
      EXPECT_GE(p.x, c.bounds_min.x);
      EXPECT_LE(p.y, c.bounds_max.y);
    }
  }
  EXPECT_EQ(triangles, world.mesh.triangle_count());
}

// The distant terrain of a chunk: every kDistantStep-th grid vertex of the full one at the same
// place (the chunk's corners and edge ends included, so distant neighbours meet without a gap), a
// quarter of the cells per side, and a skirt kSkirtDepth deep under every edge that faces out of
// the chunk, as does the full mesh's.
TEST(WorldChunks, DistantTerrainIsACoarserGridOfTheSameVerticesWithSkirtsFacingOut) {
  const WorldGeometry world = build_world_geometry(1);
  const auto chunks = world_chunks(world, 32);
  const physics::Heightfield& h = world.heightfield;
  for (const WorldChunk& c : chunks) {
    EXPECT_NO_THROW(c.distant.validate());
    // 33 x 33 grid vertices at full resolution, 9 x 9 distant; cells 32 x 32 against 8 x 8.
    const std::size_t full_grid = 33 * 33, distant_grid = 9 * 9;
    ASSERT_GE(c.mesh.positions.size(), full_grid);
    ASSERT_GE(c.distant.positions.size(), distant_grid);
    for (std::size_t k = 0; k < distant_grid; ++k) {
      const glm::vec3 p = c.distant.positions[k];
      EXPECT_NEAR(p.y, h.height_at(p.x, p.z), 1e-4f);
      // On the full grid: every 4th of its 0.25 m cells, at whole metres from the chunk's corner.
      const glm::vec3 from_corner = p - c.mesh.positions[0];
      EXPECT_NEAR(std::fmod(from_corner.x + 1e-3f, 1.0f), 1e-3f, 2e-3f);
      EXPECT_NEAR(std::fmod(from_corner.z + 1e-3f, 1.0f), 1e-3f, 2e-3f);
    }
    const glm::vec3 centre = 0.5f * (c.bounds_min + c.bounds_max);
    for (const render::MeshData* mesh : {&c.mesh, &c.distant}) {
      const std::size_t grid = mesh == &c.mesh ? full_grid : distant_grid;
      const std::size_t cells = mesh == &c.mesh ? 32 * 32 : 8 * 8;
      const std::size_t surface = 2 * cells;
      const std::size_t all = mesh->indices.size() / 3;
      // Two triangles per edge segment, four edges.
      EXPECT_EQ(all - surface, 2 * 4 * (mesh == &c.mesh ? 32u : 8u));
      for (std::size_t t = surface; t < all; ++t) {
        const glm::vec3 a = mesh->positions[mesh->indices[3 * t]];
        const glm::vec3 b = mesh->positions[mesh->indices[3 * t + 1]];
        const glm::vec3 d = mesh->positions[mesh->indices[3 * t + 2]];
        const glm::vec3 facing = glm::cross(b - a, d - a);
        const glm::vec3 mid = (a + b + d) / 3.0f;
        const glm::vec3 out(mid.x - centre.x, 0.0f, mid.z - centre.z);
        EXPECT_GT(glm::dot(facing, out), 0.0f) << "skirt triangle " << t << " faces in";
        EXPECT_NEAR(glm::length(glm::vec3(facing.x, 0.0f, facing.z)), glm::length(facing),
                    1e-3f * glm::length(facing))
            << "a skirt hangs straight down";
      }
      for (std::size_t v = grid; v < mesh->positions.size(); ++v) {
        const glm::vec3 p = mesh->positions[v];
        EXPECT_NEAR(p.y, h.height_at(p.x, p.z) - kSkirtDepth, 1e-4f);
      }
    }
  }
}

// A camera at the origin looking down -Z with a 90 degree field of view: a box straight ahead is
// in, one behind the eye or far off to the side is out, one straddling the left plane is in.
TEST(BoxInFrustum, HandWorkedCases) {
  const render::Camera camera = render::Camera::perspective(
      glm::vec3(0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0), 1.5707964f, 1.0f, 0.1f, 50.0f);
  const glm::mat4 vp = camera.projection * camera.view;
  EXPECT_TRUE(box_in_frustum(vp, glm::vec3(-1, -1, -6), glm::vec3(1, 1, -4)));
  EXPECT_FALSE(box_in_frustum(vp, glm::vec3(-1, -1, 4), glm::vec3(1, 1, 6)));  // behind
  EXPECT_FALSE(box_in_frustum(vp, glm::vec3(20, -1, -6),
                              glm::vec3(22, 1, -4)));  // right of the 45 degree plane
  EXPECT_TRUE(
      box_in_frustum(vp, glm::vec3(-7, -1, -6), glm::vec3(-5, 1, -5)));  // straddles the left plane
  EXPECT_FALSE(box_in_frustum(vp, glm::vec3(-1, -1, -80), glm::vec3(1, 1, -60)));  // beyond far
}

}  // namespace
}  // namespace skitter::game
