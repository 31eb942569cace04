#include "skitter/anim/spider.hpp"

namespace skitter::anim {

Spider::Spider(const SpiderConfig& config, const physics::MeshCollider& ground,
               const glm::vec3& start_position, float start_yaw)
    : Spider(make_creature(config), ground, start_position, start_yaw) {}

Spider::Spider(const CreatureHandle& creature, const physics::MeshCollider& ground,
               const glm::vec3& start_position, float start_yaw)
    : registry_(std::make_unique<core::Registry>()),
      context_(std::make_unique<LocomotionContext>()) {
  context_->ground = &ground;
  entity_ = spawn_creature(*registry_, creature, ground, start_position, start_yaw);
}

CreatureControl& Spider::control() {
  return registry_->get<CreatureControl>(entity_);
}
const CreatureControl& Spider::control() const {
  return registry_->get<CreatureControl>(entity_);
}
const CreatureHandle& Spider::definition() const {
  return registry_->get<CreatureRef>(entity_).definition;
}
const SpiderBody& Spider::body() const {
  return registry_->get<SpiderBody>(entity_);
}
std::span<const LegFix> Spider::legs() const {
  return {registry_->get<CreatureLegs>(entity_).legs.data(),
          static_cast<std::size_t>(config().leg_count)};
}
const SpiderPose& Spider::pose() const {
  return registry_->get<CreaturePose>(entity_);
}

glm::vec3 Spider::home_point(int leg) const {
  return body().to_world(config().legs[static_cast<std::size_t>(leg)].home_local);
}

glm::vec3 Spider::body_velocity() const {
  return anim::body_velocity(control(), body());
}

int Spider::airborne_count() const {
  return anim::airborne_count(*definition(), registry_->get<CreatureLegs>(entity_));
}

void Spider::step(float dt) {
  step_control(dt);
  step_body(dt);
  step_legs(dt);
  solve_legs();
}

void Spider::step_control(float dt) {
  control_system(*registry_, *context_, dt);
}
void Spider::step_body(float dt) {
  body_system(*registry_, *context_, dt);
}
void Spider::step_legs(float dt) {
  legs_system(*registry_, *context_, dt);
}
void Spider::solve_legs() {
  ik_system(*registry_, *context_);
}

void Spider::redefine(const CreatureHandle& creature) {
  redefine_creature(*registry_, entity_, creature, *context_->ground);
}

void Spider::set_step_settings(const StepSettings& settings) {
  SpiderConfig next = config();
  next.step = settings;
  redefine(make_creature(next, definition()->name, definition()->rig));
}

void Spider::set_dynamics(const DynamicsParams& position, const DynamicsParams& height,
                          const DynamicsParams& orientation) {
  SpiderConfig next = config();
  next.position_dynamics = position;
  next.height_dynamics = height;
  next.orientation_dynamics = orientation;
  redefine(make_creature(next, definition()->name, definition()->rig));
}

void Spider::hash_state(core::StateHash& hash) const {
  hash_creature(*registry_, entity_, hash);
}

bool Spider::finite() const {
  return creature_finite(*registry_, entity_);
}

}  // namespace skitter::anim
