#pragma once
// Independent reference solutions for the dynamics tests: y + k1*y' + k2*y'' = x + k3*x' integrated
// by classical Runge-Kutta 4 in double with many substeps, the input taken as linear between its
// samples. Shares no code with the implementation under test (which uses a matrix exponential).

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace skitter::anim::testing {

struct ReferenceParams {
  double f, zeta, r;
  double k1() const { return zeta / (std::numbers::pi * f); }
  double k2() const { return 1.0 / ((2.0 * std::numbers::pi * f) * (2.0 * std::numbers::pi * f)); }
  double k3() const { return r * zeta / (2.0 * std::numbers::pi * f); }
};

struct ReferenceState {
  double y = 0.0;
  double yd = 0.0;
};

// Advances (y, y') over one sample interval of length dt in which x goes linearly from x0 to x1.
inline ReferenceState rk4_interval(const ReferenceParams& p, ReferenceState s, double x0, double x1,
                                   double dt) {
  const double k1 = p.k1(), k2 = p.k2(), k3 = p.k3();
  const double slope = (x1 - x0) / dt;
  // Substeps small against the fastest pole (at most 2*zeta*omega or omega) and against dt.
  const double omega = 2.0 * std::numbers::pi * p.f;
  const double fastest = std::max(omega, 2.0 * p.zeta * omega);
  const int substeps = std::max(64, static_cast<int>(std::ceil(dt * fastest / 0.01)));
  const double h = dt / substeps;
  const auto accel = [&](double t, double y, double yd) {
    const double x = x0 + slope * t;
    return (x + k3 * slope - y - k1 * yd) / k2;
  };
  double t = 0.0;
  for (int i = 0; i < substeps; ++i) {
    const double a1 = accel(t, s.y, s.yd);
    const double v1 = s.yd;
    const double a2 = accel(t + h / 2, s.y + h / 2 * v1, s.yd + h / 2 * a1);
    const double v2 = s.yd + h / 2 * a1;
    const double a3 = accel(t + h / 2, s.y + h / 2 * v2, s.yd + h / 2 * a2);
    const double v3 = s.yd + h / 2 * a2;
    const double a4 = accel(t + h, s.y + h * v3, s.yd + h * a3);
    const double v4 = s.yd + h * a3;
    s.y += h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    s.yd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    t += h;
  }
  return s;
}

// The continuous solution at t_i = i*dt, i = 0..steps, starting at y = x(0), y' = 0.
inline std::vector<ReferenceState> reference_response(const ReferenceParams& p,
                                                      const std::function<double(double)>& input,
                                                      double dt, int steps) {
  std::vector<ReferenceState> out;
  out.reserve(steps + 1);
  ReferenceState s{input(0.0), 0.0};
  out.push_back(s);
  for (int i = 1; i <= steps; ++i) {
    s = rk4_interval(p, s, input((i - 1) * dt), input(i * dt), dt);
    out.push_back(s);
  }
  return out;
}

inline double step_input(double t) {
  return t < 0.5 ? 0.0 : 1.0;
}
inline double ramp_stop_input(double t) {
  return std::min(t, 2.0);
}

}  // namespace skitter::anim::testing
