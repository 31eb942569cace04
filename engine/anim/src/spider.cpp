#include "skitter/anim/spider.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "skitter/anim/landing_prediction.hpp"
#include "skitter/core/math.hpp"

namespace skitter::anim {

namespace {

// Straight down from `up` metres above p, reaching `down` metres below it.
std::optional<physics::RayHit> cast_down(const physics::MeshCollider& ground, const glm::vec3& p,
                                         float up, float down) {
  physics::Ray ray;
  ray.origin = p + glm::vec3(0.0f, up, 0.0f);
  ray.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  ray.max_distance = up + down;
  return ground.closest_hit(ray);
}

glm::vec3 planar(const glm::vec2& v) {
  return glm::vec3(v.x, 0.0f, v.y);
}

bool valid_step(float dt) {
  return std::isfinite(dt) && dt > 0.0f;
}

}  // namespace

Spider::Spider(const SpiderConfig& config, const physics::MeshCollider& ground,
               const glm::vec3& start_position, float start_yaw)
    : config_(config),
      ground_(&ground),
      controller_(config, start_position, start_yaw),
      body_(config, start_position, yaw_rotation(start_yaw)),
      gait_(config.leg_count) {
  rest_policy_.max_linear_speed = config_.step.rest_speed;
  rest_policy_.rest_tolerance = config_.step.rest_tolerance;

  // Stand on the ground under the start: a long cast from high above so any terrain is found.
  glm::vec3 body_start = start_position;
  if (const auto hit = cast_down(ground, start_position, 1e4f, 2e4f)) {
    body_start.y = hit->point.y + config_.rest_height;
  }
  controller_.reset(glm::vec3(body_start.x, start_position.y, body_start.z), start_yaw);
  body_.reset(body_start, yaw_rotation(start_yaw));
  for (int i = 0; i < config_.leg_count; ++i) {
    LegFix& leg = legs_[static_cast<std::size_t>(i)];
    const glm::vec3 home = home_point(i);
    const auto hit = cast_down(ground, home, config_.step.cast_up, config_.step.cast_down);
    leg.ground_found = hit.has_value();
    leg.ground_target = hit ? hit->point : home;
    leg.foot = leg.planted_at = leg.ground_target;
    leg.arc = StepArc{leg.foot, leg.foot, config_.step.height};
  }
  solve_legs();
}

glm::vec3 Spider::home_point(int leg) const {
  return body_.to_world(config_.legs[static_cast<std::size_t>(leg)].home_local);
}

glm::vec3 Spider::body_velocity() const {
  glm::vec3 v = planar(controller_.body_planar_velocity());
  v.y = body_.vertical_velocity();
  return v;
}

int Spider::airborne_count() const {
  int n = 0;
  for (const LegFix& leg : legs()) n += leg.airborne() ? 1 : 0;
  return n;
}

void Spider::step(float dt) {
  if (!valid_step(dt)) return;
  step_control(dt);
  step_body(dt);
  step_legs(dt);
  solve_legs();
}

void Spider::step_control(float dt) {
  if (!valid_step(dt)) return;
  controller_.apply_input(input_, dt);
  controller_.update(dt);
}

void Spider::step_body(float dt) {
  if (!valid_step(dt)) return;
  std::array<glm::vec3, kMaxLegs> support{};
  for (int i = 0; i < config_.leg_count; ++i) {
    support[static_cast<std::size_t>(i)] = legs_[static_cast<std::size_t>(i)].support_point();
  }
  const glm::vec2 xz = controller_.body_planar_position();
  const glm::vec3 at(xz.x, body_.position().y, xz.y);
  float fallback_y = body_.position().y - config_.rest_height;
  if (const auto hit = cast_down(*ground_, at, config_.rest_height, config_.rest_height * 4.0f)) {
    fallback_y = hit->point.y;
  }
  const BodyAim aim =
      body_.aim(xz.x, xz.y, controller_.target_yaw(),
                std::span<const glm::vec3>(support.data(), config_.leg_count), fallback_y);
  body_.update(dt, xz.x, xz.y, aim);
}

float Spider::swing_duration_for_speed(float planar_speed) const {
  const StepSettings& s = config_.step;
  const float d = s.duration / (1.0f + planar_speed / s.speed_for_half_duration);
  return std::max(s.min_duration, d);
}

void Spider::begin_swing(LegFix& leg, float duration) {
  leg.phase = LegPhase::kSwinging;
  leg.swing_time = 0.0f;
  leg.swing_duration = duration;
  leg.arc.start = leg.foot;
  leg.arc.end = leg.ground_target;
  leg.arc.lift_height = config_.step.height;
}

// Re-aims a swinging foot at where its home point will be when it lands, then advances the swing.
void Spider::retarget_swing(LegFix& leg, int index, float dt) {
  const StepSettings& s = config_.step;
  const BodyMotion motion{body_.position(), body_velocity(), body_.angular_velocity()};
  const float remaining = std::max(0.0f, leg.swing_duration - leg.swing_time);
  const glm::vec3 predicted_home = predict_body_point(home_point(index), motion, remaining);
  const glm::vec3 lead = landing_lead(planar(controller_.body_planar_velocity()), s.lead_seconds,
                                      s.lead_max_fraction * s.threshold);
  if (const auto hit = cast_down(*ground_, predicted_home + lead, s.cast_up, s.cast_down)) {
    leg.arc.end = hit->point;
  } else if (leg.ground_found) {
    leg.arc.end = leg.ground_target;
  }

  leg.swing_time += dt;
  if (leg.swing_time >= leg.swing_duration) {
    leg.phase = LegPhase::kPlanted;
    leg.foot = leg.planted_at = leg.arc.end;
    leg.swing_time = 0.0f;
    ++leg.step_count;
    return;
  }
  leg.foot = leg.arc.position(leg.swing_time / leg.swing_duration);
  // Never through the ground: a swing over an edge rides up over it.
  if (const auto hit = cast_down(*ground_, leg.foot, s.cast_up, s.cast_up)) {
    leg.foot.y = std::max(leg.foot.y, hit->point.y);
  }
}

void Spider::step_legs(float dt) {
  if (!valid_step(dt)) return;
  const StepSettings& s = config_.step;
  const float planar_speed = glm::length(controller_.body_planar_velocity());
  const float angular_speed = glm::length(body_.angular_velocity());
  const std::size_t n = static_cast<std::size_t>(config_.leg_count);

  std::array<float, kMaxLegs> urgency{};
  std::array<bool, kMaxLegs> airborne{};
  std::array<bool, kMaxLegs> lift{};
  for (std::size_t i = 0; i < n; ++i) {
    LegFix& leg = legs_[i];
    const LegLayout& layout = config_.legs[i];
    const glm::vec3 home = home_point(static_cast<int>(i));
    if (const auto hit = cast_down(*ground_, home, s.cast_up, s.cast_down)) {
      leg.ground_target = hit->point;
      leg.ground_found = true;
    } else {
      leg.ground_found = false;
    }
    airborne[i] = leg.airborne();
    leg.urgency = 0.0f;
    if (leg.airborne() || !leg.ground_found) continue;
    const float off_target = glm::length(leg.planted_at - leg.ground_target);
    float u = off_target - s.threshold;
    const float stretch = glm::length(leg.planted_at - body_.to_world(layout.hip_local));
    u = std::max(u, stretch - s.overreach_fraction * layout.reach());
    u = std::max(u, rest_policy_.rest_urgency(planar_speed, angular_speed, off_target));
    leg.urgency = u;
    urgency[i] = u;
  }

  gait_.select_steps(std::span<const float>(urgency.data(), n),
                     std::span<const bool>(airborne.data(), n), std::span<bool>(lift.data(), n));
  // A group steps together: when one of its legs lifts, group mates that are already well off
  // their targets go with it instead of waiting a whole swing of the other group, which would
  // leave trailing legs stretched (most of all the rear legs of 8-legged spiders).
  std::array<bool, kMaxLegs> up = airborne;
  for (std::size_t i = 0; i < n; ++i) up[i] = up[i] || lift[i];
  for (std::size_t i = 0; i < n; ++i) {
    if (!lift[i]) continue;
    for (std::size_t j = 0; j < n; ++j) {
      const LegFix& mate = legs_[j];
      if (up[j] || !mate.ground_found ||
          gait_.group_of(static_cast<int>(j)) != gait_.group_of(static_cast<int>(i))) {
        continue;
      }
      const float off_target = glm::length(mate.planted_at - mate.ground_target);
      if (off_target < s.group_join_fraction * s.threshold) continue;
      if (gait_.may_lift(static_cast<int>(j), std::span<const bool>(up.data(), n)))
        lift[j] = up[j] = true;
    }
  }

  const float duration = swing_duration_for_speed(planar_speed);
  for (std::size_t i = 0; i < n; ++i) {
    LegFix& leg = legs_[i];
    if (lift[i]) begin_swing(leg, duration);
    if (leg.airborne()) retarget_swing(leg, static_cast<int>(i), dt);
  }
}

void Spider::solve_legs() {
  pose_.body_position = body_.position();
  pose_.body_orientation = body_.orientation();
  pose_.leg_count = config_.leg_count;
  for (int i = 0; i < config_.leg_count; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    LegChainJob job;
    job.layout = &config_.legs[k];
    job.body_position = pose_.body_position;
    job.body_orientation = pose_.body_orientation;
    job.foot_target = legs_[k].foot;
    if (job.Run()) pose_.legs[k] = job.output;
  }
}

void Spider::set_step_settings(const StepSettings& settings) {
  SpiderConfig next = config_;
  next.step = settings;
  next.validate();
  config_ = next;
  rest_policy_.max_linear_speed = settings.rest_speed;
  rest_policy_.rest_tolerance = settings.rest_tolerance;
}

void Spider::set_dynamics(const DynamicsParams& position, const DynamicsParams& height,
                          const DynamicsParams& orientation) {
  SpiderConfig next = config_;
  next.position_dynamics = position;
  next.height_dynamics = height;
  next.orientation_dynamics = orientation;
  next.validate();
  config_ = next;
  controller_.set_position_dynamics(position);
  body_.set_dynamics(height, orientation);
}

void Spider::hash_state(core::StateHash& hash) const {
  auto add3 = [&](const glm::vec3& v) {
    hash.add(v.x);
    hash.add(v.y);
    hash.add(v.z);
  };
  add3(controller_.target_position());
  hash.add(controller_.target_yaw());
  add3(body_.position());
  const glm::quat q = body_.orientation();
  hash.add(q.w);
  hash.add(q.x);
  hash.add(q.y);
  hash.add(q.z);
  add3(body_velocity());
  add3(body_.angular_velocity());
  for (const LegFix& leg : legs()) {
    hash.add(static_cast<std::uint64_t>(leg.phase));
    add3(leg.foot);
    add3(leg.planted_at);
    add3(leg.arc.end);
    hash.add(leg.swing_time);
    hash.add(static_cast<std::uint64_t>(leg.step_count));
  }
  for (int i = 0; i < pose_.leg_count; ++i) {
    add3(pose_.legs[static_cast<std::size_t>(i)].knee);
    add3(pose_.legs[static_cast<std::size_t>(i)].foot);
  }
}

bool Spider::finite() const {
  bool ok = core::is_finite(body_.position()) && core::is_finite(body_.orientation()) &&
            core::is_finite(body_velocity()) && core::is_finite(controller_.target_position());
  for (const LegFix& leg : legs())
    ok = ok && core::is_finite(leg.foot) && core::is_finite(leg.arc.end);
  for (int i = 0; i < pose_.leg_count; ++i) {
    const LegChainPose& p = pose_.legs[static_cast<std::size_t>(i)];
    ok = ok && core::is_finite(p.knee) && core::is_finite(p.foot);
  }
  return ok;
}

}  // namespace skitter::anim
