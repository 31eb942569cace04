// GameSession on a real renderer: changing the leg count from the overlay rebuilds the spider
// where it stands, uploads each leg count's mesh once, and a failed switch keeps the old spider;
// the demo's climb of the climbing yard keeps the camera's view of the spider clear.

#include "game_session.hpp"
#include "session_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "process_runner.hpp"
#include "render_fixture.hpp"
#include "world_geometry.hpp"

namespace skitter::game {
namespace {

using testing::spider_config;

class GameSessionTest : public render::testing::RenderTest {
 protected:
  void TearDown() override {
    session.reset();  // its meshes belong to the renderer the fixture tears down
    RenderTest::TearDown();
  }

  void set_legs(int legs) {
    Tuning t = session->tuning();
    t.legs = legs;
    session->apply_tuning(t);
  }

  void expect_draws() {
    render::Scene scene;
    session->fill_scene(scene, 1.0f, false);
    EXPECT_TRUE(renderer->draw(*target, scene));
  }

  std::unique_ptr<GameSession> session;
};

TEST_F(GameSessionTest, SwitchingLegCountsUploadsEachSpiderOnce) {
  session =
      std::make_unique<GameSession>(*renderer, spider_config(4, 1, SKITTER_ASSETS_DIR, false));
  const render::ResourceCounts four = renderer->resource_counts();
  set_legs(6);
  EXPECT_EQ(session->config().leg_count, 6);
  const render::ResourceCounts four_and_six = renderer->resource_counts();
  EXPECT_GT(four_and_six.meshes, four.meshes);
  for (int legs : {4, 6, 4, 6}) {
    set_legs(legs);
    EXPECT_EQ(session->config().leg_count, legs);
    EXPECT_EQ(renderer->resource_counts(), four_and_six) << "after switching to " << legs;
  }
  expect_draws();
}

TEST_F(GameSessionTest, AFailedSwitchKeepsTheSpiderThatWasThere) {
  // An asset folder with only the four-legged spider.
  const std::filesystem::path dir = skitter::testing::temp_path("four_legs_only");
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(std::string(SKITTER_ASSETS_DIR) + "/spider_4legs.glb",
                             dir / "spider_4legs.glb",
                             std::filesystem::copy_options::overwrite_existing);
  session = std::make_unique<GameSession>(*renderer, spider_config(4, 1, dir, false));
  try {
    set_legs(6);
    FAIL() << "switching to a missing spider_6legs.glb did not throw";
  } catch (const AssetError& e) {
    EXPECT_NE(std::string(e.what()).find("spider_6legs.glb"), std::string::npos) << e.what();
  }
  EXPECT_EQ(session->config().leg_count, 4);
  expect_draws();
  session.reset();
  std::filesystem::remove_all(dir);
}

// Whether the segment a-b passes through the block (slab test; touching its faces does not count).
bool segment_crosses(const glm::vec3& a, const glm::vec3& b, const WorldBlock& block) {
  float t0 = 0.0f, t1 = 1.0f;
  const glm::vec3 d = b - a;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-9f) {
      if (a[i] <= block.lo[i] || a[i] >= block.hi[i]) return false;
      continue;
    }
    float lo = (block.lo[i] - a[i]) / d[i], hi = (block.hi[i] - a[i]) / d[i];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return t1 - t0 > 1e-4f;
}

// The demo's built-in spider climbs the yard (the wall's face, under the overhang, the arch, the
// pillar), and in every frame the line from the camera to the spider crosses no solid of the
// yard: the follow camera never shows a wall instead of the spider.
TEST_F(GameSessionTest, DemoClimbsTheYardInViewOfTheCamera) {
  session = std::make_unique<GameSession>(*renderer, spider_config(4, 1, SKITTER_ASSETS_DIR, true));
  ASSERT_TRUE(session->config().climbing) << "the game's built-in spider climbs";
  const WorldGeometry world = build_world_geometry(1);
  const std::vector<WorldBlock>& blocks = world.yard.blocks;
  InputState input;
  render::Scene scene;
  double on_wall = 0.0, upside_down = 0.0;
  float highest_on_pillar = -1e9f;
  const double dt = 1.0 / 30.0;
  for (int frame = 0; frame < 30 * 60; ++frame) {
    session->update(dt, input);
    scene.clear();
    session->fill_scene(scene, 16.0f / 9.0f, false);
    const glm::vec3 eye = scene.camera.position, body = session->pose().body_position;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      ASSERT_FALSE(segment_crosses(eye, body, blocks[k]))
          << "frame " << frame << ": block " << k << " between the camera and the spider";
    }
    const glm::vec3 up = session->body().up();
    if (std::abs(up.y) < 0.5f) on_wall += dt;
    if (up.y < -0.7071f) upside_down += dt;
    if (std::abs(body.x - kPillarX) < 1.0f && std::abs(body.z - kYardZ) < 1.0f)
      highest_on_pillar = std::max(highest_on_pillar, body.y - world.yard.floor);
  }
  // Within its first minute: up the 2.5 m wall and its slab's back, the arch's 2.5 m legs, under
  // the overhang and the lintel, and up the pillar.
  EXPECT_GT(on_wall, 10.0);
  EXPECT_GT(upside_down, 4.0);
  EXPECT_GT(highest_on_pillar, 1.5f);
  std::cout << "on the wall " << on_wall << " s, upside down " << upside_down
            << " s, up the pillar " << highest_on_pillar << " m\n";
}

}  // namespace
}  // namespace skitter::game
