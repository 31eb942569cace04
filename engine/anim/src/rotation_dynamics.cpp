#include "skitter/anim/rotation_dynamics.hpp"

#include <cmath>
#include <stdexcept>

#include "skitter/anim/error.hpp"
#include "skitter/core/math.hpp"

namespace skitter::anim {
namespace {

// Finite and long enough to normalise.
bool usable(const glm::quat& q) {
  if (!core::is_finite(q)) return false;
  const float length_squared = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return length_squared > 1e-12f && std::isfinite(length_squared);
}

glm::quat conjugate(const glm::quat& q) {
  return glm::quat(q.w, -q.x, -q.y, -q.z);
}

float dot(const glm::quat& a, const glm::quat& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

}  // namespace

RotationDynamics::RotationDynamics(const DynamicsParams& params, const glm::quat& initial,
                                   DynamicsMethod method)
    : params_(params), method_(method) {
  if (method != DynamicsMethod::kExact && method != DynamicsMethod::kSeed) {
    throw Error("RotationDynamics: unknown DynamicsMethod");
  }
  set_params(params);
  reset(initial);
}

glm::quat RotationDynamics::update(float dt, const glm::quat& target) {
  return advance(dt, target, nullptr);
}

glm::quat RotationDynamics::update(float dt, const glm::quat& target,
                                   const glm::vec3& target_angular_velocity) {
  return advance(dt, target,
                 core::is_finite(target_angular_velocity) ? &target_angular_velocity : nullptr);
}

void RotationDynamics::reset(const glm::quat& orientation) {
  if (!usable(orientation)) {
    throw Error("RotationDynamics::reset: orientation must be finite with non-zero length");
  }
  value_ = core::normalize_or_identity(orientation);
  previous_target_ = value_;
  angular_velocity_ = glm::vec3(0.0f);
}

void RotationDynamics::set_params(const DynamicsParams& params) {
  params.validate();
  params_ = params;
  coefficients_ = DynamicsCoefficients{};
  seed_k1_ = static_cast<float>(params.k1());
  seed_k2_ = static_cast<float>(params.k2());
  seed_k3_ = static_cast<float>(params.k3());
}

glm::quat RotationDynamics::advance(float dt, const glm::quat& target_in,
                                    const glm::vec3* target_velocity) {
  if (!(dt > 0.0f)) return value_;
  const glm::quat target =
      usable(target_in) ? core::normalize_or_identity(target_in) : previous_target_;
  const glm::quat before = value_;
  if (method_ == DynamicsMethod::kSeed) {
    advance_seed_step(dt, target, target_velocity);
  } else {
    advance_exact_step(dt, target, target_velocity);
  }
  if (!core::is_finite(value_) || !core::is_finite(angular_velocity_)) {
    reset(target);
    return value_;
  }
  value_ = core::normalize_or_identity(value_);
  if (dot(value_, before) < 0.0f) value_ = -value_;  // keep the sequence on one hemisphere
  return value_;
}

void RotationDynamics::advance_exact_step(float dt, const glm::quat& target,
                                          const glm::vec3* target_velocity) {
  if (!coefficients_.ready || coefficients_.dt != static_cast<double>(dt)) {
    coefficients_ = DynamicsCoefficients::exact(params_, dt);
  }
  // The input over the step: start orientation and its change as a world-frame rotation vector.
  glm::quat start = previous_target_;
  glm::dvec3 change(core::rotation_vector_from_quat(target * conjugate(previous_target_)));
  if (target_velocity != nullptr) {
    change = glm::dvec3(*target_velocity) * static_cast<double>(dt);
    start = core::quat_from_rotation_vector(glm::vec3(-change)) * target;
  }
  // Everything in the tangent space at start, where the input starts at the origin.
  glm::dvec3 offset(core::rotation_vector_from_quat(value_ * conjugate(start)));
  glm::dvec3 velocity(angular_velocity_);
  advance_exact(coefficients_, glm::dvec3(0.0), change, offset, velocity);
  value_ = core::quat_from_rotation_vector(glm::vec3(offset)) * start;
  angular_velocity_ = glm::vec3(velocity);
  previous_target_ = target;
}

void RotationDynamics::advance_seed_step(float dt, const glm::quat& target,
                                         const glm::vec3* target_velocity) {
  // The thesis's UpdateValues with differences of orientations taken as rotation vectors.
  glm::vec3 xd;
  if (target_velocity == nullptr) {
    xd = core::rotation_vector_from_quat(target * conjugate(previous_target_)) / dt;
    previous_target_ = target;
  } else {
    xd = *target_velocity;
  }
  value_ = core::quat_from_rotation_vector(dt * angular_velocity_) * value_;  // y = y + T*y'
  const glm::vec3 error = core::rotation_vector_from_quat(target * conjugate(value_));  // x - y
  angular_velocity_ =
      angular_velocity_ + dt * (error + seed_k3_ * xd - seed_k1_ * angular_velocity_) / seed_k2_;
}

}  // namespace skitter::anim
