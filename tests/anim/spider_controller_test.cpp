#include "skitter/anim/spider_controller.hpp"
#include "skitter/core/math.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace skitter::anim {
namespace {

using skitter::core::kPi;

TEST(SpiderController, ForwardInputMovesTargetAtWalkSpeedAlongHeading) {
  const SpiderConfig c = default_spider_config(4);
  SpiderController controller(c, glm::vec3(0), kPi / 2);  // facing +X
  for (int i = 0; i < 50; ++i) controller.apply_input(SpiderInput{1, 0, 0, false}, 0.02f);
  EXPECT_NEAR(controller.target_position().x, c.walk_speed * 1.0f, 1e-5f);
  EXPECT_NEAR(controller.target_position().z, 0.0f, 1e-5f);
}

TEST(SpiderController, RunIsFasterAndDiagonalIsNot) {
  const SpiderConfig c = default_spider_config(4);
  SpiderController run(c, glm::vec3(0), 0.0f);
  run.apply_input(SpiderInput{1, 0, 0, true}, 1.0f);
  EXPECT_NEAR(run.target_position().z, c.run_speed, 1e-5f);
  SpiderController diagonal(c, glm::vec3(0), 0.0f);
  diagonal.apply_input(SpiderInput{1, 1, 0, false}, 1.0f);
  EXPECT_NEAR(glm::length(diagonal.target_position()), c.walk_speed, 1e-5f);
  // Facing +Z with +X on the left, strafing right moves towards -X.
  EXPECT_LT(diagonal.target_position().x, 0.0f);
}

TEST(SpiderController, TurnRightDecreasesYawAtTurnSpeed) {
  const SpiderConfig c = default_spider_config(4);
  SpiderController controller(c, glm::vec3(0), 0.0f);
  controller.apply_input(SpiderInput{0, 0, 1, false}, 0.5f);
  EXPECT_NEAR(controller.target_yaw(), -0.5f * c.turn_speed, 1e-6f);
}

// Forward at v while turning at w traces a circle of radius v / w. Starting at the origin facing +Z
// and turning left (yaw growing), the centre is at (R, 0, 0) and after time t the target is at
// (R - R cos(w t), 0, R sin(w t)), at any step size.
TEST(SpiderController, TurningWhileWalkingTracesTheExactCircle) {
  const SpiderConfig c = default_spider_config(4);
  const float w = 0.5f * c.turn_speed, radius = c.walk_speed / w;
  for (const float dt : {1.0f / 30.0f, 1.0f / 240.0f}) {
    SpiderController controller(c, glm::vec3(0), 0.0f);
    const int steps = static_cast<int>(std::lround(2.0f / dt));
    for (int i = 0; i < steps; ++i) controller.apply_input(SpiderInput{1, 0, -0.5f, false}, dt);
    EXPECT_NEAR(controller.target_position().x, radius - radius * std::cos(w * 2.0f), 1e-5f);
    EXPECT_NEAR(controller.target_position().z, radius * std::sin(w * 2.0f), 1e-5f);
    EXPECT_NEAR(controller.target_yaw(), w * 2.0f, 1e-5f);
  }
}

TEST(SpiderController, BadInputIsIgnored) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  SpiderController controller(default_spider_config(4), glm::vec3(1, 0, 2), 0.0f);
  controller.apply_input(SpiderInput{nan, 5.0f, nan, false}, 0.1f);  // strafe clamped to 1
  EXPECT_TRUE(std::isfinite(controller.target_position().x));
  controller.apply_input(SpiderInput{1, 0, 0, false}, nan);
  controller.set_target(glm::vec3(nan), nan);
  controller.update(nan);
  EXPECT_TRUE(std::isfinite(controller.target_position().x));
  EXPECT_TRUE(std::isfinite(controller.body_planar_position().x));
}

TEST(SpiderController, RejectsNonFiniteStart) {
  EXPECT_THROW(SpiderController(default_spider_config(4), glm::vec3(std::nanf(""), 0, 0), 0.0f),
               anim::Error);
}

// With r = 0 the body is the classic second-order system x = y + k1 y' + k2 y''. A unit step of the
// target overshoots by exp(-pi zeta / sqrt(1 - zeta^2)) at t = pi / (omega sqrt(1 - zeta^2)).
TEST(SpiderController, BodyOvershootsATargetStepAsTheSecondOrderSystemPredicts) {
  SpiderConfig c = default_spider_config(4);
  c.position_dynamics = DynamicsParams{0.5f, 0.5f, 0.0f};
  SpiderController controller(c, glm::vec3(0), 0.0f);
  controller.set_target(glm::vec3(1, 0, 0), 0.0f);
  const float dt = 0.001f;
  float peak = 0.0f, peak_time = 0.0f;
  for (int i = 1; i <= 4000; ++i) {
    controller.update(dt);
    if (controller.body_planar_position().x > peak) {
      peak = controller.body_planar_position().x;
      peak_time = i * dt;
    }
  }
  const float zeta = 0.5f, omega = 2 * kPi * 0.5f;
  const float root = std::sqrt(1 - zeta * zeta);
  // The step is taken as a ramp over the first 1 ms step, which delays the response by ~dt/2.
  EXPECT_NEAR(peak - 1.0f, std::exp(-kPi * zeta / root), 2e-3f);
  EXPECT_NEAR(peak_time, kPi / (omega * root), 3e-3f);
  for (int i = 0; i < 20000; ++i) controller.update(dt);
  EXPECT_NEAR(controller.body_planar_position().x, 1.0f, 1e-4f);
}

}  // namespace
}  // namespace skitter::anim
