#pragma once
/// @file
/// RotationDynamics: second-order dynamics for orientations, y + k1*y' + k2*y'' = x + k3*x' on
/// SO(3).
///
/// The state is a unit quaternion and an angular velocity (rad/s, world frame). Each update works
/// in the tangent space at the input's orientation at the start of the step: offsets are rotation
/// vectors log(q * conj(x_start)), the scalar step map (dynamics_coefficients.hpp) advances them
/// component-wise, and the result goes back through the exponential map. So:
/// - the value stays a unit quaternion (a product of unit quaternions, renormalised);
/// - q and -q are the same target and every offset takes the shorter way round;
/// - for rotation about one fixed axis it is exactly the scalar dynamics of the angle, as long as
///   the output stays within pi of the input.
/// For a changing axis the tangent-space step is a close approximation (exact to first order in
/// the offset), not the exact solution.
///
/// The returned quaternion keeps the sign of the previous value (dot >= 0), so the sequence is
/// continuous on the unit sphere. Bad input gets the same defined results as SecondOrderDynamics:
/// dt <= 0 or NaN changes nothing; a NaN, infinite or zero-length target holds the last valid one;
/// a non-finite target angular velocity is ignored.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/dynamics_coefficients.hpp"
#include "skitter/anim/dynamics_params.hpp"
#include "skitter/anim/error.hpp"

namespace skitter::anim {

/// Second-order dynamics for an orientation (unit quaternion and angular velocity).
class RotationDynamics {
 public:
  /// Starts at rest on initial (normalised); throws anim::Error for invalid params or an
  /// initial orientation that is not finite or has zero length.
  RotationDynamics(const DynamicsParams& params, const glm::quat& initial,
                   DynamicsMethod method = DynamicsMethod::kExact);

  /// Advances by dt seconds towards target; its angular velocity is estimated from the previous
  /// one.
  glm::quat update(float dt, const glm::quat& target);
  /// Advances by dt seconds towards target turning at target_angular_velocity (rad/s, world frame).
  glm::quat update(float dt, const glm::quat& target, const glm::vec3& target_angular_velocity);

  /// Teleport: value = previous target = orientation (normalised), angular velocity 0.
  void reset(const glm::quat& orientation);
  void set_params(const DynamicsParams& params);

  const glm::quat& value() const { return value_; }
  const glm::vec3& angular_velocity() const { return angular_velocity_; }
  const glm::quat& previous_target() const { return previous_target_; }
  const DynamicsParams& params() const { return params_; }
  DynamicsMethod method() const { return method_; }

 private:
  glm::quat advance(float dt, const glm::quat& target, const glm::vec3* target_angular_velocity);
  void advance_exact_step(float dt, const glm::quat& target, const glm::vec3* target_velocity);
  void advance_seed_step(float dt, const glm::quat& target, const glm::vec3* target_velocity);

  DynamicsParams params_;
  DynamicsMethod method_;
  glm::quat value_;
  glm::vec3 angular_velocity_;
  glm::quat previous_target_;
  DynamicsCoefficients coefficients_;
  float seed_k1_ = 0.0f;
  float seed_k2_ = 0.0f;
  float seed_k3_ = 0.0f;
};

}  // namespace skitter::anim
