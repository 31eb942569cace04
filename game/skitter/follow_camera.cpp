#include "follow_camera.hpp"

#include <algorithm>
#include <cmath>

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
      target_(settings.target_dynamics, look_point(body, settings)) {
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
