#pragma once
/// @file
/// The body's height and tilt. The legs' support points (planted feet, and where swinging feet will
/// land) define a least-squares ground plane; the body aims to sit rest_height above it along its
/// normal, tilted to it, with the yaw the controller asks for. Height and orientation each follow
/// their aim through second-order dynamics, so stepping onto a ledge lifts the body smoothly.

#include <span>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/plane_fit.hpp"
#include "skitter/anim/rotation_dynamics.hpp"
#include "skitter/anim/second_order_dynamics.hpp"
#include "skitter/anim/spider_config.hpp"
#include "skitter/core/math.hpp"

namespace skitter::anim {

struct BodyAim {
  float height = 0.0f;  ///< world y the body centre aims for
  glm::quat orientation{1, 0, 0, 0};
  bool from_feet = false;  ///< false when the feet gave no valid plane and the fallback was used
};

/// The body's height and tilt, following the ground plane under the feet.
class SpiderBody {
 public:
  /// The body never tilts more than this away from world up, however steep the feet's plane.
  static constexpr float kMaxTiltRadians = 0.6f;

  SpiderBody(const SpiderConfig& config, const glm::vec3& position, const glm::quat& orientation);

  /// The aim for a body at planar position (x, z) with the given yaw: from the plane through
  /// support_points when it is valid, else rest_height above fallback_ground_y, level.
  BodyAim aim(float x, float z, float yaw, std::span<const glm::vec3> support_points,
              float fallback_ground_y) const;

  /// Moves height and orientation towards the aim by dt; the planar position is the controller's.
  void update(float dt, float x, float z, const BodyAim& aim);
  /// Climbing creatures: the position is placed as given (surface_locomotion.cpp computes it)
  /// and the orientation follows orientation_aim through the rotation dynamics, untilted.
  void update_surface(float dt, const glm::vec3& position, const glm::quat& orientation_aim);
  /// Climbing creatures: moves the body centre, keeping the orientation and its dynamics.
  void place(const glm::vec3& position) {
    if (core::is_finite(position)) position_ = position;
  }
  void reset(const glm::vec3& position, const glm::quat& orientation);
  void set_dynamics(const DynamicsParams& height, const DynamicsParams& orientation);
  void set_rest_height(float rest_height) { rest_height_ = rest_height; }

  glm::vec3 position() const { return position_; }
  glm::quat orientation() const { return orientation_.value(); }
  float vertical_velocity() const { return height_.velocity(); }
  glm::vec3 angular_velocity() const { return orientation_.angular_velocity(); }
  glm::vec3 up() const { return orientation() * glm::vec3(0, 1, 0); }
  glm::vec3 to_world(const glm::vec3& body_point) const {
    return position_ + orientation() * body_point;
  }

 private:
  float rest_height_;
  glm::vec3 position_;
  ScalarDynamics height_;
  RotationDynamics orientation_;
};

/// The unit quaternion for a heading about +Y (0 faces +Z).
glm::quat yaw_rotation(float yaw);

}  // namespace skitter::anim
