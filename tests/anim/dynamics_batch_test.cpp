#include "skitter/anim/dynamics_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dynamics_reference.hpp"

namespace skitter::anim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Lanes {
  std::vector<float> inputs, input_velocities, values, velocities, previous_inputs;
  explicit Lanes(std::size_t n)
      : inputs(n, 0.0f), values(n, 0.0f), velocities(n, 0.0f), previous_inputs(n, 0.0f) {}
  DynamicsBatchJob job(const DynamicsCoefficients& c) {
    DynamicsBatchJob j;
    j.coefficients = c;
    j.inputs = inputs;
    j.input_velocities = input_velocities;
    j.values = values;
    j.velocities = velocities;
    j.previous_inputs = previous_inputs;
    return j;
  }
};

TEST(DynamicsBatchJob, Validity) {
  const DynamicsCoefficients c = DynamicsCoefficients::exact({}, 1.0 / 60);
  std::vector<float> a(4, 0.0f), b(4, 0.0f), d(4, 0.0f), e(4, 0.0f), short_span(3, 0.0f);
  const auto make = [&] {
    DynamicsBatchJob j;
    j.coefficients = c;
    j.inputs = a;
    j.values = b;
    j.velocities = d;
    j.previous_inputs = e;
    return j;
  };
  EXPECT_TRUE(make().Validate());

  std::vector<DynamicsBatchJob> invalid;
  invalid.push_back(make());
  invalid.back().coefficients = DynamicsCoefficients{};  // never computed
  invalid.push_back(make());
  invalid.back().values = short_span;
  invalid.push_back(make());
  invalid.back().velocities = short_span;
  invalid.push_back(make());
  invalid.back().previous_inputs = short_span;
  invalid.push_back(make());
  invalid.back().input_velocities = short_span;  // optional, but then one per lane
  invalid.push_back(make());
  invalid.back().inputs = std::span<const float>(a.data(), 3);
  for (std::size_t k = 0; k < invalid.size(); ++k) {
    SCOPED_TRACE(k);
    b.assign(4, 7.0f);
    EXPECT_FALSE(invalid[k].Validate());
    EXPECT_FALSE(invalid[k].Run());
    EXPECT_EQ(b, std::vector<float>(4, 7.0f));  // nothing written
  }

  DynamicsBatchJob empty;
  empty.coefficients = c;
  EXPECT_TRUE(empty.Validate());
  EXPECT_TRUE(empty.Run());
}

TEST(DynamicsBatchJob, EveryLaneFollowsItsContinuousSolution) {
  // Lane k sees a ramp-stop of slope (k - 3) / 4, from rest at 0.
  const DynamicsParams p{2.0f, 0.35f, 1.5f};
  const double dt = 1.0 / 144;
  const int steps = 576;
  const std::size_t n = 8;
  Lanes lanes(n);
  const DynamicsCoefficients c = DynamicsCoefficients::exact(p, dt);
  std::vector<std::vector<testing::ReferenceState>> ref;
  for (std::size_t k = 0; k < n; ++k) {
    const double slope = (static_cast<double>(k) - 3.0) / 4.0;
    ref.push_back(testing::reference_response(
        {2.0, 0.35, 1.5}, [slope](double t) { return slope * std::min(t, 2.0); }, dt, steps));
  }
  for (int i = 1; i <= steps; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      lanes.inputs[k] =
          static_cast<float>((static_cast<double>(k) - 3.0) / 4.0 * std::min(i * dt, 2.0));
    }
    ASSERT_TRUE(lanes.job(c).Run());
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_NEAR(lanes.values[k], ref[k][i].y, 2e-5) << "lane " << k << " step " << i;
      ASSERT_NEAR(lanes.velocities[k], ref[k][i].yd, 2e-4) << "lane " << k << " step " << i;
      ASSERT_EQ(lanes.previous_inputs[k], lanes.inputs[k]);
    }
  }
}

TEST(DynamicsBatchJob, GivenInputVelocitiesDefineTheSlopeOverTheStep) {
  // As for SecondOrderDynamics: the input over the step is the line through x with slope x'.
  const DynamicsParams p{1.0f, 0.5f, 1.0f};
  const float dt = 0.1f;
  Lanes lanes(2);
  lanes.inputs = {0.2f, -1.0f};
  lanes.input_velocities = {3.0f, kNaN};  // the NaN lane estimates from its previous input
  ASSERT_TRUE(lanes.job(DynamicsCoefficients::exact(p, dt)).Run());
  const auto r0 = testing::rk4_interval({1.0, 0.5, 1.0}, {0.0, 0.0}, 0.2 - 3.0 * dt, 0.2, dt);
  const auto r1 = testing::rk4_interval({1.0, 0.5, 1.0}, {0.0, 0.0}, 0.0, -1.0, dt);
  EXPECT_NEAR(lanes.values[0], r0.y, 1e-6);
  EXPECT_NEAR(lanes.velocities[0], r0.yd, 1e-5);
  EXPECT_NEAR(lanes.values[1], r1.y, 1e-6);
  EXPECT_NEAR(lanes.velocities[1], r1.yd, 1e-5);
}

TEST(DynamicsBatchJob, NonFiniteInputHoldsThatLanesPreviousInput) {
  const DynamicsCoefficients c = DynamicsCoefficients::exact({}, 1.0 / 60);
  Lanes held(3), reference(3);
  held.previous_inputs = reference.previous_inputs = {1.0f, 2.0f, 3.0f};
  held.values = reference.values = {0.0f, 0.0f, 0.0f};
  for (int i = 0; i < 20; ++i) {
    held.inputs = {kNaN, 5.0f, std::numeric_limits<float>::infinity()};
    reference.inputs = {1.0f, 5.0f, 3.0f};
    ASSERT_TRUE(held.job(c).Run());
    ASSERT_TRUE(reference.job(c).Run());
    ASSERT_EQ(held.values, reference.values);
    ASSERT_EQ(held.velocities, reference.velocities);
  }
}

TEST(DynamicsBatchJob, ZeroStepChangesNothing) {
  Lanes lanes(2);
  lanes.inputs = {1.0f, 2.0f};
  lanes.values = {0.5f, 0.25f};
  lanes.velocities = {1.0f, -1.0f};
  ASSERT_TRUE(lanes.job(DynamicsCoefficients::exact({}, 0.0)).Run());
  EXPECT_EQ(lanes.values, (std::vector<float>{0.5f, 0.25f}));
  EXPECT_EQ(lanes.velocities, (std::vector<float>{1.0f, -1.0f}));
  EXPECT_EQ(lanes.previous_inputs, (std::vector<float>{0.0f, 0.0f}));
}

TEST(DynamicsBatchJob, OverflowingLaneSnapsOntoItsInput) {
  Lanes lanes(1);
  lanes.inputs = {1.0f};
  lanes.values = {3e38f};
  lanes.velocities = {3e38f};
  ASSERT_TRUE(lanes.job(DynamicsCoefficients::exact({5.0f, 0.0f, 1.0f}, 0.05)).Run());
  EXPECT_EQ(lanes.values[0], 1.0f);
  EXPECT_EQ(lanes.velocities[0], 0.0f);
}

}  // namespace
}  // namespace skitter::anim
