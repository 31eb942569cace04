#include "skitter/anim/dynamics_coefficients.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "dynamics_reference.hpp"

namespace skitter::anim {
namespace {

using testing::ReferenceParams;
using testing::ReferenceState;
using testing::rk4_interval;

constexpr double kPi = std::numbers::pi;

double omega_of(const DynamicsParams& p) {
  return 2.0 * kPi * p.frequency_hz;
}

// Relative closeness for coefficients of very different sizes.
void expect_close(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::max(1.0, std::abs(expected))) << what;
}

TEST(DynamicsCoefficients, UndampedIsARotationOfPhaseSpace) {
  // zeta = 0: e'' = -omega^2 e, so Phi = [[cos wt, sin(wt)/w], [-w sin wt, cos wt]].
  const DynamicsParams p{2.0f, 0.0f, 0.0f};
  const double w = omega_of(p);
  for (const double dt : {1e-4, 1.0 / 240, 1.0 / 30, 0.7, 13.0}) {
    SCOPED_TRACE(dt);
    const DynamicsCoefficients c = DynamicsCoefficients::exact(p, dt);
    expect_close(c.value_from_offset, std::cos(w * dt), 1e-12, "Phi11");
    expect_close(c.value_from_velocity, std::sin(w * dt) / w, 1e-12, "Phi12");
    expect_close(c.velocity_from_offset, -w * std::sin(w * dt), 1e-12, "Phi21");
    expect_close(c.velocity_from_velocity, std::cos(w * dt), 1e-12, "Phi22");
  }
}

TEST(DynamicsCoefficients, CriticallyDampedMatchesItsClosedForm) {
  // zeta = 1: e(t) = (e0 + (e0' + w e0) t) exp(-w t), worked out column by column.
  const DynamicsParams p{1.5f, 1.0f, 1.0f};
  const double w = omega_of(p);
  for (const double dt : {1e-5, 1.0 / 144, 1.0 / 30, 0.5, 3.0}) {
    SCOPED_TRACE(dt);
    const double d = std::exp(-w * dt);
    const DynamicsCoefficients c = DynamicsCoefficients::exact(p, dt);
    expect_close(c.value_from_offset, (1.0 + w * dt) * d, 1e-12, "Phi11");
    expect_close(c.value_from_velocity, dt * d, 1e-12, "Phi12");
    expect_close(c.velocity_from_offset, -w * w * dt * d, 1e-12, "Phi21");
    expect_close(c.velocity_from_velocity, (1.0 - w * dt) * d, 1e-12, "Phi22");
  }
}

TEST(DynamicsCoefficients, DeterminantIsExpOfTraceForEveryDampingRegime) {
  // Liouville: det(exp(A dt)) = exp(trace(A) dt) = exp(-2 zeta w dt).
  for (const float zeta : {0.0f, 0.15f, 0.5f, 0.999f, 1.0f, 1.001f, 1.4f, 5.0f, 200.0f}) {
    for (const double dt : {1e-6, 1.0 / 240, 1.0 / 60, 1.0 / 30, 0.3}) {
      SCOPED_TRACE(::testing::Message() << "zeta " << zeta << " dt " << dt);
      const DynamicsParams p{3.0f, zeta, 0.5f};
      const DynamicsCoefficients c = DynamicsCoefficients::exact(p, dt);
      const double det = c.value_from_offset * c.velocity_from_velocity -
                         c.value_from_velocity * c.velocity_from_offset;
      const double expected = std::exp(-2.0 * zeta * omega_of(p) * dt);
      EXPECT_NEAR(det, expected, 1e-9 + 1e-9 * expected);
    }
  }
}

// Applies c to one interval and compares with the independent RK4 for the same interval.
void expect_matches_rk4(const DynamicsParams& p, double dt, ReferenceState s, double x0,
                        double x1) {
  const DynamicsCoefficients c = DynamicsCoefficients::exact(p, dt);
  double y = s.y, yd = s.yd;
  advance_exact(c, x0, x1 - x0, y, yd);
  const ReferenceState r = rk4_interval({p.frequency_hz, p.damping, p.response}, s, x0, x1, dt);
  EXPECT_NEAR(y, r.y, 1e-9 * std::max(1.0, std::abs(r.y)));
  EXPECT_NEAR(yd, r.yd, 1e-8 * std::max(1.0, std::abs(r.yd)));
}

TEST(DynamicsCoefficients, OneStepMatchesRungeKuttaInEveryRegime) {
  const ReferenceState start{0.3, -1.2};
  for (const float zeta : {0.0f, 0.05f, 0.3f, 0.5f, 0.9999f, 1.0f, 1.0001f, 1.4f, 3.0f}) {
    for (const float r : {-0.5f, 0.0f, 1.0f, 2.0f}) {
      for (const double dt : {1.0 / 240, 1.0 / 30, 0.25}) {
        SCOPED_TRACE(::testing::Message() << "zeta " << zeta << " r " << r << " dt " << dt);
        expect_matches_rk4({2.0f, zeta, r}, dt, start, 0.1, 0.9);
      }
    }
  }
}

TEST(DynamicsCoefficients, SeriesAndClosedFormAgreeAtTheirBoundary) {
  // The short-step series is used below omega * (1 + 2 zeta) * dt = 0.5.
  for (const float zeta : {0.0f, 0.5f, 1.0f, 2.0f}) {
    const DynamicsParams p{1.0f, zeta, 1.5f};
    const double boundary = 0.5 / (omega_of(p) * (1.0 + 2.0 * zeta));
    const DynamicsCoefficients below = DynamicsCoefficients::exact(p, boundary * (1 - 1e-9));
    const DynamicsCoefficients above = DynamicsCoefficients::exact(p, boundary * (1 + 1e-9));
    SCOPED_TRACE(zeta);
    expect_close(below.value_from_offset, above.value_from_offset, 1e-8, "Phi11");
    expect_close(below.value_from_velocity, above.value_from_velocity, 1e-8, "Phi12");
    expect_close(below.velocity_from_offset, above.velocity_from_offset, 1e-8, "Phi21");
    expect_close(below.velocity_from_velocity, above.velocity_from_velocity, 1e-8, "Phi22");
    expect_close(below.value_from_change, above.value_from_change, 1e-8, "value_from_change");
    expect_close(below.velocity_from_change, above.velocity_from_change, 1e-8,
                 "velocity_from_change");
  }
}

TEST(DynamicsCoefficients, ContinuousAcrossCriticalDamping) {
  for (const double dt : {1.0 / 240, 1.0 / 30, 2.0}) {
    const DynamicsCoefficients under = DynamicsCoefficients::exact({1.0f, 0.9999999f, 2.0f}, dt);
    const DynamicsCoefficients critical = DynamicsCoefficients::exact({1.0f, 1.0f, 2.0f}, dt);
    const DynamicsCoefficients over = DynamicsCoefficients::exact({1.0f, 1.0000001f, 2.0f}, dt);
    SCOPED_TRACE(dt);
    for (const DynamicsCoefficients* c : {&under, &over}) {
      expect_close(c->value_from_offset, critical.value_from_offset, 1e-5, "Phi11");
      expect_close(c->value_from_velocity, critical.value_from_velocity, 1e-5, "Phi12");
      expect_close(c->velocity_from_offset, critical.velocity_from_offset, 1e-5, "Phi21");
      expect_close(c->velocity_from_velocity, critical.velocity_from_velocity, 1e-5, "Phi22");
      expect_close(c->value_from_change, critical.value_from_change, 1e-5, "value_from_change");
      expect_close(c->velocity_from_change, critical.velocity_from_change, 1e-5,
                   "velocity_from_change");
    }
  }
}

TEST(DynamicsCoefficients, TinyStepGivesTheImpulseResponseOfAJump) {
  // An input jump of 1 in a vanishing time: y stays put, y' jumps by k3/k2 (integrate the ODE over
  // the jump: k2 * [y'] = k3 * [x]).
  const DynamicsParams p{2.0f, 0.3f, 1.5f};
  const DynamicsCoefficients c = DynamicsCoefficients::exact(p, 1e-9);
  EXPECT_NEAR(c.value_from_offset, 1.0, 1e-6);
  EXPECT_NEAR(c.velocity_from_velocity, 1.0, 1e-6);
  EXPECT_NEAR(c.value_from_change, 0.0, 1e-6);
  EXPECT_NEAR(c.velocity_from_change, p.k3() / p.k2(), 1e-6 * p.k3() / p.k2());
}

TEST(DynamicsCoefficients, LongStepsSettleWithoutOverflow) {
  // After many time constants the output sits on the (linear) input's particular solution:
  // y_next = x_end + (k3 - k1) * change / dt, y'_next = change / dt.
  for (const float zeta : {0.2f, 1.0f, 1.5f, 1000.0f}) {
    for (const double dt : {1e4, 1e6, 1e30}) {
      SCOPED_TRACE(::testing::Message() << "zeta " << zeta << " dt " << dt);
      const DynamicsParams p{5.0f, zeta, 2.0f};
      const DynamicsCoefficients c = DynamicsCoefficients::exact(p, dt);
      ASSERT_TRUE(c.advances);
      EXPECT_NEAR(c.value_from_offset, 0.0, 1e-12);
      EXPECT_NEAR(c.value_from_velocity, 0.0, 1e-12);
      EXPECT_NEAR(c.velocity_from_offset, 0.0, 1e-12);
      EXPECT_NEAR(c.velocity_from_velocity, 0.0, 1e-12);
      EXPECT_NEAR(c.value_from_change, 1.0 + (p.k3() - p.k1()) / dt, 1e-12);
      EXPECT_NEAR(c.velocity_from_change, 1.0 / dt, 1e-12);
    }
  }
}

TEST(DynamicsCoefficients, InfiniteStepIsTheSettledMapEvenUndamped) {
  const DynamicsCoefficients c =
      DynamicsCoefficients::exact({1.0f, 0.0f, 1.0f}, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(c.ready);
  EXPECT_TRUE(c.advances);
  EXPECT_EQ(c.value_from_offset, 0.0);
  EXPECT_EQ(c.value_from_velocity, 0.0);
  EXPECT_EQ(c.value_from_change, 1.0);
  EXPECT_EQ(c.velocity_from_offset, 0.0);
  EXPECT_EQ(c.velocity_from_velocity, 0.0);
  EXPECT_EQ(c.velocity_from_change, 0.0);
}

TEST(DynamicsCoefficients, NoTimePassesForZeroNegativeOrNaNStep) {
  for (const double dt : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN()}) {
    const DynamicsCoefficients c = DynamicsCoefficients::exact({}, dt);
    EXPECT_TRUE(c.ready);
    EXPECT_FALSE(c.advances);
  }
  EXPECT_FALSE(DynamicsCoefficients{}.ready);
}

TEST(DynamicsCoefficients, InvalidParamsThrow) {
  EXPECT_THROW(DynamicsCoefficients::exact({0.0f, 0.5f, 1.0f}, 0.01), anim::Error);
  EXPECT_THROW(DynamicsCoefficients::exact({1.0f, -1.0f, 1.0f}, 0.01), anim::Error);
  EXPECT_THROW(
      DynamicsCoefficients::exact({1.0f, 0.5f, std::numeric_limits<float>::quiet_NaN()}, 0.01),
      anim::Error);
}

}  // namespace
}  // namespace skitter::anim
