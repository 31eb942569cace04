#pragma once
/// @file
/// SecondOrderDynamics<T>: an output y that follows an input x through
///
///   y + k1*y' + k2*y'' = x + k3*x'        (the seed thesis, section 3)
///
/// for T = float, glm::vec2 or glm::vec3 (every component obeys the same scalar equation).
///
/// Methods:
/// - kExact (default): the input is taken as linear between updates and the step is the exact
///   solution of the continuous system (see dynamics_coefficients.hpp). The motion is the same at
///   any step size and stable at any step size. Coefficients are cached for the last dt.
/// - kSeed: the thesis's semi-implicit Euler (its appendix A) as written, for comparison. It is
///   frame-rate dependent and diverges when dt is large against 1/f (e.g. f = 5 Hz at 30 Hz steps).
///
/// Defined results for bad input (both methods):
/// - dt == 0, dt < 0 or NaN: no time passes; the state is unchanged and the current value returned.
/// - dt == +inf: the exact method settles onto the input (y = x, y' = 0).
/// - x (or any of its components) NaN or infinite: the last finite input is held instead.
/// - a NaN or infinite input velocity: ignored, as if none had been given.
/// - should the state ever become non-finite (only the seed method diverging past float range, or
///   values at the edge of float range), the dynamics snaps onto the input: reset(x).
/// Construction and set_params throw anim::Error for invalid params; the constructor and
/// reset throw it for a non-finite value.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/dynamics_coefficients.hpp"
#include "skitter/anim/dynamics_params.hpp"
#include "skitter/anim/error.hpp"

namespace skitter::anim {

template <typename T>
class SecondOrderDynamics {
 public:
  using value_type = T;

  /// Starts at rest on initial: y = x_prev = initial, y' = 0.
  SecondOrderDynamics(const DynamicsParams& params, const T& initial,
                      DynamicsMethod method = DynamicsMethod::kExact);

  /// Advances by dt seconds towards x; the input velocity is taken as (x - x_prev) / dt.
  T update(float dt, const T& x);
  /// Advances by dt seconds towards x moving at x_velocity. The exact method takes the input over
  /// the step as the line through x with slope x_velocity. The seed method, as the thesis does,
  /// then leaves x_prev untouched.
  T update(float dt, const T& x, const T& x_velocity);

  /// Teleport: y = x_prev = value, y' = 0.
  void reset(const T& value);
  /// New parameters from the next update on; value, velocity and x_prev are kept.
  void set_params(const DynamicsParams& params);

  const T& value() const { return value_; }
  const T& velocity() const { return velocity_; }
  const T& previous_input() const { return previous_input_; }
  const DynamicsParams& params() const { return params_; }
  DynamicsMethod method() const { return method_; }

 private:
  T advance(float dt, const T& x, const T* x_velocity);
  void advance_exact_step(float dt, const T& x, const T* x_velocity);
  void advance_seed_step(float dt, const T& x, const T* x_velocity);

  DynamicsParams params_;
  DynamicsMethod method_;
  T value_;
  T velocity_;
  T previous_input_;
  DynamicsCoefficients coefficients_;  ///< for coefficients_.dt; recomputed when dt changes
  float seed_k1_ = 0.0f;               ///< the thesis's constants, in float as in its code
  float seed_k2_ = 0.0f;
  float seed_k3_ = 0.0f;
};

extern template class SecondOrderDynamics<float>;
extern template class SecondOrderDynamics<glm::vec2>;
extern template class SecondOrderDynamics<glm::vec3>;

using ScalarDynamics = SecondOrderDynamics<float>;
using Vec2Dynamics = SecondOrderDynamics<glm::vec2>;
using Vec3Dynamics = SecondOrderDynamics<glm::vec3>;

}  // namespace skitter::anim
