#include "skitter/anim/spider_body.hpp"
#include "skitter/core/math.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <array>
#include <cmath>

namespace skitter::anim {
namespace {

using skitter::core::kPi;

TEST(SpiderBody, AimOverLevelFeetIsRestHeightAboveThemAndLevel) {
  const SpiderConfig c = default_spider_config(4);
  const SpiderBody body(c, glm::vec3(0, 1, 0), glm::quat(1, 0, 0, 0));
  const std::array<glm::vec3, 4> feet{glm::vec3(0.4f, 2, 0.4f), glm::vec3(-0.4f, 2, 0.4f),
                                      glm::vec3(0.4f, 2, -0.4f), glm::vec3(-0.4f, 2, -0.4f)};
  const BodyAim aim = body.aim(0.1f, -0.2f, 0.0f, feet, -100.0f);
  EXPECT_TRUE(aim.from_feet);
  EXPECT_NEAR(aim.height, 2.0f + c.rest_height, 1e-5f);
  EXPECT_NEAR(std::abs(aim.orientation.w), 1.0f, 1e-6f);
}

// Feet on the plane y = 0.2 x. Its unit normal is n = (-0.2, 1, 0) / sqrt(1.04). Sitting
// rest_height above it along n at x = 0: p.y = rest / n.y = rest * sqrt(1.04).
TEST(SpiderBody, AimOnASlopeTiltsToItsNormal) {
  const SpiderConfig c = default_spider_config(4);
  const SpiderBody body(c, glm::vec3(0), glm::quat(1, 0, 0, 0));
  const std::array<glm::vec3, 4> feet{glm::vec3(0.5f, 0.1f, 0.5f), glm::vec3(-0.5f, -0.1f, 0.5f),
                                      glm::vec3(0.5f, 0.1f, -0.5f), glm::vec3(-0.5f, -0.1f, -0.5f)};
  const BodyAim aim = body.aim(0.0f, 0.0f, 0.0f, feet, 0.0f);
  EXPECT_NEAR(aim.height, c.rest_height * std::sqrt(1.04f), 1e-5f);
  const glm::vec3 up = aim.orientation * glm::vec3(0, 1, 0);
  EXPECT_NEAR(up.x, -0.2f / std::sqrt(1.04f), 1e-5f);
  EXPECT_NEAR(up.y, 1.0f / std::sqrt(1.04f), 1e-5f);
  EXPECT_NEAR(up.z, 0.0f, 1e-6f);
}

TEST(SpiderBody, AimKeepsTheRequestedYaw) {
  const SpiderConfig c = default_spider_config(4);
  const SpiderBody body(c, glm::vec3(0), glm::quat(1, 0, 0, 0));
  const std::array<glm::vec3, 4> feet{glm::vec3(1, 0, 1), glm::vec3(-1, 0, 1), glm::vec3(1, 0, -1),
                                      glm::vec3(-1, 0, -1)};
  const BodyAim aim = body.aim(0, 0, kPi / 2, feet, 0.0f);
  const glm::vec3 forward = aim.orientation * glm::vec3(0, 0, 1);
  EXPECT_NEAR(forward.x, 1.0f, 1e-6f);  // a quarter turn about +Y faces +X
}

TEST(SpiderBody, TooSteepPlaneIsLimitedToMaxTilt) {
  const SpiderConfig c = default_spider_config(4);
  const SpiderBody body(c, glm::vec3(0), glm::quat(1, 0, 0, 0));
  // y = 3 x: about 72 degrees.
  const std::array<glm::vec3, 3> feet{glm::vec3(1, 3, 0), glm::vec3(-1, -3, 1),
                                      glm::vec3(0, 0, -1)};
  const BodyAim aim = body.aim(0, 0, 0, feet, 0.0f);
  const glm::vec3 up = aim.orientation * glm::vec3(0, 1, 0);
  EXPECT_NEAR(std::acos(up.y), SpiderBody::kMaxTiltRadians, 1e-4f);
}

TEST(SpiderBody, CollinearFeetFallBackToTheGroundBelow) {
  const SpiderConfig c = default_spider_config(4);
  const SpiderBody body(c, glm::vec3(0), glm::quat(1, 0, 0, 0));
  const std::array<glm::vec3, 3> feet{glm::vec3(0, 0, 0), glm::vec3(1, 0.5f, 0),
                                      glm::vec3(2, 1, 0)};
  const BodyAim aim = body.aim(0, 0, 0, feet, 0.7f);
  EXPECT_FALSE(aim.from_feet);
  EXPECT_NEAR(aim.height, 0.7f + c.rest_height, 1e-6f);
}

TEST(SpiderBody, HeightSettlesOnTheAim) {
  const SpiderConfig c = default_spider_config(4);
  SpiderBody body(c, glm::vec3(0, 0, 0), glm::quat(1, 0, 0, 0));
  BodyAim aim;
  aim.height = 0.5f;
  for (int i = 0; i < 500; ++i) body.update(0.02f, 1.0f, 2.0f, aim);
  EXPECT_NEAR(body.position().y, 0.5f, 1e-4f);
  EXPECT_EQ(body.position().x, 1.0f);
  EXPECT_EQ(body.position().z, 2.0f);
}

}  // namespace
}  // namespace skitter::anim
