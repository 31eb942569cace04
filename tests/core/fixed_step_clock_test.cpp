#include "skitter/core/fixed_step_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace skitter::core {
namespace {

TEST(FixedStepClock, DefaultsToFiftyHertz) {
  FixedStepClock clock;
  EXPECT_DOUBLE_EQ(clock.step_seconds(), 0.02);
}

TEST(FixedStepClock, AccumulatesPartialFrames) {
  FixedStepClock clock(FixedStepConfig{0.02, 8});
  EXPECT_EQ(clock.advance(0.015), 0);  // 15 ms banked
  EXPECT_NEAR(clock.interpolation_alpha(), 0.75, 1e-12);
  EXPECT_EQ(clock.advance(0.015), 1);  // 30 ms: one step, 10 ms left
  EXPECT_NEAR(clock.interpolation_alpha(), 0.5, 1e-9);
  EXPECT_EQ(clock.advance(0.05), 3);  // 60 ms: three steps, 0 left
  EXPECT_NEAR(clock.interpolation_alpha(), 0.0, 1e-9);
  EXPECT_EQ(clock.total_steps(), 4u);
  EXPECT_NEAR(clock.simulated_seconds(), 0.08, 1e-12);
}

TEST(FixedStepClock, FramesOfExactlyOneStepGiveOneStepEach) {
  FixedStepClock clock(FixedStepConfig{1.0 / 60.0, 4});
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(clock.advance(1.0 / 60.0), 1) << "frame " << i;
}

TEST(FixedStepClock, LongHitchIsCappedAndTheRestDropped) {
  FixedStepClock clock(FixedStepConfig{0.02, 5});
  // A 1.005 s hitch: 50 steps owed, 5 run, 45 * 20 ms dropped, the 5 ms remainder kept.
  EXPECT_EQ(clock.advance(1.005), 5);
  EXPECT_NEAR(clock.dropped_seconds(), 0.9, 1e-9);
  EXPECT_NEAR(clock.interpolation_alpha(), 0.25, 1e-6);
  EXPECT_EQ(clock.advance(0.015), 1);  // back to normal on the next frame
}

TEST(FixedStepClock, BadFrameTimesCountAsZero) {
  FixedStepClock clock;
  EXPECT_EQ(clock.advance(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(clock.advance(std::numeric_limits<double>::infinity()), 0);
  EXPECT_EQ(clock.advance(-1.0), 0);
  EXPECT_EQ(clock.interpolation_alpha(), 0.0);
  EXPECT_EQ(clock.advance(0.02), 1);
}

TEST(FixedStepClock, RejectsInvalidConfig) {
  EXPECT_THROW(FixedStepClock(FixedStepConfig{0.0, 8}), core::Error);
  EXPECT_THROW(FixedStepClock(FixedStepConfig{-0.01, 8}), core::Error);
  EXPECT_THROW(FixedStepClock(FixedStepConfig{std::nan(""), 8}), core::Error);
  EXPECT_THROW(FixedStepClock(FixedStepConfig{0.02, 0}), core::Error);
}

}  // namespace
}  // namespace skitter::core
