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
  EXPECT_THROW(default_spider_config(3), std::invalid_argument);
  EXPECT_THROW(default_spider_config(10), std::invalid_argument);
  EXPECT_THROW(default_spider_config(0), std::invalid_argument);
  auto expect_bad = [](auto mutate, const char* field) {
    SpiderConfig c = default_spider_config(4);
    mutate(c);
    try {
      c.validate();
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expect_bad([&](SpiderConfig& c) { c.step.threshold = nan; }, "threshold");
  expect_bad([](SpiderConfig& c) { c.step.threshold = -1; }, "threshold");
  expect_bad([](SpiderConfig& c) { c.step.min_duration = 1.0f; }, "min_duration");
  expect_bad([](SpiderConfig& c) { c.rest_height = 0.0f; }, "rest_height");
  expect_bad([](SpiderConfig& c) { c.legs[1].tibia_length = 0.0f; }, "legs[1]");
  expect_bad([](SpiderConfig& c) { c.legs[2].home_local = glm::vec3(5, 0, 0); }, "reach");
  expect_bad([](SpiderConfig& c) { c.position_dynamics.frequency_hz = 0.0f; }, "frequency");
}

}  // namespace
}  // namespace skitter::anim
