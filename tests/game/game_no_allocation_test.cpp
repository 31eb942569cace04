// A warmed-up GameSession with a crowd allocates nothing on the C++ heap per frame: the fixed steps
// (the locomotion systems on the worker pool, the demo's climbing player steered by the autopilot,
// the crowd's wandering and pose history) and filling the scene (every crowd member's joints into
// a reused Scene). This executable replaces the global operator new to count allocations, so it is
// its own test binary.

#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include "game_session.hpp"
#include "session_config.hpp"
#include "skitter/render/device.hpp"
#include "skitter/render/renderer.hpp"

namespace skitter::game {
namespace {

using testing::spider_config;

TEST(GameNoAllocation, AWarmedUpCrowdStepsAndFillsTheSceneWithoutAllocating) {
  render::ValidationCounter counter;
  render::Device device({.validation = false, .validation_counter = &counter});
  render::Renderer renderer(device);
  GameConfig config = spider_config(6, 1, SKITTER_ASSETS_DIR, true);
  config.crowd = 32;
  config.threads = 2;
  GameSession session(renderer, config);
  InputState input;
  render::Scene scene;
  auto frame = [&] {
    session.update(1.0 / 30.0, input);
    scene.clear();
    session.fill_scene(scene, 1.5f, true);
  };
  for (int i = 0; i < 30; ++i) frame();
  const long before = skitter::testing::allocation_count();
  int steps = 0;
  for (int i = 0; i < 60; ++i) {
    steps += session.update(1.0 / 30.0, input);
    scene.clear();
    session.fill_scene(scene, 1.5f, true);
  }
  EXPECT_EQ(skitter::testing::allocation_count() - before, 0);
  EXPECT_GT(steps, 0);
}

// --model: retargeting the shown pose and skinning the model through ModelView reuse their
// scratch too.
TEST(GameNoAllocation, AWarmedUpRiggedModelStepsAndFillsTheSceneWithoutAllocating) {
  render::ValidationCounter counter;
  render::Device device({.validation = false, .validation_counter = &counter});
  render::Renderer renderer(device);
  GameConfig config = spider_config(4, 1, SKITTER_ASSETS_DIR, true);
  config.model_file = std::string(SKITTER_SHARED_DIR) + "/testdata/models/Fox.glb";
  config.threads = 2;
  GameSession session(renderer, config);
  InputState input;
  render::Scene scene;
  auto frame = [&] {
    const int steps = session.update(1.0 / 30.0, input);
    scene.clear();
    session.fill_scene(scene, 1.5f, true);
    return steps;
  };
  for (int i = 0; i < 30; ++i) frame();
  const long before = skitter::testing::allocation_count();
  int steps = 0;
  for (int i = 0; i < 60; ++i) steps += frame();
  EXPECT_EQ(skitter::testing::allocation_count() - before, 0);
  EXPECT_GT(steps, 0);
}

}  // namespace
}  // namespace skitter::game
