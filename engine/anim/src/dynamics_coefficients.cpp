#include "skitter/anim/dynamics_coefficients.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace skitter::anim {
namespace {

// A 2x2 matrix, row-major: [[a, b], [c, d]].
struct Mat2 {
  double a, b, c, d;
};

Mat2 multiply(const Mat2& l, const Mat2& r) {
  return {l.a * r.a + l.b * r.c, l.a * r.b + l.b * r.d, l.c * r.a + l.d * r.c,
          l.c * r.b + l.d * r.d};
}

// Phi(dt) and (I - Phi(dt)) / dt for a short step, by their Taylor series in the scaled state
// (e, e'/omega), where A becomes omega * [[0, 1], [-1, -2 zeta]] and every entry has the same unit.
// Summing (I - Phi) / dt term by term avoids the cancellation of 1 - Phi for tiny dt.
void short_step(double omega, double zeta, double dt, Mat2& phi, Mat2& gain) {
  const Mat2 b{0.0, omega, -omega, -2.0 * zeta * omega};
  Mat2 term = b;  // B^k dt^(k-1) / k!, starting at k = 1
  Mat2 sum = b;
  for (int k = 2; k <= 40; ++k) {
    term = multiply(term, b);
    const double scale = dt / k;
    term = {term.a * scale, term.b * scale, term.c * scale, term.d * scale};
    sum = {sum.a + term.a, sum.b + term.b, sum.c + term.c, sum.d + term.d};
    const double size =
        std::max({std::abs(term.a), std::abs(term.b), std::abs(term.c), std::abs(term.d)});
    if (size <= 1e-18 * omega) break;
  }
  // Back from the scaled state: entry (0,1) divides by omega, entry (1,0) multiplies by it.
  gain = {-sum.a, -sum.b / omega, -sum.c * omega, -sum.d};
  phi = {1.0 - dt * gain.a, -dt * gain.b, -dt * gain.c, 1.0 - dt * gain.d};
}

// Phi(dt) in closed form. Every exponential has a non-positive argument, so a long step underflows
// to the settled map instead of producing inf * 0.
Mat2 closed_form_phi(double omega, double zeta, double dt) {
  const double sigma = zeta * omega;  // decay rate of the envelope
  double h = 0.0;                     // exp(-sigma dt) * cos-like part
  double g = 0.0;                     // exp(-sigma dt) * sin-like part / frequency
  if (zeta < 1.0) {
    const double omega_d = omega * std::sqrt((1.0 - zeta) * (1.0 + zeta));
    const double decay = std::exp(-sigma * dt);
    const double angle = omega_d * dt;
    h = decay * std::cos(angle);
    g = decay * (angle > 1e-8 ? std::sin(angle) / omega_d : dt);
  } else {
    const double omega_h = omega * std::sqrt((zeta - 1.0) * (zeta + 1.0));
    const double u = omega_h * dt;
    if (u < 1e-3) {
      // Critically damped or nearly: cosh and sinh(u)/u by series (error below u^6/720).
      const double decay = std::exp(-sigma * dt);
      const double u2 = u * u;
      h = decay * (1.0 + u2 / 2.0 + u2 * u2 / 24.0);
      g = decay * dt * (1.0 + u2 / 6.0 + u2 * u2 / 120.0);
    } else {
      // Two real poles. slow = omega^2 / (sigma + omega_h) avoids sigma - omega_h cancelling.
      const double fast = sigma + omega_h;
      const double slow = omega * omega / fast;
      const double slow_decay = std::exp(-slow * dt);
      const double fast_decay = std::exp(-fast * dt);
      const double inv = 1.0 / (2.0 * omega_h);
      return {(slow_decay * fast - fast_decay * slow) * inv, (slow_decay - fast_decay) * inv,
              -omega * omega * (slow_decay - fast_decay) * inv,
              (fast_decay * fast - slow_decay * slow) * inv};
    }
  }
  return {h + sigma * g, g, -omega * omega * g, h - sigma * g};
}

}  // namespace

DynamicsCoefficients DynamicsCoefficients::exact(const DynamicsParams& params, double dt) {
  params.validate();
  DynamicsCoefficients c;
  c.dt = dt;
  c.ready = true;
  if (!(dt > 0.0)) return c;  // 0, negative, NaN: the identity, and no time passes
  c.advances = true;

  const double omega = 2.0 * std::numbers::pi * static_cast<double>(params.frequency_hz);
  const double zeta = params.damping;
  const double lag = params.k3() - params.k1();  // y_p = x + (k3 - k1) x'

  Mat2 phi{0.0, 0.0, 0.0, 0.0};   // settled: dt = +inf
  Mat2 gain{0.0, 0.0, 0.0, 0.0};  // (I - Phi) / dt
  if (std::isfinite(dt)) {
    // Row-sum norm of the scaled A*dt: below 0.5 the series converges in a few terms.
    if (omega * (1.0 + 2.0 * zeta) * dt < 0.5) {
      short_step(omega, zeta, dt, phi, gain);
    } else {
      phi = closed_form_phi(omega, zeta, dt);
      gain = {(1.0 - phi.a) / dt, -phi.b / dt, -phi.c / dt, (1.0 - phi.d) / dt};
    }
  }
  c.value_from_offset = phi.a;
  c.value_from_velocity = phi.b;
  c.velocity_from_offset = phi.c;
  c.velocity_from_velocity = phi.d;
  // y_next = x_end + lag*d + Phi * (offset - lag*d, y' - d) with d = change / dt, regrouped.
  c.value_from_change = 1.0 + lag * gain.a + gain.b;
  c.velocity_from_change = gain.d + lag * gain.c;
  return c;
}

}  // namespace skitter::anim
