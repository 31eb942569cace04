#include "skitter/anim/spider_body.hpp"

#include <algorithm>
#include <cmath>

#include "skitter/core/math.hpp"

namespace skitter::anim {

glm::quat yaw_rotation(float yaw) {
  return glm::quat(std::cos(0.5f * yaw), 0.0f, std::sin(0.5f * yaw), 0.0f);
}

SpiderBody::SpiderBody(const SpiderConfig& config, const glm::vec3& position,
                       const glm::quat& orientation)
    : rest_height_(config.rest_height),
      position_(position),
      height_(config.height_dynamics, position.y),
      orientation_(config.orientation_dynamics, orientation) {}

BodyAim SpiderBody::aim(float x, float z, float yaw, std::span<const glm::vec3> support_points,
                        float fallback_ground_y) const {
  BodyAim result;
  const PlaneFit plane = fit_plane_least_squares(support_points);
  const glm::vec3 up(0, 1, 0);
  glm::vec3 normal = up;
  if (plane.valid) {
    normal = plane.normal;
    // Limit the tilt: rotate the normal back towards up when it leans too far.
    const float tilt = std::acos(std::clamp(normal.y, -1.0f, 1.0f));
    if (tilt > kMaxTiltRadians) {
      const glm::vec3 axis = core::normalize_or(glm::cross(up, normal), glm::vec3(1, 0, 0));
      normal = core::quat_from_rotation_vector(axis * kMaxTiltRadians) * up;
    }
    // Sit rest_height above the fitted plane along the (unlimited) plane normal: with p.xz fixed,
    // (p - c) . n = rest solves to p.y = c.y + (rest - (p.x - c.x) n.x - (p.z - c.z) n.z) / n.y.
    const glm::vec3& c = plane.point;
    const glm::vec3& n = plane.normal;
    result.height = c.y + (rest_height_ - (x - c.x) * n.x - (z - c.z) * n.z) / n.y;
    result.from_feet = true;
  } else {
    result.height = fallback_ground_y + rest_height_;
  }
  result.orientation =
      core::normalize_or_identity(core::rotation_between(up, normal) * yaw_rotation(yaw));
  return result;
}

void SpiderBody::update(float dt, float x, float z, const BodyAim& aim) {
  const float y = height_.update(dt, aim.height);
  orientation_.update(dt, aim.orientation);
  if (std::isfinite(x) && std::isfinite(z)) position_ = glm::vec3(x, y, z);
}

void SpiderBody::update_surface(float dt, const glm::vec3& position,
                                const glm::quat& orientation_aim) {
  orientation_.update(dt, orientation_aim);
  if (core::is_finite(position)) position_ = position;
}

void SpiderBody::reset(const glm::vec3& position, const glm::quat& orientation) {
  position_ = position;
  height_.reset(position.y);
  orientation_.reset(orientation);
}

void SpiderBody::set_dynamics(const DynamicsParams& height, const DynamicsParams& orientation) {
  height_.set_params(height);
  orientation_.set_params(orientation);
}

}  // namespace skitter::anim
