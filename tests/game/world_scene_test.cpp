#include "world_scene.hpp"

#include <gtest/gtest.h>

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
    triangles += c.mesh.indices.size() / 3 + c.props.indices.size() / 3;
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
