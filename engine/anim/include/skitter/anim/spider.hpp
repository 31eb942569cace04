#pragma once
/// @file
/// One creature on static ground, for code that walks a single one: a thin facade over one entity
/// of its own registry, stepped by the locomotion systems (locomotion_systems.hpp). A crowd uses
/// the systems directly on one registry. One fixed step runs four phases in this order:
///
///   step_control  target from input; planar position through the dynamics
///   step_body     height and tilt from the support points of the last step
///   step_legs     ground targets, gait, swings and touchdowns
///   solve_legs    IK of every leg for its foot target
///
/// Steps allocate nothing.

#include <memory>
#include <span>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/creature_components.hpp"
#include "skitter/anim/error.hpp"
#include "skitter/anim/locomotion_systems.hpp"
#include "skitter/anim/spider_config.hpp"
#include "skitter/core/registry.hpp"
#include "skitter/core/state_hash.hpp"
#include "skitter/physics/mesh_collider.hpp"

namespace skitter::anim {

/// The pose of one creature (kept under its first name).
using SpiderPose = CreaturePose;

/// One procedurally animated creature on static ground (see the file comment for a step's
/// phases).
class Spider {
 public:
  /// Places the body rest_height above the ground under start_position (x and z; y is ignored
  /// unless there is no ground there) and plants every foot under its home point. The ground must
  /// outlive the spider. Throws anim::Error for an invalid config or non-finite start.
  Spider(const SpiderConfig& config, const physics::MeshCollider& ground,
         const glm::vec3& start_position, float start_yaw = 0.0f);
  /// The same for a shared creature definition (e.g. from a creature file).
  Spider(const CreatureHandle& creature, const physics::MeshCollider& ground,
         const glm::vec3& start_position, float start_yaw = 0.0f);

  /// Steering applied on every following step until changed (the game's WASD).
  void set_input(const SpiderInput& input) { control().input = input; }
  SpiderController& controller() { return control().controller; }
  const SpiderController& controller() const { return control().controller; }

  /// One fixed step of dt seconds: all four phases. In each phase, dt <= 0 or NaN does nothing.
  void step(float dt);
  void step_control(float dt);
  void step_body(float dt);
  void step_legs(float dt);
  /// IK of every leg. A leg whose run fails keeps its previous joints and is reported in
  /// pose().solved and pose().ik_failures (and stops debug builds).
  void solve_legs();

  /// Live tuning (the game's sliders). Throws anim::Error for invalid values; the state
  /// carries on from where it is.
  void set_step_settings(const StepSettings& settings);
  void set_dynamics(const DynamicsParams& position, const DynamicsParams& height,
                    const DynamicsParams& orientation);
  /// A new definition where the creature stands (see redefine_creature).
  void redefine(const CreatureHandle& creature);

  const CreatureHandle& definition() const;
  const SpiderConfig& config() const { return definition()->config; }
  const GaitTopology& gait() const { return definition()->gait; }
  const SpiderBody& body() const;
  std::span<const LegFix> legs() const;
  const SpiderPose& pose() const;
  int airborne_count() const;
  /// The climbing state (meaningful when config().climbing).
  const ClimbState& climb() const { return control().climb; }
  /// World-space linear velocity of the body centre.
  glm::vec3 body_velocity() const;
  /// A world-space point of the body frame, e.g. a leg's home point.
  glm::vec3 home_point(int leg) const;

  /// Feeds every piece of simulation state into the hash (for determinism checks).
  void hash_state(core::StateHash& hash) const;
  /// True when every piece of state is finite.
  [[nodiscard]] bool finite() const;

  /// The registry and entity behind the facade.
  core::Registry& registry() { return *registry_; }
  core::Entity entity() const { return entity_; }

 private:
  CreatureControl& control();
  const CreatureControl& control() const;

  std::unique_ptr<core::Registry> registry_;
  std::unique_ptr<LocomotionContext> context_;
  core::Entity entity_{};
};

}  // namespace skitter::anim
