#pragma once
/// @file
/// The thesis's SpiderController: the player never moves the body, only an invisible target; the
/// body's ground-plane position follows the target through second-order dynamics, which is where
/// the lag, the overshoot and the settling come from. Yaw is steered the same way: input turns the
/// target's heading, and the body's orientation follows it (see SpiderBody).

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/error.hpp"
#include "skitter/anim/second_order_dynamics.hpp"
#include "skitter/anim/spider_config.hpp"

namespace skitter::anim {

/// One fixed step's worth of steering, in the target's frame. Axes are clamped to [-1, 1]; NaN
/// counts as 0.
struct SpiderInput {
  float forward = 0.0f;  ///< W = +1, S = -1
  float strafe = 0.0f;   ///< D = +1 (to the right), A = -1
  float turn = 0.0f;     ///< E = +1 (clockwise seen from above), Q = -1
  bool run = false;      ///< Shift
};

/// Moves the invisible target from input; the body's planar position follows it.
class SpiderController {
 public:
  /// Throws anim::Error for an invalid config or a non-finite start.
  SpiderController(const SpiderConfig& config, const glm::vec3& start_position, float start_yaw);

  /// Moves the target by the input over dt seconds (the game's WASD).
  void apply_input(const SpiderInput& input, float dt);
  /// Places the target directly (scripted paths). Non-finite values are ignored. A climbing
  /// creature takes the placed target too (climb_control), as seen on the surface it is on.
  void set_target(const glm::vec3& position, float yaw);
  /// Teleports target and body; the dynamics restart at rest.
  void reset(const glm::vec3& position, float yaw);
  /// Advances the body's ground-plane position towards the target by dt seconds.
  void update(float dt);
  void set_position_dynamics(const DynamicsParams& params) { planar_.set_params(params); }
  /// Walk, run and turn speeds from the config (already validated).
  void set_speeds(const SpiderConfig& config);

  /// The target on the ground plane (y is whatever the caller gave; the body's height is
  /// SpiderBody's business).
  const glm::vec3& target_position() const { return target_position_; }
  /// Unwrapped heading in radians about +Y (0 faces +Z); it does not wrap at 2*pi, so the
  /// orientation dynamics never see a jump.
  float target_yaw() const { return target_yaw_; }
  /// How many times set_target has placed the target (reset does not count): a climber takes a
  /// placed target when this changes.
  std::uint32_t target_revision() const { return target_revision_; }
  /// The body's x and z as the dynamics carried them, and their velocity.
  glm::vec2 body_planar_position() const { return planar_.value(); }
  glm::vec2 body_planar_velocity() const { return planar_.velocity(); }

 private:
  float walk_speed_;
  float run_speed_;
  float turn_speed_;
  glm::vec3 target_position_;
  float target_yaw_;
  std::uint32_t target_revision_ = 0;
  Vec2Dynamics planar_;
};

/// Unit forward vector (+Z rotated by yaw about +Y).
glm::vec3 forward_from_yaw(float yaw);

}  // namespace skitter::anim
