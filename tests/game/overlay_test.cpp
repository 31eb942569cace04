// The overlay's logic that needs no GPU: slider values clamped to what the spider accepts, and
// the plot's ring buffer. (The widgets themselves are checked in frames by skitter_game_test.)

#include "overlay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "skitter/anim/spider_config.hpp"

namespace {

using skitter::game::clamp_tuning;
using skitter::game::PlotHistory;
using skitter::game::Tuning;
using skitter::game::TuningRanges;

// What Spider::set_dynamics / set_step_settings check: the whole config's validate().
void expect_accepted_by_spider(const Tuning& t) {
  skitter::anim::SpiderConfig config = skitter::anim::default_spider_config(t.legs);
  config.position_dynamics = t.body;
  config.step = t.step;
  EXPECT_NO_THROW(config.validate());
}

TEST(ClampTuning, DefaultTuningIsUnchanged) {
  const Tuning in;
  const Tuning out = clamp_tuning(in);
  EXPECT_EQ(out.body.frequency_hz, in.body.frequency_hz);
  EXPECT_EQ(out.body.damping, in.body.damping);
  EXPECT_EQ(out.body.response, in.body.response);
  EXPECT_EQ(out.step.threshold, in.step.threshold);
  EXPECT_EQ(out.step.height, in.step.height);
  EXPECT_EQ(out.step.duration, in.step.duration);
  EXPECT_EQ(out.step.min_duration, in.step.min_duration);
  EXPECT_EQ(out.legs, 4);
  expect_accepted_by_spider(out);
}

TEST(ClampTuning, ValuesAboveTheRangesGoToTheUpperEnds) {
  Tuning t;
  t.body = {100.0f, 50.0f, 9.0f};
  t.step.threshold = 3.0f;
  t.step.height = 2.0f;
  t.step.duration = 7.0f;
  t.legs = 100;
  const Tuning out = clamp_tuning(t);
  EXPECT_EQ(out.body.frequency_hz, 5.0f);
  EXPECT_EQ(out.body.damping, 2.0f);
  EXPECT_EQ(out.body.response, 3.0f);
  EXPECT_EQ(out.step.threshold, 0.6f);
  EXPECT_EQ(out.step.height, 0.4f);
  EXPECT_EQ(out.step.duration, 1.0f);
  EXPECT_EQ(out.legs, 8);
  expect_accepted_by_spider(out);
}

TEST(ClampTuning, ValuesBelowTheRangesGoToTheLowerEndsAndStayConsistent) {
  Tuning t;
  t.body = {-1.0f, -1.0f, -9.0f};
  t.step.threshold = -1.0f;
  t.step.height = -1.0f;
  t.step.duration = 0.0f;
  t.legs = -3;
  const Tuning out = clamp_tuning(t);
  EXPECT_EQ(out.body.frequency_hz, 0.1f);
  EXPECT_EQ(out.body.damping, 0.0f);
  EXPECT_EQ(out.body.response, -2.0f);
  EXPECT_EQ(out.step.threshold, 0.05f);
  EXPECT_EQ(out.step.height, 0.0f);
  EXPECT_EQ(out.step.duration, 0.1f);
  // The default min_duration 0.14 s exceeds the shortest duration 0.1 s: it follows it down, and
  // the gait's rest tolerance (default 0.03 m) stays below the 0.05 m threshold.
  EXPECT_EQ(out.step.min_duration, 0.1f);
  EXPECT_LT(skitter::anim::GaitSettings{}.rest_tolerance, out.step.threshold);
  EXPECT_EQ(out.legs, 4);
  expect_accepted_by_spider(out);
}

TEST(ClampTuning, NonFiniteValuesGoToTheLowerEnds) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Tuning t;
  t.body = {nan, inf, -inf};
  t.step.threshold = nan;
  t.step.height = inf;
  t.step.duration = nan;
  const Tuning out = clamp_tuning(t);
  EXPECT_EQ(out.body.frequency_hz, TuningRanges::kFrequencyMin);
  EXPECT_EQ(out.body.damping, TuningRanges::kDampingMin);
  EXPECT_EQ(out.body.response, TuningRanges::kResponseMin);
  EXPECT_EQ(out.step.threshold, TuningRanges::kThresholdMin);
  EXPECT_EQ(out.step.height, TuningRanges::kHeightMin);
  EXPECT_EQ(out.step.duration, TuningRanges::kDurationMin);
  expect_accepted_by_spider(out);
}

TEST(ClampTuning, OddLegCountsSnapUpToTheNextSupportedOne) {
  Tuning t;
  t.legs = 5;
  EXPECT_EQ(clamp_tuning(t).legs, 6);
  t.legs = 7;
  EXPECT_EQ(clamp_tuning(t).legs, 8);
  t.legs = 6;
  EXPECT_EQ(clamp_tuning(t).legs, 6);
}

TEST(ClampTuning, EveryCornerOfTheSliderRangesIsAcceptedByTheSpider) {
  using R = TuningRanges;
  for (float f : {R::kFrequencyMin, R::kFrequencyMax})
    for (float z : {R::kDampingMin, R::kDampingMax})
      for (float r : {R::kResponseMin, R::kResponseMax})
        for (float th : {R::kThresholdMin, R::kThresholdMax})
          for (float h : {R::kHeightMin, R::kHeightMax})
            for (float d : {R::kDurationMin, R::kDurationMax})
              for (int legs : {4, 6, 8}) {
                Tuning t;
                t.body = {f, z, r};
                t.step.threshold = th;
                t.step.height = h;
                t.step.duration = d;
                t.legs = legs;
                expect_accepted_by_spider(clamp_tuning(t));
              }
}

TEST(PlotHistory, SamplesAtThirtyHertzOfSimulatedTime) {
  PlotHistory h;
  // Frames at 60 Hz: every other frame is due a sample. Frames at t = 0, 1/60, ..., 59/60 s cover
  // 1 s: samples at 0, 1/30, ..., 29/30 s, 30 of them.
  for (int i = 0; i < 60; ++i) h.record(i / 60.0 + 1e-9, float(i), -float(i));
  EXPECT_EQ(h.size(), 30u);
  EXPECT_EQ(h.target(0), 0.0f);
  EXPECT_EQ(h.target(1), 2.0f);  // the frame at 2/60 s = 1/30 s
  EXPECT_EQ(h.body(29), -58.0f);
}

TEST(PlotHistory, KeepsTheLastFiveSecondsOldestFirst) {
  PlotHistory h;
  // 200 samples, one per 1/30 s: the ring keeps the last 150, i.e. samples 50 .. 199.
  for (int i = 0; i < 200; ++i) h.record(i / 30.0 + 1e-9, float(i), float(2 * i));
  ASSERT_EQ(h.size(), PlotHistory::kSamples);
  EXPECT_EQ(h.target(0), 50.0f);
  EXPECT_EQ(h.target(149), 199.0f);
  EXPECT_EQ(h.body(0), 100.0f);
  // The raw ring read from oldest() wraps to the same order.
  EXPECT_EQ(h.target_ring()[h.oldest()], 50.0f);
  EXPECT_EQ(h.target_ring()[(h.oldest() + 149) % PlotHistory::kSamples], 199.0f);
}

TEST(PlotHistory, ALongPauseFillsAtMostOneRing) {
  PlotHistory h;
  h.record(0.0, 1.0f, 1.0f);
  h.record(1e6, 2.0f, 3.0f);  // a paused debugger: bounded work, the ring holds the new value
  EXPECT_EQ(h.size(), PlotHistory::kSamples);
  EXPECT_EQ(h.target(PlotHistory::kSamples - 1), 2.0f);
  h.record(1e6 + 0.5 / 30.0, 4.0f, 4.0f);  // not yet due: half a sample period later
  EXPECT_EQ(h.target(PlotHistory::kSamples - 1), 2.0f);
}

}  // namespace
