#pragma once
// The game's camera: it follows the spider from behind and above and looks at it, each with its
// own second-order smoothing (what Cinemachine did for the thesis), so it trails the spider's lag
// instead of copying it. Mouse drag orbits around the spider, the wheel zooms.

#include <glm/vec3.hpp>

#include "skitter/anim/second_order_dynamics.hpp"
#include "skitter/physics/mesh_collider.hpp"

namespace skitter::game {

struct FollowCameraSettings {
  float distance = 3.2f;  // metres from the spider
  float min_distance = 1.2f;
  float max_distance = 14.0f;
  float pitch = 0.45f;  // radians above the horizon
  float min_pitch = 0.05f;
  float max_pitch = 1.4f;
  float radians_per_pixel = 0.005f;  // orbit speed of a mouse drag
  float zoom_per_notch = 0.88f;      // distance factor per wheel notch towards the spider
  float look_height = 0.15f;         // look this far above the body centre
  anim::DynamicsParams position_dynamics{0.9f, 1.0f, 0.0f};
  anim::DynamicsParams target_dynamics{1.6f, 1.0f, 0.0f};
};

// The settings for a creature `scale` times the built-in spider's size (rig::size_scale: mean leg
// length over 0.76 m): every length (distance, its zoom limits, the look height) is multiplied by
// it, angles and smoothing kept, so any creature fills the frame as the spider does. A scale that
// is not positive and finite gives the settings unchanged.
FollowCameraSettings scaled_for_size(FollowCameraSettings settings, float scale);

struct CameraView {
  glm::vec3 eye{0.0f};
  glm::vec3 target{0.0f, 0.0f, 1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
};

class FollowCamera {
 public:
  FollowCamera(const FollowCameraSettings& settings, const glm::vec3& body, float body_yaw);

  // Drag pixels orbit (x: around the spider, y: pitch), wheel notches zoom.
  void orbit(float drag_x, float drag_y);
  void zoom(float notches);
  // Advances the smoothing towards the spot behind the body by dt seconds.
  void update(float dt, const glm::vec3& body, float body_yaw);
  // The same for a climbing creature: behind it along -forward and above it along its up (on a
  // wall or a ceiling too), the orbit turning about that up; the view's up follows the body's.
  void update_on_surface(float dt, const glm::vec3& body, const glm::vec3& forward,
                         const glm::vec3& up);

  CameraView view() const { return CameraView{eye_.value(), target_.value(), view_up()}; }
  // view(), with the eye pulled in front of the first surface that a ray from `from` (the
  // creature) to the eye meets, so geometry never hides the creature or holds the camera.
  CameraView clear_view(const physics::MeshCollider& world, const glm::vec3& from) const;
  float distance() const { return distance_; }
  float pitch() const { return pitch_; }
  float orbit_yaw() const { return orbit_yaw_; }

  // Where the camera aims to be for a body and heading (without smoothing).
  glm::vec3 desired_eye(const glm::vec3& body, float body_yaw) const;
  glm::vec3 desired_eye_on_surface(const glm::vec3& body, const glm::vec3& forward,
                                   const glm::vec3& up) const;

 private:
  FollowCameraSettings settings_;
  float distance_;
  float pitch_;
  float orbit_yaw_ = 0.0f;  // radians added to "behind the spider"
  anim::Vec3Dynamics eye_;
  anim::Vec3Dynamics target_;
  anim::Vec3Dynamics up_;  // only update_on_surface moves it off +Y

  glm::vec3 view_up() const;
};

}  // namespace skitter::game
