#include "follow_camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "skitter/core/math.hpp"

namespace skitter::game {

namespace {
glm::vec3 look_point(const glm::vec3& body, const FollowCameraSettings& s) {
  return body + glm::vec3(0.0f, s.look_height, 0.0f);
}
}  // namespace

FollowCameraSettings scaled_for_size(FollowCameraSettings settings, float scale) {
  if (!(scale > 0.0f) || !std::isfinite(scale)) return settings;
  settings.distance *= scale;
  settings.min_distance *= scale;
  settings.max_distance *= scale;
  settings.look_height *= scale;
  return settings;
}

FollowCamera::FollowCamera(const FollowCameraSettings& settings, const glm::vec3& body,
                           float body_yaw)
    : settings_(settings),
      distance_(settings.distance),
      pitch_(settings.pitch),
      eye_(settings.position_dynamics, glm::vec3(0.0f)),
      target_(settings.target_dynamics, look_point(body, settings)),
      up_(settings.target_dynamics, glm::vec3(0, 1, 0)) {
  eye_.reset(desired_eye(body, body_yaw));
}

glm::vec3 FollowCamera::desired_eye(const glm::vec3& body, float body_yaw) const {
  // Behind the spider: opposite its forward (+Z rotated by yaw), turned by the orbit.
  const float yaw = body_yaw + orbit_yaw_;
  const glm::vec3 back(-std::sin(yaw), 0.0f, -std::cos(yaw));
  const float horizontal = distance_ * std::cos(pitch_);
  return look_point(body, settings_) + back * horizontal +
         glm::vec3(0.0f, distance_ * std::sin(pitch_), 0.0f);
}

glm::vec3 FollowCamera::desired_eye_on_surface(const glm::vec3& body, const glm::vec3& forward,
                                               const glm::vec3& up) const {
  const glm::vec3 u = core::normalize_or(up, glm::vec3(0, 1, 0));
  glm::vec3 f = forward - u * glm::dot(forward, u);
  f = core::normalize_or(f, glm::vec3(0, 0, 1));
  f = core::quat_from_rotation_vector(u * orbit_yaw_) * f;
  return body + u * settings_.look_height - f * (distance_ * std::cos(pitch_)) +
         u * (distance_ * std::sin(pitch_));
}

void FollowCamera::update_on_surface(float dt, const glm::vec3& body, const glm::vec3& forward,
                                     const glm::vec3& up) {
  const glm::vec3 u = core::normalize_or(up, glm::vec3(0, 1, 0));
  eye_.update(dt, desired_eye_on_surface(body, forward, u));
  target_.update(dt, body + u * settings_.look_height);
  up_.update(dt, u);
}

glm::vec3 FollowCamera::view_up() const {
  return core::normalize_or(up_.value(), glm::vec3(0, 1, 0));
}

CameraView FollowCamera::clear_view(const physics::MeshCollider& world,
                                    const glm::vec3& from) const {
  CameraView v = view();
  const glm::vec3 to_eye = v.eye - from;
  const float length = glm::length(to_eye);
  if (!(length > 0.0f)) return v;
  // Keep a little in front of the surface so the near plane does not cut into it.
  const float margin = std::min(0.1f * settings_.distance, 0.5f * length);
  physics::Ray ray;
  ray.origin = from;
  ray.direction = to_eye;
  ray.max_distance = length + margin;
  if (const auto hit = world.closest_hit(ray)) {
    v.eye = from + to_eye * (std::max(0.0f, hit->distance - margin) / length);
  }
  return v;
}

void FollowCamera::orbit(float drag_x, float drag_y) {
  if (std::isfinite(drag_x)) orbit_yaw_ -= drag_x * settings_.radians_per_pixel;
  if (std::isfinite(drag_y)) {
    pitch_ = std::clamp(pitch_ + drag_y * settings_.radians_per_pixel, settings_.min_pitch,
                        settings_.max_pitch);
  }
}

void FollowCamera::zoom(float notches) {
  if (!std::isfinite(notches)) return;
  distance_ = std::clamp(distance_ * std::pow(settings_.zoom_per_notch, notches),
                         settings_.min_distance, settings_.max_distance);
}

void FollowCamera::update(float dt, const glm::vec3& body, float body_yaw) {
  eye_.update(dt, desired_eye(body, body_yaw));
  target_.update(dt, look_point(body, settings_));
}

}  // namespace skitter::game
