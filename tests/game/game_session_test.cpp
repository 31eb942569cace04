// GameSession on a real renderer: changing the leg count from the overlay rebuilds the spider
// where it stands, uploads each leg count's mesh once, and a failed switch keeps the old spider.

#include "game_session.hpp"
#include "session_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "process_runner.hpp"
#include "render_fixture.hpp"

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

}  // namespace
}  // namespace skitter::game
