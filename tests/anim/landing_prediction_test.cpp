#include "skitter/anim/landing_prediction.hpp"
#include "expect_math.hpp"
#include "skitter/core/math.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace skitter::anim {
namespace {

using skitter::core::kPi;

TEST(LandingPrediction, LinearMotionCarriesThePoint) {
  const BodyMotion motion{glm::vec3(0), glm::vec3(1, 0, 0.5f), glm::vec3(0)};
  EXPECT_VEC3_NEAR(predict_body_point(glm::vec3(0.3f, -0.2f, 0.1f), motion, 2.0f),
                   glm::vec3(2.3f, -0.2f, 1.1f), 1e-6f);
}

//  top view (x right, z down), centre c = (1, 0, 1), point p = c + (1, 0, 0)
//  a quarter turn about +Y (x -> -z) carries p to c + (0, 0, -1)
TEST(LandingPrediction, QuarterTurnAboutTheBodyCentre) {
  const BodyMotion motion{glm::vec3(1, 0, 1), glm::vec3(0), glm::vec3(0, kPi / 2, 0)};
  EXPECT_VEC3_NEAR(predict_body_point(glm::vec3(2, 0, 1), motion, 1.0f), glm::vec3(1, 0, 0), 1e-6f);
}

TEST(LandingPrediction, TurnAndTranslateTogether) {
  // Half a turn in 0.5 s while moving +Z at 2 m/s: p = c + R(pi)(1,0,0) + (0,0,1) = c + (-1, 0, 1).
  const BodyMotion motion{glm::vec3(0), glm::vec3(0, 0, 2), glm::vec3(0, 2 * kPi, 0)};
  EXPECT_VEC3_NEAR(predict_body_point(glm::vec3(1, 0, 0), motion, 0.5f), glm::vec3(-1, 0, 1),
                   1e-5f);
}

TEST(LandingPrediction, NonFiniteInputLeavesThePoint) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec3 p(1, 2, 3);
  EXPECT_EQ(
      predict_body_point(p, BodyMotion{glm::vec3(0), glm::vec3(nan, 0, 0), glm::vec3(0)}, 1.0f), p);
  EXPECT_EQ(predict_body_point(p, BodyMotion{}, std::numeric_limits<float>::infinity()), p);
}

TEST(LandingLead, ScalesWithVelocityAndIsCapped) {
  EXPECT_VEC3_NEAR(landing_lead(glm::vec3(0.4f, 0, 0), 0.25f, 1.0f), glm::vec3(0.1f, 0, 0), 1e-7f);
  // 3-4-5: |v * t| = 5 capped at 1 keeps the direction.
  EXPECT_VEC3_NEAR(landing_lead(glm::vec3(3, 0, 4), 1.0f, 1.0f), glm::vec3(0.6f, 0, 0.8f), 1e-6f);
  EXPECT_EQ(landing_lead(glm::vec3(0), 1.0f, 1.0f), glm::vec3(0));
  EXPECT_EQ(landing_lead(glm::vec3(std::numeric_limits<float>::quiet_NaN()), 1.0f, 1.0f),
            glm::vec3(0));
}

}  // namespace
}  // namespace skitter::anim
