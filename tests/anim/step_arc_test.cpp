#include "skitter/anim/step_arc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace skitter::anim {
namespace {

//        top = max(y0, y1) + h
//          .-''-.
//  start  /      \  end
//  *-----'        '-----*     horizontal travel waits kStepArcLiftPhase at both ends
TEST(StepArc, EndsExactlyAtStartAndEnd) {
  const StepArc arc{glm::vec3(1, 2, 3), glm::vec3(4, 2.5f, -1), 0.1f};
  EXPECT_EQ(arc.position(0.0f), arc.start);
  EXPECT_EQ(arc.position(1.0f), arc.end);
  EXPECT_EQ(arc.position(-3.0f), arc.start);  // clamped
  EXPECT_EQ(arc.position(7.0f), arc.end);
  EXPECT_EQ(arc.position(std::numeric_limits<float>::quiet_NaN()), arc.start);
}

TEST(StepArc, MidSwingIsHalfwayAndLiftHeightAboveHigherEnd) {
  // smoothstep(0.5) = 0.5, sin(pi / 2) = 1: the foot is over the midpoint at max(y) + h.
  const StepArc arc{glm::vec3(0, 0, 0), glm::vec3(0.4f, 0.3f, 0), 0.1f};
  const glm::vec3 mid = arc.position(0.5f);
  EXPECT_NEAR(mid.x, 0.2f, 1e-6f);
  EXPECT_NEAR(mid.z, 0.0f, 1e-6f);
  EXPECT_NEAR(mid.y, 0.4f, 1e-6f);
}

TEST(StepArc, LiftsBeforeMovingAndNeverDipsBelowTheChord) {
  const StepArc arc{glm::vec3(0, 0, 0), glm::vec3(1, 0.2f, 0), 0.05f};
  // Within the lift phase the foot rises straight up.
  const glm::vec3 early = arc.position(kStepArcLiftPhase * 0.9f);
  EXPECT_EQ(early.x, 0.0f);
  EXPECT_GT(early.y, 0.0f);
  float last_x = 0.0f;
  for (int i = 1; i < 100; ++i) {
    const float t = i / 100.0f;
    const glm::vec3 p = arc.position(t);
    const float chord_y = 0.2f * p.x;  // the straight line from start to end at this x
    EXPECT_GE(p.y, chord_y - 1e-6f) << "t=" << t;
    EXPECT_GE(p.x, last_x) << "horizontal travel is monotonic";
    last_x = p.x;
  }
}

TEST(StepArc, HorizontalProgressIsSmoothstepBetweenLiftPhases) {
  EXPECT_EQ(step_arc_horizontal_progress(0.0f), 0.0f);
  EXPECT_EQ(step_arc_horizontal_progress(kStepArcLiftPhase), 0.0f);
  EXPECT_EQ(step_arc_horizontal_progress(1.0f - kStepArcLiftPhase), 1.0f);
  EXPECT_NEAR(step_arc_horizontal_progress(0.5f), 0.5f, 1e-6f);
  // u = 0.25 -> 3u^2 - 2u^3 = 0.15625
  const float t = kStepArcLiftPhase + 0.25f * (1.0f - 2.0f * kStepArcLiftPhase);
  EXPECT_NEAR(step_arc_horizontal_progress(t), 0.15625f, 1e-5f);
}

}  // namespace
}  // namespace skitter::anim
