#include "input_state.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace skitter::game {
namespace {

TEST(InputState, WasdQeShiftMapToSpiderInput) {
  InputState s;
  s.key_down(Key::kW);
  s.key_down(Key::kA);
  s.key_down(Key::kE);
  s.key_down(Key::kShift);
  const anim::SpiderInput in = s.spider_input();
  EXPECT_EQ(in.forward, 1.0f);
  EXPECT_EQ(in.strafe, -1.0f);  // A strafes left
  EXPECT_EQ(in.turn, 1.0f);     // E turns right
  EXPECT_TRUE(in.run);
  s.key_down(Key::kS);  // W and S cancel
  EXPECT_EQ(s.spider_input().forward, 0.0f);
  s.key_up(Key::kW);
  EXPECT_EQ(s.spider_input().forward, -1.0f);
}

TEST(InputState, FunctionKeysToggleOnPressNotOnRepeat) {
  InputState s;
  s.key_down(Key::kF1);
  s.key_down(Key::kF1);  // key repeat
  EXPECT_TRUE(s.overlay_visible());
  s.key_up(Key::kF1);
  s.apply(InputEvent{0.0, InputEventType::kKeyTap, Key::kF1});
  EXPECT_FALSE(s.overlay_visible());
  s.apply(InputEvent{0.0, InputEventType::kKeyTap, Key::kF2});
  EXPECT_TRUE(s.debug_lines_visible());
  EXPECT_FALSE(s.held(Key::kF2));
}

TEST(InputState, EscapeAndQuitEventEndTheRun) {
  InputState a;
  a.key_down(Key::kEscape);
  EXPECT_TRUE(a.quit_requested());
  InputState b;
  b.apply(InputEvent{1.0, InputEventType::kQuit});
  EXPECT_TRUE(b.quit_requested());
}

TEST(InputState, CameraDeltasAccumulateUntilTaken) {
  InputState s;
  s.apply(InputEvent{0.0, InputEventType::kDrag, Key::kW, 10.0f, -4.0f});
  s.add_drag(5.0f, 1.0f);
  s.add_wheel(2.0f);
  s.add_wheel(std::nanf(""));
  const auto d = s.take_camera_delta();
  EXPECT_EQ(d.orbit_x, 15.0f);
  EXPECT_EQ(d.orbit_y, -3.0f);
  EXPECT_EQ(d.zoom, 2.0f);
  EXPECT_EQ(s.take_camera_delta().orbit_x, 0.0f);
}

}  // namespace
}  // namespace skitter::game
