#include "skitter/anim/second_order_dynamics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "dynamics_reference.hpp"

namespace skitter::anim {
namespace {

using testing::ramp_stop_input;
using testing::reference_response;
using testing::ReferenceParams;
using testing::ReferenceState;
using testing::step_input;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// Runs a float dynamics over input sampled at i*dt and returns y at every sample (y_0 = x_0).
std::vector<float> run_scalar(const DynamicsParams& p, DynamicsMethod method,
                              double (*input)(double), double dt, int steps) {
  ScalarDynamics d(p, static_cast<float>(input(0.0)), method);
  std::vector<float> y{d.value()};
  for (int i = 1; i <= steps; ++i) {
    y.push_back(d.update(static_cast<float>(dt), static_cast<float>(input(i * dt))));
  }
  return y;
}

// ---------------------------------------------------------------------------------------------
// Exact method against independent solutions

struct ReferenceCsv {
  DynamicsParams params;
  double dt = 0.0;
  std::vector<double> t, x, y, ydot;
};

// File names look like ramp-stop_f0.8_zeta1.4_r0_dt0.005.csv.
ReferenceCsv read_reference(const std::filesystem::path& path) {
  ReferenceCsv csv;
  const std::string name = path.stem().string();
  float f = 0, zeta = 0, r = 0;
  double dt = 0;
  EXPECT_EQ(std::sscanf(name.c_str(), "ramp-stop_f%f_zeta%f_r%f_dt%lf", &f, &zeta, &r, &dt), 4)
      << name;
  csv.params = {f, zeta, r};
  csv.dt = dt;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,x,y,ydot");
  while (std::getline(in, line)) {
    double t, x, y, yd;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &x, &y, &yd) != 4) continue;
    csv.t.push_back(t);
    csv.x.push_back(x);
    csv.y.push_back(y);
    csv.ydot.push_back(yd);
  }
  return csv;
}

std::vector<std::filesystem::path> reference_files() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = std::filesystem::path(SKITTER_SHARED_DIR) / "testdata/dynamics";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".csv") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SecondOrderDynamicsExact, MatchesSharedReferenceSolutions) {
  // Tolerance: 2e-5 on y, 2e-4 relative on y' (float32 state, double coefficients).
  const std::vector<std::filesystem::path> files = reference_files();
  ASSERT_GE(files.size(), 5u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const ReferenceCsv csv = read_reference(file);
    ASSERT_GT(csv.t.size(), 100u);
    ScalarDynamics d(csv.params, static_cast<float>(csv.x[0]));
    double worst = 0.0;
    for (std::size_t i = 1; i < csv.t.size(); ++i) {
      const float y = d.update(static_cast<float>(csv.dt), static_cast<float>(csv.x[i]));
      worst = std::max(worst, std::abs(y - csv.y[i]));
      ASSERT_NEAR(y, csv.y[i], 2e-5) << "t = " << csv.t[i];
      ASSERT_NEAR(d.velocity(), csv.ydot[i], 2e-4 * std::max(1.0, std::abs(csv.ydot[i])))
          << "t = " << csv.t[i];
    }
    RecordProperty("worst_abs_error_" + file.stem().string(), std::to_string(worst));
  }
}

struct StepCase {
  float f, zeta, r;
};

TEST(SecondOrderDynamicsExact, StepResponseWithin1e4OfContinuousSolutionAtGameRates) {
  // Unit step at t = 0.5, sampled; between samples the input is linear (as the method assumes), and
  // the reference integrates exactly that input with a fine RK4 in double.
  std::vector<StepCase> cases = {
      {0.5f, 1.0f, 2.0f},  {1.0f, 0.15f, 2.0f / 3.0f}, {0.5f, 0.5f, 1.0f},  // thesis sets
      {1.0f, 0.15f, 2.0f}, {1.0f, 0.15f, 3.0f},                             // thesis 5.2 ringing
  };
  for (const float f : {0.5f, 1.0f, 2.0f, 5.0f}) {
    for (const float zeta : {0.0f, 0.15f, 0.5f, 1.0f, 1.4f, 3.0f}) {
      for (const float r : {-0.5f, 0.0f, 1.0f, 2.0f}) cases.push_back({f, zeta, r});
    }
  }
  double worst = 0.0;
  for (const double rate : {30.0, 60.0, 144.0, 240.0}) {
    const double dt = 1.0 / rate;
    const int steps = static_cast<int>(std::lround(4.0 * rate));
    for (const StepCase& c : cases) {
      SCOPED_TRACE(::testing::Message()
                   << rate << " Hz, f " << c.f << " zeta " << c.zeta << " r " << c.r);
      const auto ref = reference_response({c.f, c.zeta, c.r}, step_input, dt, steps);
      const auto y = run_scalar({c.f, c.zeta, c.r}, DynamicsMethod::kExact, step_input, dt, steps);
      for (int i = 0; i <= steps; ++i) {
        worst = std::max(worst, std::abs(y[i] - ref[i].y));
        ASSERT_NEAR(y[i], ref[i].y, 1e-4) << "t = " << i * dt;
      }
    }
  }
  RecordProperty("worst_abs_error", std::to_string(worst));
}

TEST(SecondOrderDynamicsExact, SameMotionAtAnyStepSize) {
  // Ramp-stop: its kink at t = 2 lies on both grids, so both see the same continuous input.
  const DynamicsParams p{1.0f, 0.15f, 2.0f};
  const auto slow = run_scalar(p, DynamicsMethod::kExact, ramp_stop_input, 1.0 / 30, 120);
  const auto fast = run_scalar(p, DynamicsMethod::kExact, ramp_stop_input, 1.0 / 240, 960);
  for (int i = 0; i <= 120; ++i) ASSERT_NEAR(slow[i], fast[8 * i], 1e-5) << "t = " << i / 30.0;
  // The seed method does not have this property (its motion changes with the frame rate).
  const auto seed_slow = run_scalar(p, DynamicsMethod::kSeed, ramp_stop_input, 1.0 / 30, 120);
  const auto seed_fast = run_scalar(p, DynamicsMethod::kSeed, ramp_stop_input, 1.0 / 240, 960);
  double seed_gap = 0.0;
  for (int i = 0; i <= 120; ++i)
    seed_gap = std::max(seed_gap, double(std::abs(seed_slow[i] - seed_fast[8 * i])));
  EXPECT_GT(seed_gap, 1e-3);
}

TEST(SecondOrderDynamicsExact, StableWhenFrequencyEqualsTheStepRate) {
  // f = 30 Hz at a 30 Hz step: omega*dt = 2 pi. Stays bounded and still exact.
  for (const float zeta : {0.0f, 0.5f, 1.0f, 2.0f}) {
    SCOPED_TRACE(zeta);
    const DynamicsParams p{30.0f, zeta, 1.0f};
    const auto ref = reference_response({30.0, zeta, 1.0}, step_input, 1.0 / 30, 300);
    const auto y = run_scalar(p, DynamicsMethod::kExact, step_input, 1.0 / 30, 300);
    for (int i = 0; i <= 300; ++i) {
      ASSERT_LT(std::abs(y[i]), 3.0f);
      ASSERT_NEAR(y[i], ref[i].y, 1e-4);
    }
  }
}

TEST(SecondOrderDynamicsExact, StiffParamsAtLargeStepsSettleOntoInput) {
  const DynamicsParams p{1000.0f, 0.7f, 2.0f};
  const auto y = run_scalar(p, DynamicsMethod::kExact, step_input, 1.0 / 30, 60);
  EXPECT_NEAR(y.back(), 1.0f, 1e-6);
  for (const float v : y) EXPECT_TRUE(std::isfinite(v));
}

TEST(SecondOrderDynamicsExact, InputVelocityForALinearInputEqualsTheEstimate) {
  // x = 0.8 t: the given velocity 0.8 is the same as (x - x_prev) / dt, and both equal the
  // continuous ramp response.
  const DynamicsParams p{2.0f, 0.3f, 1.5f};
  const double dt = 1.0 / 60;
  const auto ramp = [](double t) { return 0.8 * t; };
  const auto ref = reference_response({2.0, 0.3, 1.5}, ramp, dt, 120);
  ScalarDynamics given(p, 0.0f), estimated(p, 0.0f);
  // A ramp starting at t = 0 but at rest: the first interval differs (the given velocity says the
  // ramp was already moving), so start both from the reference's first step.
  for (int i = 1; i <= 120; ++i) {
    const float x = static_cast<float>(ramp(i * dt));
    given.update(static_cast<float>(dt), x, 0.8f);
    estimated.update(static_cast<float>(dt), x);
    ASSERT_NEAR(given.value(), ref[i].y, 1e-5);
    ASSERT_NEAR(estimated.value(), ref[i].y, 1e-5);
  }
}

TEST(SecondOrderDynamicsExact, InputVelocityDefinesTheSlopeOverTheStep) {
  // Given x_end and x' = v, the input over the step is x_end - v*(dt - t). Against RK4 for that
  // line from rest at y = 0: the start of the line (0.2 - 3 dt) differs from x_prev = 0.
  const DynamicsParams p{1.0f, 0.5f, 1.0f};
  const float dt = 0.1f;
  ScalarDynamics d(p, 0.0f);
  d.update(dt, 0.2f, 3.0f);
  const ReferenceState r =
      testing::rk4_interval({1.0, 0.5, 1.0}, {0.0, 0.0}, 0.2 - 3.0 * dt, 0.2, dt);
  EXPECT_NEAR(d.value(), r.y, 1e-6);
  EXPECT_NEAR(d.velocity(), r.yd, 1e-5);
  EXPECT_EQ(d.previous_input(), 0.2f);
}

// ---------------------------------------------------------------------------------------------
// The thesis's method

// The thesis's UpdateValues (appendix A), hand-written in double.
struct ThesisRecurrence {
  double k1, k2, k3, xp, y, yd;
  ThesisRecurrence(double f, double z, double r, double x0)
      : k1(z / (f * std::numbers::pi)),
        k2(1 / ((2 * std::numbers::pi * f) * (2 * std::numbers::pi * f))),
        k3((r * z) / (2 * std::numbers::pi * f)),
        xp(x0),
        y(x0),
        yd(0) {}
  double update(double T, double x) {
    const double xd = (x - xp) / T;
    xp = x;
    return step(T, x, xd);
  }
  double update(double T, double x, double xd) { return step(T, x, xd); }  // xp untouched
  double step(double T, double x, double xd) {
    y = y + T * yd;
    yd = yd + T * (x + k3 * xd - y - k1 * yd) / k2;
    return y;
  }
};

TEST(SecondOrderDynamicsSeed, ReproducesTheThesisUpdateToRounding) {
  const StepCase cases[] = {{0.5f, 1.0f, 2.0f},
                            {1.0f, 0.15f, 2.0f / 3.0f},
                            {0.5f, 0.5f, 1.0f},
                            {1.0f, 0.15f, 3.0f},
                            {2.0f, 1.4f, -0.5f}};
  for (const double rate : {30.0, 60.0, 240.0}) {
    for (const StepCase& c : cases) {
      SCOPED_TRACE(::testing::Message()
                   << rate << " Hz, f " << c.f << " zeta " << c.zeta << " r " << c.r);
      const double dt = static_cast<float>(1.0 / rate);  // the float step both see
      ThesisRecurrence thesis(c.f, c.zeta, c.r, 0.0);
      ScalarDynamics d({c.f, c.zeta, c.r}, 0.0f, DynamicsMethod::kSeed);
      for (int i = 1; i <= 4 * rate; ++i) {
        const double x = std::sin(1.3 * i * dt) + step_input(i * dt);
        const double expected = thesis.update(dt, static_cast<float>(x));
        ASSERT_NEAR(d.update(static_cast<float>(dt), static_cast<float>(x)), expected,
                    2e-5 * std::max(1.0, std::abs(expected)))
            << "step " << i;
        ASSERT_NEAR(d.velocity(), thesis.yd, 2e-4 * std::max(1.0, std::abs(thesis.yd)));
      }
    }
  }
}

TEST(SecondOrderDynamicsSeed, GivenVelocityLeavesPreviousInputAsTheThesisDoes) {
  // In the thesis, x_prev is only written when no velocity is given; mixing both calls keeps that.
  ThesisRecurrence thesis(1.0, 0.5, 2.0, 0.0);
  ScalarDynamics d({1.0f, 0.5f, 2.0f}, 0.0f, DynamicsMethod::kSeed);
  const float dt = 1.0f / 60.0f;
  for (int i = 1; i <= 200; ++i) {
    const float x = 0.01f * static_cast<float>(i);
    double expected;
    float actual;
    if (i % 3 == 0) {
      expected = thesis.update(dt, x, 0.6);
      actual = d.update(dt, x, 0.6f);
    } else {
      expected = thesis.update(dt, x);
      actual = d.update(dt, x);
    }
    ASSERT_NEAR(actual, expected, 1e-5) << "step " << i;
    ASSERT_FLOAT_EQ(d.previous_input(), static_cast<float>(thesis.xp));
  }
}

TEST(SecondOrderDynamicsSeed, DivergesAtThirtyHertzForFiveHertz) {
  // The thesis's instability, as measured in the design notes: a unit step with the thesis's set
  // (zeta = 1, r = 2) at f = 5 Hz and 30 Hz steps reaches about 1e27 within 4 s (2*zeta*omega*dt =
  // 2.09 > 2 puts semi-implicit Euler past its stability limit). The exact method stays within the
  // step's overshoot, and the hand-written recurrence diverges too: this is the thesis, not a bug.
  const DynamicsParams p{5.0f, 1.0f, 2.0f};
  const auto seed = run_scalar(p, DynamicsMethod::kSeed, step_input, 1.0 / 30, 120);
  const auto exact = run_scalar(p, DynamicsMethod::kExact, step_input, 1.0 / 30, 120);
  float seed_peak = 0.0f, exact_peak = 0.0f;
  for (const float v : seed) seed_peak = std::max(seed_peak, std::abs(v));
  for (const float v : exact) exact_peak = std::max(exact_peak, std::abs(v));
  EXPECT_GT(seed_peak, 1e25f);
  EXPECT_LT(exact_peak, 1.5f);
  ThesisRecurrence thesis(5.0, 1.0, 2.0, 0.0);
  double thesis_peak = 0.0;
  for (int i = 1; i <= 120; ++i) {
    thesis_peak = std::max(thesis_peak, std::abs(thesis.update(1.0 / 30, step_input(i / 30.0))));
  }
  EXPECT_GT(thesis_peak, 1e25);
  EXPECT_NEAR(seed_peak / thesis_peak, 1.0, 1e-3);
  RecordProperty("seed_peak", std::to_string(seed_peak));
}

TEST(SecondOrderDynamicsSeed, FrameRateDependentErrorsAsMeasuredInTheNotes) {
  // Design notes, section 3: with a unit step and the thesis's (zeta, r) sets at f = 1 Hz, the
  // thesis's update is off the exact solution by up to 19% at 30 Hz and 2.6% at 240 Hz.
  const StepCase sets[] = {{1.0f, 1.0f, 2.0f}, {1.0f, 0.15f, 2.0f / 3.0f}, {1.0f, 0.5f, 1.0f}};
  for (const auto& [rate, low, high] : {std::tuple{30.0, 0.18, 0.20}, {240.0, 0.024, 0.028}}) {
    const double dt = 1.0 / rate;
    const int steps = static_cast<int>(4 * rate);
    double worst = 0.0;
    for (const StepCase& c : sets) {
      const auto ref = reference_response({c.f, c.zeta, c.r}, step_input, dt, steps);
      const auto y = run_scalar({c.f, c.zeta, c.r}, DynamicsMethod::kSeed, step_input, dt, steps);
      for (int i = 0; i <= steps; ++i) worst = std::max(worst, std::abs(y[i] - ref[i].y));
    }
    SCOPED_TRACE(rate);
    EXPECT_GT(worst, low);
    EXPECT_LT(worst, high);
  }
}

TEST(SecondOrderDynamicsSeed, OverflowSnapsOntoInputInsteadOfNaN) {
  // Run the diverging case long enough to pass float range: never NaN or inf.
  ScalarDynamics d({5.0f, 0.15f, 1.0f}, 0.0f, DynamicsMethod::kSeed);
  for (int i = 1; i <= 3000; ++i) {
    const float y = d.update(1.0f / 30.0f, step_input(i / 30.0));
    ASSERT_TRUE(std::isfinite(y)) << i;
    ASSERT_TRUE(std::isfinite(d.velocity())) << i;
  }
}

// ---------------------------------------------------------------------------------------------
// Vectors: every component is the scalar equation

TEST(SecondOrderDynamicsVector, Vec3ComponentsFollowTheirOwnContinuousSolutions) {
  const DynamicsParams p{1.5f, 0.4f, 1.2f};
  const double dt = 1.0 / 60;
  const auto ref_x = reference_response({1.5, 0.4, 1.2}, step_input, dt, 240);
  const auto ref_y = reference_response({1.5, 0.4, 1.2}, ramp_stop_input, dt, 240);
  const auto sine = [](double t) { return std::sin(2.0 * t); };
  const auto ref_z = reference_response({1.5, 0.4, 1.2}, sine, dt, 240);
  Vec3Dynamics d(p, glm::vec3(0.0f));
  for (int i = 1; i <= 240; ++i) {
    const double t = i * dt;
    const glm::vec3 v =
        d.update(static_cast<float>(dt), glm::vec3(step_input(t), ramp_stop_input(t), sine(t)));
    ASSERT_NEAR(v.x, ref_x[i].y, 2e-5);
    ASSERT_NEAR(v.y, ref_y[i].y, 2e-5);
    ASSERT_NEAR(v.z, ref_z[i].y, 2e-5);
  }
}

TEST(SecondOrderDynamicsVector, Vec2MatchesScalarPerComponent) {
  const DynamicsParams p{0.8f, 1.4f, 0.0f};
  Vec2Dynamics d2(p, glm::vec2(1.0f, -2.0f), DynamicsMethod::kSeed);
  ScalarDynamics a(p, 1.0f, DynamicsMethod::kSeed), b(p, -2.0f, DynamicsMethod::kSeed);
  for (int i = 1; i <= 100; ++i) {
    const float t = i / 60.0f;
    const glm::vec2 v = d2.update(1.0f / 60.0f, glm::vec2(std::cos(t), t));
    EXPECT_FLOAT_EQ(v.x, a.update(1.0f / 60.0f, std::cos(t)));
    EXPECT_FLOAT_EQ(v.y, b.update(1.0f / 60.0f, t));
  }
}

// ---------------------------------------------------------------------------------------------
// Defined results for bad input

TEST(SecondOrderDynamics, ZeroStepChangesNothing) {
  for (const DynamicsMethod m : {DynamicsMethod::kExact, DynamicsMethod::kSeed}) {
    ScalarDynamics d({}, 0.0f, m);
    d.update(0.1f, 1.0f);
    const float y = d.value(), v = d.velocity(), xp = d.previous_input();
    for (const float dt : {0.0f, -0.5f, kNaN, -kInf}) {
      EXPECT_EQ(d.update(dt, 5.0f), y);
      EXPECT_EQ(d.update(dt, 5.0f, 2.0f), y);
      EXPECT_EQ(d.value(), y);
      EXPECT_EQ(d.velocity(), v);
      EXPECT_EQ(d.previous_input(), xp);
    }
  }
}

TEST(SecondOrderDynamics, NonFiniteInputHoldsTheLastFiniteInput) {
  for (const DynamicsMethod m : {DynamicsMethod::kExact, DynamicsMethod::kSeed}) {
    ScalarDynamics held({}, 0.0f, m), reference({}, 0.0f, m);
    for (int i = 1; i <= 10; ++i) {
      held.update(0.02f, 1.0f);
      reference.update(0.02f, 1.0f);
    }
    const float bad[] = {kNaN, kInf, -kInf};
    for (int i = 0; i < 30; ++i) {
      const float y = held.update(0.02f, bad[i % 3]);
      EXPECT_EQ(y, reference.update(0.02f, 1.0f));
      EXPECT_TRUE(std::isfinite(held.velocity()));
      EXPECT_EQ(held.previous_input(), 1.0f);
    }
  }
  // Vectors: one bad component holds the whole previous input.
  Vec3Dynamics v({}, glm::vec3(1.0f, 2.0f, 3.0f));
  v.update(0.02f, glm::vec3(kNaN, 0.0f, 0.0f));
  EXPECT_EQ(v.previous_input(), glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_EQ(v.value(), glm::vec3(1.0f, 2.0f, 3.0f));
}

TEST(SecondOrderDynamics, NonFiniteInputVelocityIsIgnored) {
  for (const DynamicsMethod m : {DynamicsMethod::kExact, DynamicsMethod::kSeed}) {
    ScalarDynamics a({2.0f, 0.5f, 2.0f}, 0.0f, m), b({2.0f, 0.5f, 2.0f}, 0.0f, m);
    for (int i = 1; i <= 20; ++i) {
      const float x = 0.05f * static_cast<float>(i);
      EXPECT_EQ(a.update(0.02f, x, i % 2 ? kNaN : kInf), b.update(0.02f, x));
    }
  }
}

TEST(SecondOrderDynamics, HugeStepSettlesOntoTheInput) {
  for (const float zeta : {0.05f, 0.5f, 1.0f, 4.0f}) {
    ScalarDynamics d({1.0f, zeta, 2.0f}, 0.0f);
    d.update(0.01f, 0.5f);
    d.update(1e6f, 3.0f);
    EXPECT_NEAR(d.value(), 3.0f, 1e-5f);
    EXPECT_NEAR(d.velocity(), 0.0f, 1e-5f);  // the input moved 2.5 in 1e6 s
    d.update(kInf, -1.0f);
    EXPECT_EQ(d.value(), -1.0f);
    EXPECT_EQ(d.velocity(), 0.0f);
  }
}

TEST(SecondOrderDynamics, ResetTeleportsAndRestsThere) {
  for (const DynamicsMethod m : {DynamicsMethod::kExact, DynamicsMethod::kSeed}) {
    Vec3Dynamics d({}, glm::vec3(0.0f), m);
    for (int i = 0; i < 30; ++i) d.update(1.0f / 60.0f, glm::vec3(1.0f, 2.0f, 3.0f));
    d.reset(glm::vec3(-4.0f, 5.0f, 6.0f));
    EXPECT_EQ(d.value(), glm::vec3(-4.0f, 5.0f, 6.0f));
    EXPECT_EQ(d.previous_input(), glm::vec3(-4.0f, 5.0f, 6.0f));
    EXPECT_EQ(d.velocity(), glm::vec3(0.0f));
    // At rest on a constant input: nothing moves.
    for (int i = 0; i < 30; ++i) {
      EXPECT_EQ(d.update(1.0f / 60.0f, glm::vec3(-4.0f, 5.0f, 6.0f)), glm::vec3(-4.0f, 5.0f, 6.0f));
    }
  }
}

TEST(SecondOrderDynamics, SetParamsKeepsStateAndUsesTheNewParams) {
  ScalarDynamics d({1.0f, 0.5f, 1.0f}, 0.0f);
  for (int i = 1; i <= 30; ++i) d.update(0.02f, 1.0f);
  const ReferenceState kept{d.value(), d.velocity()};
  d.set_params({3.0f, 0.2f, -1.0f});
  EXPECT_EQ(d.value(), static_cast<float>(kept.y));
  EXPECT_EQ(d.velocity(), static_cast<float>(kept.yd));
  EXPECT_EQ(d.params().frequency_hz, 3.0f);
  ReferenceState r = kept;
  for (int i = 0; i < 50; ++i) {
    r = testing::rk4_interval({3.0, 0.2, -1.0}, r, 1.0, 1.0, 0.02);
    ASSERT_NEAR(d.update(0.02f, 1.0f), r.y, 2e-5);
  }
}

TEST(SecondOrderDynamics, AccessorsReportConstruction) {
  const ScalarDynamics d({2.0f, 0.7f, 0.0f}, 1.5f);
  EXPECT_EQ(d.method(), DynamicsMethod::kExact);
  EXPECT_EQ(d.value(), 1.5f);
  EXPECT_EQ(d.velocity(), 0.0f);
  EXPECT_EQ(d.previous_input(), 1.5f);
  EXPECT_EQ(d.params().damping, 0.7f);
  EXPECT_EQ(ScalarDynamics({}, 0.0f, DynamicsMethod::kSeed).method(), DynamicsMethod::kSeed);
}

TEST(SecondOrderDynamics, InvalidParamsThrowAtConstructionAndSetParams) {
  const DynamicsParams bad[] = {{0.0f, 0.5f, 1.0f}, {-1.0f, 0.5f, 1.0f}, {kNaN, 0.5f, 1.0f},
                                {kInf, 0.5f, 1.0f}, {1.0f, -0.5f, 1.0f}, {1.0f, kNaN, 1.0f},
                                {1.0f, 0.5f, kNaN}, {1.0f, 0.5f, kInf}};
  for (const DynamicsParams& p : bad) {
    EXPECT_THROW(ScalarDynamics(p, 0.0f), anim::Error);
    EXPECT_THROW(Vec3Dynamics(p, glm::vec3(0.0f)), anim::Error);
    ScalarDynamics d({1.0f, 0.5f, 1.0f}, 0.0f);
    EXPECT_THROW(d.set_params(p), anim::Error);
    EXPECT_EQ(d.params().frequency_hz, 1.0f);  // the old params stay
    EXPECT_EQ(d.params().damping, 0.5f);
    EXPECT_EQ(d.params().response, 1.0f);
  }
}

TEST(SecondOrderDynamics, NonFiniteInitialOrResetThrows) {
  EXPECT_THROW(ScalarDynamics({}, kNaN), anim::Error);
  EXPECT_THROW(Vec2Dynamics({}, glm::vec2(0.0f, kInf)), anim::Error);
  ScalarDynamics d({}, 1.0f);
  EXPECT_THROW(d.reset(kNaN), anim::Error);
  EXPECT_EQ(d.value(), 1.0f);
}

TEST(SecondOrderDynamics, UnknownMethodThrows) {
  EXPECT_THROW(ScalarDynamics({}, 0.0f, static_cast<DynamicsMethod>(7)), anim::Error);
}

}  // namespace
}  // namespace skitter::anim
