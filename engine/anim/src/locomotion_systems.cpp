#include "skitter/anim/locomotion_systems.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <span>
#include <stdexcept>

#include "skitter/anim/error.hpp"
#include "skitter/anim/landing_prediction.hpp"
#include "skitter/core/math.hpp"
#include "step_selection.hpp"

namespace skitter::anim {

namespace {

using physics::Ray;
using physics::RayHit;

bool valid_step(float dt) {
  return std::isfinite(dt) && dt > 0.0f;
}

glm::vec3 planar(const glm::vec2& v) {
  return glm::vec3(v.x, 0.0f, v.y);
}

// Straight down from `up` metres above p, reaching `down` metres below it.
Ray down_ray(const glm::vec3& p, float up, float down) {
  Ray ray;
  ray.origin = p + glm::vec3(0.0f, up, 0.0f);
  ray.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  ray.max_distance = up + down;
  return ray;
}

// A slot that casts nothing (a negative reach never hits).
Ray no_ray() {
  Ray ray;
  ray.max_distance = -1.0f;
  return ray;
}

const physics::MeshCollider& ground_of(const LocomotionContext& context) {
  if (context.ground == nullptr) {
    throw std::logic_error("skitter::anim: the locomotion context has no ground");
  }
  return *context.ground;
}

auto creatures(core::Registry& registry) {
  return registry.view<CreatureRef, CreatureControl, SpiderBody, CreatureLegs, CreaturePose>();
}

glm::vec3 home_point(const SpiderBody& body, const LegLayout& leg) {
  return body.to_world(leg.home_local);
}

// Gives every candidate creature of the view `rays_per_creature(definition)` consecutive ray
// slots, in candidate order, and returns how many slots there are. Grows the buffers only when the
// crowd has grown.
template <typename View, typename RaysPerCreature>
std::size_t assign_ray_slots(View& view, LocomotionScratch& scratch,
                             RaysPerCreature rays_per_creature) {
  const std::span<const core::Entity> candidates = view.candidates();
  if (scratch.first_ray.size() < candidates.size() + 1) {
    scratch.first_ray.resize(candidates.size() + 1);
  }
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    scratch.first_ray[i] = next;
    if (const CreatureRef* ref = view.template try_get<CreatureRef>(candidates[i])) {
      if (ref->definition) next += static_cast<std::uint32_t>(rays_per_creature(*ref->definition));
    }
  }
  scratch.first_ray[candidates.size()] = next;
  if (scratch.rays.size() < next) {
    scratch.rays.resize(next);
    scratch.hits.resize(next);
  }
  return next;
}

// Casts the slots of candidates [begin, end), on this thread. Each ray's result depends on that
// ray alone, so how the crowd is split into blocks and threads changes nothing.
void cast_block(const LocomotionContext& context, LocomotionScratch& scratch, std::size_t begin,
                std::size_t end) {
  const std::size_t first = scratch.first_ray[begin];
  const std::size_t count = scratch.first_ray[end] - first;
  ground_of(context).closest_hits(
      std::span<const Ray>(scratch.rays.data() + first, count),
      std::span<std::optional<RayHit>>(scratch.hits.data() + first, count));
}

// Creatures per block of the body and legs systems: at most 64, so that a block's components and
// rays stay in cache between the phases while a batched cast still holds hundreds of rays, and
// fewer when that leaves a thread idle. The split never changes a result, only who computes it.
std::size_t block_size(const LocomotionContext& context, std::size_t creatures) {
  const std::size_t threads =
      context.pool != nullptr ? static_cast<std::size_t>(context.pool->thread_count()) : 1;
  return std::clamp<std::size_t>((creatures + threads - 1) / threads, 1, 64);
}

}  // namespace

float swing_duration_for_speed(const StepSettings& s, float planar_speed) {
  const float d = s.duration / (1.0f + planar_speed / s.speed_for_half_duration);
  return std::max(s.min_duration, d);
}

void select_lifts(const GaitTopology& topology, const GaitSettings& gait, float step_threshold,
                  const std::array<LegFix, kMaxLegs>& legs, std::size_t n, GaitState& state,
                  const std::array<float, kMaxLegs>& urgency,
                  const std::array<bool, kMaxLegs>& airborne, std::array<bool, kMaxLegs>& lift) {
  const float threshold_join = gait.group_join_fraction;
  select_steps(topology, state, std::span<const float>(urgency.data(), n),
               std::span<const bool>(airborne.data(), n), std::span<bool>(lift.data(), n));
  // A group steps together: when one of its legs lifts, group mates that are already well off
  // their targets go with it instead of waiting a whole swing of the other groups, which would
  // leave trailing legs stretched (most of all the rear legs of 8-legged spiders).
  std::array<bool, kMaxLegs> up = airborne;
  for (std::size_t i = 0; i < n; ++i) up[i] = up[i] || lift[i];
  for (std::size_t i = 0; i < n; ++i) {
    if (!lift[i]) continue;
    for (std::size_t j = 0; j < n; ++j) {
      const LegFix& mate = legs[j];
      if (up[j] || !mate.ground_found || topology.group[j] != topology.group[i]) continue;
      const float off_target = glm::length(mate.planted_at - mate.ground_target);
      if (off_target < threshold_join * step_threshold) continue;
      if (may_lift(topology, static_cast<int>(j), std::span<const bool>(up.data(), n))) {
        lift[j] = up[j] = true;
      }
    }
  }
}

namespace {

// ---- legs: the three phases of one creature's step, between the batched casts ----

struct LegsStep {
  const CreatureDefinition& def;
  CreatureControl& control;
  const SpiderBody& body;
  CreatureLegs& legs;
  std::span<Ray> rays;
  std::span<const std::optional<RayHit>> hits;
};

// Climbing creatures cast their own probes (surface_locomotion.cpp): their slots stay empty.
void skip_probes(const LegsStep& s) {
  for (Ray& ray : s.rays) ray = no_ray();
}

// Swinging legs need no ground probe: their landing probe comes next, and if that misses they land
// on the ground target found when they lifted.
void gather_ground_probes(const LegsStep& s) {
  const SpiderConfig& c = s.def.config;
  if (c.climbing) {
    skip_probes(s);
    return;
  }
  for (int i = 0; i < c.leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    s.rays[k] = s.legs.legs[k].airborne()
                    ? no_ray()
                    : down_ray(home_point(s.body, c.legs[k]), c.step.cast_up, c.step.cast_down);
  }
}

void begin_swing(LegFix& leg, float duration, float lift_height) {
  leg.phase = LegPhase::kSwinging;
  leg.swing_time = 0.0f;
  leg.swing_duration = duration;
  leg.arc.start = leg.foot;
  leg.arc.end = leg.ground_target;
  leg.arc.lift_height = lift_height;
}

// Ground targets, urgencies and the gait's choice of who lifts; then the landing probes.
void choose_steps(const LegsStep& s) {
  const SpiderConfig& c = s.def.config;
  if (c.climbing) {
    skip_probes(s);
    return;
  }
  const StepSettings& st = c.step;
  const GaitTopology& topology = s.def.gait;
  const GaitRestPolicy rest = GaitRestPolicy::from(c.gait);
  const float planar_speed = glm::length(s.control.controller.body_planar_velocity());
  const float angular_speed = glm::length(s.body.angular_velocity());
  const auto n = static_cast<std::size_t>(c.leg_count);

  std::array<float, kMaxLegs> urgency{};
  std::array<bool, kMaxLegs> airborne{};
  std::array<bool, kMaxLegs> lift{};
  for (std::size_t i = 0; i < n; ++i) {
    LegFix& leg = s.legs.legs[i];
    const LegLayout& layout = c.legs[i];
    airborne[i] = leg.airborne();
    leg.urgency = 0.0f;
    if (leg.airborne()) continue;
    if (const auto& hit = s.hits[i]) {
      leg.ground_target = hit->point;
      leg.ground_found = true;
    } else {
      leg.ground_found = false;
    }
    if (!leg.ground_found) continue;
    const float off_target = glm::length(leg.planted_at - leg.ground_target);
    float u = off_target - st.threshold;
    const float stretch = glm::length(leg.planted_at - s.body.to_world(layout.hip_local));
    u = std::max(u, stretch - st.overreach_fraction * layout.reach());
    u = std::max(u, rest.rest_urgency(planar_speed, angular_speed, off_target));
    leg.urgency = u;
    urgency[i] = u;
  }

  select_lifts(topology, c.gait, st.threshold, s.legs.legs, n, s.legs.gait, urgency, airborne,
               lift);

  // Landing probes: re-aim every swinging foot at where its home point will be when it lands.
  const float duration = swing_duration_for_speed(st, planar_speed);
  const BodyMotion motion{s.body.position(), body_velocity(s.control, s.body),
                          s.body.angular_velocity()};
  const glm::vec3 lead = landing_lead(planar(s.control.controller.body_planar_velocity()),
                                      st.lead_seconds, st.lead_max_fraction * st.threshold);
  for (std::size_t i = 0; i < n; ++i) {
    LegFix& leg = s.legs.legs[i];
    if (lift[i]) begin_swing(leg, duration, st.height);
    if (!leg.airborne()) {
      s.rays[i] = no_ray();
      continue;
    }
    const float remaining = std::max(0.0f, leg.swing_duration - leg.swing_time);
    const glm::vec3 predicted_home =
        predict_body_point(home_point(s.body, c.legs[i]), motion, remaining);
    s.rays[i] = down_ray(predicted_home + lead, st.cast_up, st.cast_down);
  }
}

// Lands or advances every swinging foot; then the clearance probes under the moving feet.
void advance_swings(const LegsStep& s, float dt) {
  const SpiderConfig& c = s.def.config;
  if (c.climbing) {
    skip_probes(s);
    return;
  }
  for (int i = 0; i < c.leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    LegFix& leg = s.legs.legs[k];
    s.rays[k] = no_ray();
    if (!leg.airborne()) continue;
    if (const auto& hit = s.hits[k]) {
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
      continue;
    }
    leg.foot = leg.arc.position(leg.swing_time / leg.swing_duration);
    s.rays[k] = down_ray(leg.foot, c.step.cast_up, c.step.cast_up);
  }
}

// Never through the ground: a swing over an edge rides up over it.
void keep_swings_clear(const LegsStep& s) {
  if (s.def.config.climbing) return;
  for (int i = 0; i < s.def.config.leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    LegFix& leg = s.legs.legs[k];
    if (!leg.airborne()) continue;
    if (const auto& hit = s.hits[k]) leg.foot.y = std::max(leg.foot.y, hit->point.y);
  }
}

void solve_pose(const CreatureDefinition& def, const SpiderBody& body, const CreatureLegs& legs,
                CreaturePose& pose) {
  pose.body_position = body.position();
  pose.body_orientation = body.orientation();
  pose.leg_count = def.config.leg_count;
  for (int i = 0; i < def.config.leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    LegChainJob job;
    job.layout = &def.config.legs[k];
    job.body_position = pose.body_position;
    job.body_orientation = pose.body_orientation;
    job.foot_target = legs.legs[k].foot;
    if (job.layout->tip_clearance > 0.0f)
      job.foot_target += job.layout->tip_offset(pose.body_orientation);
    // A failed run is reported, never dropped: the leg keeps its previous joints, is marked
    // unsolved and counted, and debug builds stop here since finite state never fails.
    pose.solved[k] = job.Run();
    if (pose.solved[k]) {
      pose.legs[k] = job.output;
    } else {
      ++pose.ik_failures;
      assert(false && "skitter::anim: a leg's IK run failed (non-finite foot target or body)");
    }
  }
}

// Plants every foot under its home point and stands the body rest_height above the ground.
void stand(const CreatureDefinition& def, const physics::MeshCollider& ground,
           const glm::vec3& position, float yaw, CreatureControl& control, SpiderBody& body,
           CreatureLegs& legs, CreaturePose& pose) {
  const SpiderConfig& c = def.config;
  // A long cast from high above, so any terrain under the start is found.
  glm::vec3 body_start = position;
  // A climber stands on the first surface under its start (which may be under a ceiling).
  const Ray start_ray =
      c.climbing ? down_ray(position, c.step.cast_up, 1e4f) : down_ray(position, 1e4f, 1e4f);
  if (const auto hit = ground.closest_hit(start_ray)) {
    body_start.y = hit->point.y + c.rest_height;
  }
  control.controller.reset(glm::vec3(body_start.x, position.y, body_start.z), yaw);
  body.reset(body_start, yaw_rotation(yaw));
  legs = CreatureLegs{};
  for (int i = 0; i < c.leg_count; ++i) {
    LegFix& leg = legs.legs[static_cast<std::size_t>(i)];
    const glm::vec3 home = home_point(body, c.legs[static_cast<std::size_t>(i)]);
    const auto hit = ground.closest_hit(down_ray(home, c.step.cast_up, c.step.cast_down));
    leg.ground_found = hit.has_value();
    leg.ground_target = hit ? hit->point : home;
    leg.foot = leg.planted_at = leg.ground_target;
    if (hit) leg.planted_normal = leg.target_normal = hit->normal;
    leg.arc = StepArc{leg.foot, leg.foot, c.step.height};
  }
  climb_reset(control.climb, c, body_start, yaw);
  // A target placed before the teleport is not one to walk to after it.
  control.climb.taken_target_revision = control.controller.target_revision();
  solve_pose(def, body, legs, pose);
}

}  // namespace

glm::vec3 body_velocity(const CreatureControl& control, const SpiderBody& body) {
  if (control.climb.active) return control.climb.centre.velocity();
  glm::vec3 v = planar(control.controller.body_planar_velocity());
  v.y = body.vertical_velocity();
  return v;
}

int airborne_count(const CreatureDefinition& definition, const CreatureLegs& legs) {
  int n = 0;
  for (int i = 0; i < definition.config.leg_count; ++i) {
    n += legs.legs[static_cast<std::size_t>(i)].airborne() ? 1 : 0;
  }
  return n;
}

void control_system(core::Registry& registry, LocomotionContext& context, float dt) {
  if (!valid_step(dt)) return;
  creatures(registry).each_parallel(
      context.pool, [dt](std::size_t, core::Entity, CreatureRef& ref, CreatureControl& control,
                         SpiderBody& body, CreatureLegs&, CreaturePose&) {
        if (ref.definition->config.climbing) {
          climb_control(control.climb, ref.definition->config, control.input, control.controller,
                        body, dt);
          return;
        }
        control.controller.apply_input(control.input, dt);
        control.controller.update(dt);
      });
}

void body_system(core::Registry& registry, LocomotionContext& context, float dt) {
  if (!valid_step(dt)) return;
  LocomotionScratch& scratch = context.scratch;
  auto view = creatures(registry);
  const std::size_t block = block_size(context, view.candidates().size());
  assign_ray_slots(view, scratch, [](const CreatureDefinition&) { return 1; });
  // Per block: a probe under every body, one batched cast, then every body follows its aim.
  view.each_block_parallel(context.pool, block, [&](std::size_t begin, std::size_t end) {
    view.each_in(begin, end,
                 [&](std::size_t index, core::Entity, CreatureRef& ref, CreatureControl& control,
                     SpiderBody& body, CreatureLegs&, CreaturePose&) {
                   if (ref.definition->config.climbing) {
                     scratch.rays[scratch.first_ray[index]] = no_ray();
                     return;
                   }
                   const float rest = ref.definition->config.rest_height;
                   const glm::vec2 xz = control.controller.body_planar_position();
                   scratch.rays[scratch.first_ray[index]] =
                       down_ray(glm::vec3(xz.x, body.position().y, xz.y), rest, rest * 4.0f);
                 });
    cast_block(context, scratch, begin, end);
    view.each_in(begin, end,
                 [&](std::size_t index, core::Entity, CreatureRef& ref, CreatureControl& control,
                     SpiderBody& body, CreatureLegs& legs, CreaturePose&) {
                   const SpiderConfig& c = ref.definition->config;
                   if (c.climbing) {
                     climb_body(control.climb, c, ground_of(context),
                                std::span<const LegFix>(legs.legs.data(),
                                                        static_cast<std::size_t>(c.leg_count)),
                                body, dt);
                     return;
                   }
                   std::array<glm::vec3, kMaxLegs> support{};
                   for (int i = 0; i < c.leg_count; ++i) {
                     const auto k = static_cast<std::size_t>(i);
                     support[k] = legs.legs[k].support_point();
                   }
                   const glm::vec2 xz = control.controller.body_planar_position();
                   float fallback_y = body.position().y - c.rest_height;
                   if (const auto& hit = scratch.hits[scratch.first_ray[index]]) {
                     fallback_y = hit->point.y;
                   }
                   const BodyAim aim = body.aim(
                       xz.x, xz.y, control.controller.target_yaw(),
                       std::span<const glm::vec3>(support.data(), c.leg_count), fallback_y);
                   body.update(dt, xz.x, xz.y, aim);
                 });
  });
}

void legs_system(core::Registry& registry, LocomotionContext& context, float dt) {
  if (!valid_step(dt)) return;
  LocomotionScratch& scratch = context.scratch;
  auto view = creatures(registry);
  const std::size_t block = block_size(context, view.candidates().size());
  assign_ray_slots(view, scratch,
                   [](const CreatureDefinition& def) { return def.config.leg_count; });
  // Per block of creatures: each phase walks the block, then one batched cast of the block's rays.
  view.each_block_parallel(context.pool, block, [&](std::size_t begin, std::size_t end) {
    const auto phase = [&](auto&& step_phase) {
      view.each_in(begin, end,
                   [&](std::size_t index, core::Entity, CreatureRef& ref, CreatureControl& control,
                       SpiderBody& body, CreatureLegs& legs, CreaturePose&) {
                     const CreatureDefinition& def = *ref.definition;
                     const auto first = scratch.first_ray[index];
                     const auto n = static_cast<std::size_t>(def.config.leg_count);
                     step_phase(LegsStep{
                         def, control, body, legs, std::span<Ray>(scratch.rays.data() + first, n),
                         std::span<const std::optional<RayHit>>(scratch.hits.data() + first, n)});
                   });
    };
    phase([&context, dt](const LegsStep& s) {
      if (s.def.config.climbing) {
        climb_legs(s.control.climb, s.def, ground_of(context), s.body, s.legs.legs, s.legs.gait,
                   dt);
      }
      gather_ground_probes(s);
    });
    cast_block(context, scratch, begin, end);
    phase([](const LegsStep& s) { choose_steps(s); });
    cast_block(context, scratch, begin, end);
    phase([dt](const LegsStep& s) { advance_swings(s, dt); });
    cast_block(context, scratch, begin, end);
    phase([](const LegsStep& s) { keep_swings_clear(s); });
  });
}

void ik_system(core::Registry& registry, LocomotionContext& context) {
  creatures(registry).each_parallel(
      context.pool, [](std::size_t, core::Entity, CreatureRef& ref, CreatureControl&,
                       SpiderBody& body, CreatureLegs& legs,
                       CreaturePose& pose) { solve_pose(*ref.definition, body, legs, pose); });
}

void add_locomotion_systems(core::SystemSchedule& schedule, LocomotionContext& context) {
  LocomotionContext* c = &context;
  schedule.add(kLocomotionSystemNames[0], [c](core::Registry& r, double dt) {
    control_system(r, *c, static_cast<float>(dt));
  });
  schedule.add(kLocomotionSystemNames[1],
               [c](core::Registry& r, double dt) { body_system(r, *c, static_cast<float>(dt)); });
  schedule.add(kLocomotionSystemNames[2],
               [c](core::Registry& r, double dt) { legs_system(r, *c, static_cast<float>(dt)); });
  schedule.add(kLocomotionSystemNames[3], [c](core::Registry& r, double) { ik_system(r, *c); });
}

core::Entity spawn_creature(core::Registry& registry, const CreatureHandle& definition,
                            const physics::MeshCollider& ground, const glm::vec3& position,
                            float yaw) {
  if (!definition) throw Error("skitter::anim::spawn_creature: null definition");
  if (!core::is_finite(position) || !std::isfinite(yaw)) {
    throw Error("skitter::anim::spawn_creature: position and yaw must be finite");
  }
  const SpiderConfig& c = definition->config;
  CreatureControl control{SpiderInput{}, SpiderController(c, position, yaw)};
  SpiderBody body(c, position, yaw_rotation(yaw));
  CreatureLegs legs;
  CreaturePose pose;
  stand(*definition, ground, position, yaw, control, body, legs, pose);
  const core::Entity e = registry.create();
  registry.emplace<CreatureRef>(e, CreatureRef{definition});
  registry.emplace<CreatureControl>(e, control);
  registry.emplace<SpiderBody>(e, body);
  registry.emplace<CreatureLegs>(e, legs);
  registry.emplace<CreaturePose>(e, pose);
  return e;
}

void redefine_creature(core::Registry& registry, core::Entity creature,
                       const CreatureHandle& definition, const physics::MeshCollider& ground) {
  if (!definition) {
    throw Error("skitter::anim::redefine_creature: null definition");
  }
  CreatureRef* ref = registry.try_get<CreatureRef>(creature);
  CreatureControl* control = registry.try_get<CreatureControl>(creature);
  SpiderBody* body = registry.try_get<SpiderBody>(creature);
  CreatureLegs* legs = registry.try_get<CreatureLegs>(creature);
  CreaturePose* pose = registry.try_get<CreaturePose>(creature);
  if (!ref || !control || !body || !legs || !pose) {
    throw Error("skitter::anim::redefine_creature: the entity is not a creature");
  }
  const SpiderConfig& c = definition->config;
  const bool same_legs = ref->definition && ref->definition->config.leg_count == c.leg_count &&
                         ref->definition->config.climbing == c.climbing;
  ref->definition = definition;
  control->controller.set_speeds(c);
  control->controller.set_position_dynamics(c.position_dynamics);
  body->set_dynamics(c.height_dynamics, c.orientation_dynamics);
  body->set_rest_height(c.rest_height);
  control->climb.follow.set_params(c.position_dynamics);
  control->climb.centre.set_params(c.height_dynamics);
  if (same_legs) {
    solve_pose(*definition, *body, *legs, *pose);
    return;
  }
  const glm::vec3 at = body->position();
  const float yaw = control->controller.target_yaw();
  const SpiderInput input = control->input;
  *control = CreatureControl{input, SpiderController(c, at, yaw)};
  *body = SpiderBody(c, at, yaw_rotation(yaw));
  stand(*definition, ground, at, yaw, *control, *body, *legs, *pose);
}

void hash_creature(const core::Registry& registry, core::Entity creature, core::StateHash& hash) {
  const CreatureRef& ref = registry.get<CreatureRef>(creature);
  const CreatureControl& control = registry.get<CreatureControl>(creature);
  const SpiderBody& body = registry.get<SpiderBody>(creature);
  const CreatureLegs& legs = registry.get<CreatureLegs>(creature);
  const CreaturePose& pose = registry.get<CreaturePose>(creature);
  auto add3 = [&](const glm::vec3& v) {
    hash.add(v.x);
    hash.add(v.y);
    hash.add(v.z);
  };
  add3(control.controller.target_position());
  hash.add(control.controller.target_yaw());
  add3(body.position());
  const glm::quat q = body.orientation();
  hash.add(q.w);
  hash.add(q.x);
  hash.add(q.y);
  hash.add(q.z);
  add3(body_velocity(control, body));
  add3(body.angular_velocity());
  const int n = ref.definition->config.leg_count;
  for (int i = 0; i < n; ++i) {
    const LegFix& leg = legs.legs[static_cast<std::size_t>(i)];
    hash.add(static_cast<std::uint64_t>(leg.phase));
    add3(leg.foot);
    add3(leg.planted_at);
    add3(leg.arc.end);
    hash.add(leg.swing_time);
    hash.add(static_cast<std::uint64_t>(leg.step_count));
  }
  hash.add(static_cast<std::uint64_t>(legs.gait.priority_group));
  if (ref.definition->config.climbing) {
    const ClimbState& climb = control.climb;
    add3(climb.target);
    add3(climb.forward);
    add3(climb.follow.value());
    add3(climb.follow.velocity());
    add3(climb.centre.value());
    hash.add(static_cast<std::uint64_t>(climb.taken_target_revision));
    hash.add(static_cast<std::uint64_t>(climb.detachments));
  }
  for (int i = 0; i < pose.leg_count; ++i) {
    const LegChainPose& p = pose.legs[static_cast<std::size_t>(i)];
    for (int j = 0; j < p.joint_count; ++j) add3(p.joints[static_cast<std::size_t>(j)]);
  }
}

bool creature_finite(const core::Registry& registry, core::Entity creature) {
  const CreatureRef& ref = registry.get<CreatureRef>(creature);
  const CreatureControl& control = registry.get<CreatureControl>(creature);
  const SpiderBody& body = registry.get<SpiderBody>(creature);
  const CreatureLegs& legs = registry.get<CreatureLegs>(creature);
  const CreaturePose& pose = registry.get<CreaturePose>(creature);
  bool ok = core::is_finite(body.position()) && core::is_finite(body.orientation()) &&
            core::is_finite(body_velocity(control, body)) &&
            core::is_finite(control.controller.target_position());
  for (int i = 0; i < ref.definition->config.leg_count; ++i) {
    const LegFix& leg = legs.legs[static_cast<std::size_t>(i)];
    ok = ok && core::is_finite(leg.foot) && core::is_finite(leg.arc.end);
  }
  for (int i = 0; i < pose.leg_count; ++i) {
    const LegChainPose& p = pose.legs[static_cast<std::size_t>(i)];
    for (int j = 0; j < p.joint_count; ++j) ok = ok && core::is_finite(p.joints[j]);
  }
  return ok;
}

}  // namespace skitter::anim
