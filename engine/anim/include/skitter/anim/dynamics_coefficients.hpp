#pragma once
/// @file
/// The exact one-step map of y + k1*y' + k2*y'' = x + k3*x' for a step of dt seconds, valid when
/// the input x is linear over the step (x(t) = x_start + t * change / dt).
///
/// For such an input the particular solution is y_p(t) = x(t) + (k3 - k1) * x', so the error
/// e = y - y_p obeys the homogeneous equation and is advanced by the 2x2 matrix exponential
/// Phi(dt) = exp(A*dt), A = [[0, 1], [-1/k2, -k1/k2]]. Folding the particular solution back in
/// gives a map that is linear in (y - x_start, y', change), computed here once per (params, dt) in
/// double so that a steady step costs six multiply-adds and no exp or sin. Phi's spectral radius is
/// exp(-zeta*omega*dt) <= 1 for every dt: the map is stable at any step size.

#include "skitter/anim/dynamics_params.hpp"
#include "skitter/anim/error.hpp"

namespace skitter::anim {

/// The exact one-step map of the dynamics for a step of dt seconds.
struct DynamicsCoefficients {
  double dt = 0.0;        ///< the step these coefficients advance by
  bool ready = false;     ///< set by exact(); a default-constructed set is not usable by a job
  bool advances = false;  ///< false when dt is 0, negative or NaN: no time passes, nothing changes

  /// With offset = y - x_start and change = x_end - x_start:
  ///   y_next  = x_start + value_from_offset * offset + value_from_velocity * y'
  ///             + value_from_change * change
  ///   y'_next = velocity_from_offset * offset + velocity_from_velocity * y'
  ///             + velocity_from_change * change
  double value_from_offset = 1.0;
  double value_from_velocity = 0.0;
  double value_from_change = 0.0;
  double velocity_from_offset = 0.0;
  double velocity_from_velocity = 1.0;
  double velocity_from_change = 0.0;

  /// Throws anim::Error for invalid params. dt = +inf gives the settled map (y_next =
  /// x_end, y'_next = 0), even for zeta = 0; dt <= 0 or NaN gives advances = false.
  static DynamicsCoefficients exact(const DynamicsParams& params, double dt);
};

/// Advances (value, velocity) by one step of c. V is double or a glm double vector; every component
/// goes through the same scalar map.
template <typename V>
inline void advance_exact(const DynamicsCoefficients& c, const V& input_start,
                          const V& input_change, V& value, V& velocity) {
  const V offset = value - input_start;
  const V start_velocity = velocity;
  value = input_start + c.value_from_offset * offset + c.value_from_velocity * start_velocity +
          c.value_from_change * input_change;
  velocity = c.velocity_from_offset * offset + c.velocity_from_velocity * start_velocity +
             c.velocity_from_change * input_change;
}

}  // namespace skitter::anim
