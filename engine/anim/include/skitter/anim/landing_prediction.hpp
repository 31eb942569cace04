#pragma once
/// @file
/// Where a stepping foot should land: the leg's home point is fixed to the body, so predict where
/// the body will carry it by the time the foot comes down, from the body's linear and angular
/// velocity, and land a little ahead of that along the body's motion, so the foot stays planted for
/// longer.

#include <glm/vec3.hpp>

namespace skitter::anim {

/// The body's linear and angular velocity, for predicting where a foot should land.
struct BodyMotion {
  glm::vec3 position{0.0f};          ///< body centre, world
  glm::vec3 linear_velocity{0.0f};   ///< m/s, world
  glm::vec3 angular_velocity{0.0f};  ///< rad/s, world (axis * rate)
};

/// The world position, `seconds` from now, of a point rigidly attached to the body, for constant
/// linear and angular velocity: c + v*t + R(w*t) * (p - c). Non-finite inputs leave the point where
/// it is.
glm::vec3 predict_body_point(const glm::vec3& point_world, const BodyMotion& motion, float seconds);

/// The lead added to the predicted home point: linear velocity times lead_seconds, its length
/// capped at max_lead. Zero for a still or non-finite velocity.
glm::vec3 landing_lead(const glm::vec3& linear_velocity, float lead_seconds, float max_lead);

}  // namespace skitter::anim
