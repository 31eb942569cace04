#pragma once
/// @file
/// A whole procedurally animated spider on static ground: the controller moves the target and the
/// body's planar position, the body fits its height and tilt to the feet, the legs find footholds
/// and step under the gait's rules, and IK poses every leg. One fixed step runs four phases in this
/// order (the ECS systems in spider_systems.hpp call them the same way):
///
///   step_control  target from input; planar position through the dynamics
///   step_body     height and tilt from the support points of the last step
///   step_legs     ground targets, gait, swings and touchdowns
///   solve_legs    IK of every leg for its foot target
///
/// Steps allocate nothing: legs live in fixed arrays of kMaxLegs.

#include <array>
#include <cstdint>
#include <span>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/gait.hpp"
#include "skitter/anim/leg_chain.hpp"
#include "skitter/anim/leg_fix.hpp"
#include "skitter/anim/spider_body.hpp"
#include "skitter/anim/spider_config.hpp"
#include "skitter/anim/spider_controller.hpp"
#include "skitter/core/state_hash.hpp"
#include "skitter/physics/mesh_collider.hpp"

namespace skitter::anim {

/// Everything a renderer needs to draw a spider: body transform and every leg's joints.
struct SpiderPose {
  glm::vec3 body_position{0.0f};
  glm::quat body_orientation{1, 0, 0, 0};
  int leg_count = 0;
  std::array<LegChainPose, kMaxLegs> legs{};
};

/// A whole procedurally animated spider on static ground (see the file comment for a step's
/// phases).
class Spider {
 public:
  /// Places the body rest_height above the ground under start_position (x and z; y is ignored
  /// unless there is no ground there) and plants every foot under its home point. The ground must
  /// outlive the spider. Throws std::invalid_argument for an invalid config or non-finite start.
  Spider(const SpiderConfig& config, const physics::MeshCollider& ground,
         const glm::vec3& start_position, float start_yaw = 0.0f);

  /// Steering applied on every following step until changed (the game's WASD).
  void set_input(const SpiderInput& input) { input_ = input; }
  SpiderController& controller() { return controller_; }
  const SpiderController& controller() const { return controller_; }

  /// One fixed step of dt seconds: all four phases. In each phase, dt <= 0 or NaN does nothing.
  void step(float dt);
  void step_control(float dt);
  void step_body(float dt);
  void step_legs(float dt);
  void solve_legs();

  /// Live tuning (the game's sliders). Throws std::invalid_argument for invalid values; the state
  /// carries on from where it is.
  void set_step_settings(const StepSettings& settings);
  void set_dynamics(const DynamicsParams& position, const DynamicsParams& height,
                    const DynamicsParams& orientation);

  const SpiderConfig& config() const { return config_; }
  const SpiderBody& body() const { return body_; }
  std::span<const LegFix> legs() const {
    return {legs_.data(), static_cast<std::size_t>(config_.leg_count)};
  }
  const SpiderPose& pose() const { return pose_; }
  const GaitCoordinator& gait() const { return gait_; }
  int airborne_count() const;
  /// World-space linear velocity of the body centre.
  glm::vec3 body_velocity() const;
  /// A world-space point of the body frame, e.g. a leg's home point.
  glm::vec3 home_point(int leg) const;

  /// Feeds every piece of simulation state into the hash (for determinism checks).
  void hash_state(core::StateHash& hash) const;
  /// True when every piece of state is finite.
  bool finite() const;

 private:
  float swing_duration_for_speed(float planar_speed) const;
  void begin_swing(LegFix& leg, float duration);
  void retarget_swing(LegFix& leg, int index, float dt);

  SpiderConfig config_;
  const physics::MeshCollider* ground_;
  SpiderInput input_{};
  SpiderController controller_;
  SpiderBody body_;
  GaitCoordinator gait_;
  GaitRestPolicy rest_policy_{};
  std::array<LegFix, kMaxLegs> legs_{};
  SpiderPose pose_{};
};

}  // namespace skitter::anim
