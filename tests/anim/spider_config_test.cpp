#include "skitter/anim/spider_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace skitter::anim {
namespace {

TEST(SpiderConfig, DefaultsAreValidForFourSixEightLegs) {
  for (const int legs : {4, 6, 8}) {
    const SpiderConfig c = default_spider_config(legs);
    EXPECT_EQ(c.leg_count, legs);
    EXPECT_NO_THROW(c.validate());
  }
}

TEST(SpiderConfig, LegsMirrorLeftRightAndRunFrontToBack) {
  const SpiderConfig c = default_spider_config(6);
  for (int p = 0; p < 3; ++p) {
    const LegLayout& left = c.legs[2 * p];
    const LegLayout& right = c.legs[2 * p + 1];
    EXPECT_GT(left.hip_local.x, 0.0f) << "+X is the spider's left";
    EXPECT_FLOAT_EQ(left.hip_local.x, -right.hip_local.x);
    EXPECT_FLOAT_EQ(left.home_local.z, right.home_local.z);
    if (p > 0) {
      EXPECT_LT(c.legs[2 * p].home_local.z, c.legs[2 * p - 2].home_local.z);
    }
  }
}

TEST(SpiderConfig, AboutOneMetreAcrossWithFeetAtRestHeightBelowTheBody) {
  const SpiderConfig c = default_spider_config(4);
  float max_x = 0.0f;
  for (int i = 0; i < 4; ++i) {
    max_x = std::max(max_x, std::abs(c.legs[i].home_local.x));
    EXPECT_FLOAT_EQ(c.legs[i].home_local.y, -c.rest_height);
  }
  // Front legs at 45 degrees, 0.5 m out: 2 * 0.5 * sin 45 = 0.707 m between left and right feet.
  EXPECT_NEAR(2 * max_x, 2 * 0.5f * std::sin(0.785398f), 1e-5f);
}

TEST(SpiderConfig, RejectsBadValuesNamingTheField) {
  EXPECT_THROW(default_spider_config(3), anim::Error);
  EXPECT_THROW(default_spider_config(10), anim::Error);
  EXPECT_THROW(default_spider_config(0), anim::Error);
  auto expect_bad = [](auto mutate, const char* field) {
    SpiderConfig c = default_spider_config(4);
    mutate(c);
    try {
      c.validate();
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const anim::Error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Each message names the field by its creature-file key path and shows the bad value.
  expect_bad([&](SpiderConfig& c) { c.step.threshold = nan; }, "/step/threshold: must be > 0");
  expect_bad([](SpiderConfig& c) { c.step.threshold = -1; },
             "/step/threshold: must be > 0 (got -1)");
  expect_bad([](SpiderConfig& c) { c.step.min_duration = 1.0f; }, "/step/min_duration");
  expect_bad([](SpiderConfig& c) { c.rest_height = 0.0f; }, "/body/rest_height");
  expect_bad([](SpiderConfig& c) { c.legs[1].bone_lengths[2] = -0.2f; },
             "/legs/1/bones/2/length: must be > 0 (got -0.2)");
  expect_bad([](SpiderConfig& c) { c.legs[1].bone_count = 6; }, "/legs/1/bones: must hold 2 to 5");
  expect_bad([](SpiderConfig& c) { c.legs[2].home_local = glm::vec3(5, 0, 0); }, "/legs/2/home");
  expect_bad([&](SpiderConfig& c) { c.legs[0].knee_direction.y = nan; }, "/legs/0/knee/1");
  expect_bad([](SpiderConfig& c) { c.position_dynamics.frequency_hz = 0.0f; },
             "/dynamics/position/frequency_hz");
  expect_bad([](SpiderConfig& c) { c.gait.max_airborne_fraction = 0.7f; },
             "/gait/max_airborne_fraction");
  expect_bad([](SpiderConfig& c) { c.gait.rest_tolerance = 0.5f; }, "/gait/rest_tolerance");
  expect_bad([](SpiderConfig& c) { c.leg_count = 1; }, "/legs: must hold 2 to 16 legs (got 1)");
  expect_bad([](SpiderConfig& c) { c.leg_count = 17; }, "/legs");
  // The error carries the path and the reason apart, for creature files.
  SpiderConfig c = default_spider_config(4);
  c.walk_speed = 0.0f;
  try {
    c.validate();
    ADD_FAILURE() << "accepted walk_speed 0";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "/speeds/walk");
    EXPECT_EQ(e.reason(), "must be > 0 (got 0)");
  }
}

}  // namespace
}  // namespace skitter::anim
