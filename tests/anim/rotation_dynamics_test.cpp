#include "skitter/anim/rotation_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "dynamics_reference.hpp"
#include "skitter/anim/second_order_dynamics.hpp"

namespace skitter::anim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

float length(const glm::quat& q) {
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

// The rotation angle of q about axis (unit), in (-pi, pi], assuming q rotates about that axis.
float angle_about(const glm::quat& q, const glm::vec3& axis) {
  const float s = glm::dot(glm::vec3(q.x, q.y, q.z), axis);
  return 2.0f * std::atan2(s, q.w);
}

// The angle between two orientations, treating q and -q as the same.
float angle_between(const glm::quat& a, const glm::quat& b) {
  const float d = std::min(1.0f, std::abs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z));
  return 2.0f * std::acos(d);
}

TEST(RotationDynamics, FixedAxisEqualsTheScalarDynamicsOfTheAngle) {
  // Ramp-stop in angle about a tilted axis: theta(t) = min(t, 1.5) rad.
  const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, 2.0f, -0.5f));
  for (const DynamicsMethod m : {DynamicsMethod::kExact, DynamicsMethod::kSeed}) {
    for (const DynamicsParams& p :
         {DynamicsParams{1.0f, 0.15f, 2.0f}, DynamicsParams{0.5f, 0.5f, 1.0f},
          DynamicsParams{2.0f, 1.4f, -0.5f}}) {
      SCOPED_TRACE(::testing::Message() << to_string(m) << " zeta " << p.damping);
      RotationDynamics rotation(p, glm::angleAxis(0.0f, axis), m);
      ScalarDynamics angle(p, 0.0f, m);
      const float dt = 1.0f / 60.0f;
      for (int i = 1; i <= 240; ++i) {
        const float theta = std::min(i * dt, 1.5f);
        const glm::quat q = rotation.update(dt, glm::angleAxis(theta, axis));
        const float expected = angle.update(dt, theta);
        ASSERT_NEAR(angle_about(q, axis), expected, 2e-5f) << "step " << i;
        // No motion off the axis, and the angular velocity is the angle's rate along the axis.
        ASSERT_NEAR(glm::length(glm::cross(glm::vec3(q.x, q.y, q.z), axis)), 0.0f, 1e-5f);
        const glm::vec3 w = rotation.angular_velocity();
        ASSERT_NEAR(glm::dot(w, axis), angle.velocity(),
                    1e-3f * std::max(1.0f, std::abs(angle.velocity())));
        ASSERT_NEAR(glm::length(glm::cross(w, axis)), 0.0f, 1e-4f);
      }
    }
  }
}

TEST(RotationDynamics, FixedAxisMatchesTheContinuousSolution) {
  // Independent of the scalar code: the RK4 reference for the angle.
  const glm::vec3 axis(0.0f, 1.0f, 0.0f);
  const double dt = 1.0 / 30;
  const auto ref = testing::reference_response({1.0, 0.5, 1.0}, testing::ramp_stop_input, dt, 120);
  RotationDynamics r({1.0f, 0.5f, 1.0f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  for (int i = 1; i <= 120; ++i) {
    const float theta = static_cast<float>(testing::ramp_stop_input(i * dt));
    const glm::quat q = r.update(static_cast<float>(dt), glm::angleAxis(theta, axis));
    ASSERT_NEAR(angle_about(q, axis), ref[i].y, 5e-5);
  }
}

TEST(RotationDynamics, GivenAngularVelocityOnAFixedAxisEqualsScalarWithVelocity) {
  const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  const DynamicsParams p{1.5f, 0.4f, 1.5f};
  RotationDynamics rotation(p, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  ScalarDynamics angle(p, 0.0f);
  const float dt = 1.0f / 50.0f;
  for (int i = 1; i <= 100; ++i) {
    const float theta = std::sin(0.9f * i * dt);
    const float rate = 0.9f * std::cos(0.9f * i * dt);
    const glm::quat q = rotation.update(dt, glm::angleAxis(theta, axis), axis * rate);
    ASSERT_NEAR(angle_about(q, axis), angle.update(dt, theta, rate), 2e-5f);
  }
}

TEST(RotationDynamics, StaysUnitLengthOverManyRandomSteps) {
  std::mt19937 rng(1234);
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  std::uniform_real_distribution<float> step(1.0f / 240.0f, 1.0f / 20.0f);
  for (const DynamicsMethod m : {DynamicsMethod::kExact, DynamicsMethod::kSeed}) {
    RotationDynamics r({2.0f, 0.3f, 1.5f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), m);
    glm::quat target(1.0f, 0.0f, 0.0f, 0.0f);
    float worst = 0.0f;
    for (int i = 0; i < 100000; ++i) {
      if (i % 7 == 0) target = glm::quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
      // The seed method is only stable at small steps (as in the thesis).
      const float dt = m == DynamicsMethod::kSeed ? 1.0f / 240.0f : step(rng);
      const glm::quat q = r.update(dt, target);  // targets unnormalised on purpose
      worst = std::max(worst, std::abs(length(q) - 1.0f));
      ASSERT_TRUE(
          std::isfinite(r.angular_velocity().x + r.angular_velocity().y + r.angular_velocity().z));
    }
    EXPECT_LT(worst, 1e-6f) << to_string(m);
  }
}

TEST(RotationDynamics, NegatedTargetGivesTheSameMotion) {
  // q and -q are the same orientation: the output sequence must not differ.
  RotationDynamics a({1.0f, 0.3f, 2.0f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  RotationDynamics b({1.0f, 0.3f, 2.0f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));
  for (int i = 1; i <= 200; ++i) {
    const glm::quat target =
        glm::angleAxis(0.02f * i, axis) * glm::angleAxis(2.5f, glm::vec3(0, 0, 1));
    const glm::quat qa = a.update(1.0f / 60.0f, target);
    const glm::quat qb = b.update(1.0f / 60.0f, -target);
    ASSERT_NEAR(qa.w, qb.w, 1e-6f);
    ASSERT_NEAR(qa.x, qb.x, 1e-6f);
    ASSERT_NEAR(qa.y, qb.y, 1e-6f);
    ASSERT_NEAR(qa.z, qb.z, 1e-6f);
  }
}

TEST(RotationDynamics, TakesTheShortWayRound) {
  // A target 350 degrees about y is -10 degrees: the output turns by about 10 degrees (plus the
  // response's overshoot), never sweeping the long way through 180.
  //
  //          0 deg (start)
  //           |
  //   -10 deg / <- target (the short way)        long way: 350 deg through 180
  RotationDynamics r({1.0f, 0.5f, 1.0f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  const glm::quat start(1.0f, 0.0f, 0.0f, 0.0f);
  const glm::quat target = glm::angleAxis(glm::radians(350.0f), glm::vec3(0, 1, 0));
  float farthest = 0.0f;
  for (int i = 0; i < 300; ++i) {
    farthest = std::max(farthest, angle_between(r.update(1.0f / 60.0f, target), start));
  }
  EXPECT_LT(farthest, glm::radians(15.0f));
  EXPECT_NEAR(angle_between(r.value(), target), 0.0f, 1e-3f);
  EXPECT_LT(angle_about(r.value(), glm::vec3(0, 1, 0)), 0.0f);  // turned negative about y
}

TEST(RotationDynamics, OutputKeepsAContinuousSign) {
  RotationDynamics r({3.0f, 0.2f, 1.0f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  glm::quat previous = r.value();
  for (int i = 1; i <= 500; ++i) {
    const glm::quat q = r.update(1.0f / 60.0f, glm::angleAxis(0.05f * i, glm::vec3(0, 0, 1)));
    ASSERT_GE(q.w * previous.w + q.x * previous.x + q.y * previous.y + q.z * previous.z, 0.0f);
    previous = q;
  }
}

TEST(RotationDynamics, UnusableTargetHoldsTheLastOne) {
  for (const DynamicsMethod m : {DynamicsMethod::kExact, DynamicsMethod::kSeed}) {
    const glm::quat good = glm::angleAxis(0.7f, glm::vec3(0, 1, 0));
    RotationDynamics held({1.0f, 0.5f, 1.0f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), m);
    RotationDynamics reference({1.0f, 0.5f, 1.0f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), m);
    held.update(0.02f, good);
    reference.update(0.02f, good);
    const glm::quat bad[] = {glm::quat(kNaN, 0, 0, 0), glm::quat(0, 0, 0, 0),
                             glm::quat(1, std::numeric_limits<float>::infinity(), 0, 0)};
    for (int i = 0; i < 30; ++i) {
      const glm::quat a = held.update(0.02f, bad[i % 3]);
      const glm::quat b = reference.update(0.02f, good);
      ASSERT_EQ(a, b);
    }
    // A non-finite target angular velocity is ignored.
    const glm::quat a = held.update(0.02f, good, glm::vec3(kNaN, 0, 0));
    EXPECT_EQ(a, reference.update(0.02f, good));
  }
}

TEST(RotationDynamics, ZeroStepChangesNothing) {
  RotationDynamics r({}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  r.update(0.1f, glm::angleAxis(1.0f, glm::vec3(1, 0, 0)));
  const glm::quat q = r.value();
  const glm::vec3 w = r.angular_velocity();
  for (const float dt : {0.0f, -1.0f, kNaN}) {
    EXPECT_EQ(r.update(dt, glm::angleAxis(-2.0f, glm::vec3(0, 1, 0))), q);
    EXPECT_EQ(r.angular_velocity(), w);
  }
}

TEST(RotationDynamics, HugeStepSettlesOntoTarget) {
  RotationDynamics r({1.0f, 0.5f, 1.0f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  const glm::quat target = glm::angleAxis(2.0f, glm::normalize(glm::vec3(1, 1, 1)));
  r.update(1e6f, target);
  EXPECT_NEAR(angle_between(r.value(), target), 0.0f, 1e-3f);
  EXPECT_LT(glm::length(r.angular_velocity()), 1e-5f);
}

TEST(RotationDynamics, ResetTeleportsAndNormalises) {
  RotationDynamics r({}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  for (int i = 0; i < 20; ++i) r.update(0.02f, glm::angleAxis(1.0f, glm::vec3(0, 0, 1)));
  r.reset(glm::quat(0.0f, 0.0f, 2.0f, 0.0f));  // 180 deg about y, not unit length
  EXPECT_EQ(r.value(), glm::quat(0.0f, 0.0f, 1.0f, 0.0f));
  EXPECT_EQ(r.previous_target(), glm::quat(0.0f, 0.0f, 1.0f, 0.0f));
  EXPECT_EQ(r.angular_velocity(), glm::vec3(0.0f));
  const glm::quat q = r.update(0.02f, glm::quat(0.0f, 0.0f, 1.0f, 0.0f));
  EXPECT_NEAR(angle_between(q, glm::quat(0.0f, 0.0f, 1.0f, 0.0f)), 0.0f, 1e-6f);
}

TEST(RotationDynamics, InvalidArgumentsThrow) {
  const glm::quat identity(1.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_THROW(RotationDynamics({0.0f, 0.5f, 1.0f}, identity), anim::Error);
  EXPECT_THROW(RotationDynamics({1.0f, -1.0f, 1.0f}, identity), anim::Error);
  EXPECT_THROW(RotationDynamics({1.0f, 0.5f, kNaN}, identity), anim::Error);
  EXPECT_THROW(RotationDynamics({}, glm::quat(0, 0, 0, 0)), anim::Error);
  EXPECT_THROW(RotationDynamics({}, glm::quat(kNaN, 0, 0, 0)), anim::Error);
  EXPECT_THROW(RotationDynamics({}, identity, static_cast<DynamicsMethod>(9)), anim::Error);
  RotationDynamics r({1.0f, 0.5f, 1.0f}, identity);
  EXPECT_THROW(r.set_params({-2.0f, 0.5f, 1.0f}), anim::Error);
  EXPECT_EQ(r.params().frequency_hz, 1.0f);
  EXPECT_THROW(r.reset(glm::quat(0, 0, 0, 0)), anim::Error);
  EXPECT_EQ(r.value(), identity);
}

}  // namespace
}  // namespace skitter::anim
