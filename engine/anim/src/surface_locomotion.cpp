#include "skitter/anim/surface_locomotion.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "skitter/anim/landing_prediction.hpp"
#include "skitter/anim/plane_fit.hpp"
#include "skitter/anim/spider_controller.hpp"
#include "skitter/anim/step_arc.hpp"
#include "skitter/core/math.hpp"
#include "step_selection.hpp"

namespace skitter::anim {

namespace {

using physics::Ray;
using physics::RayHit;

// How much the probe along body down weighs against the feet's plane in the aim for up.
constexpr float kProbeWeight = 0.5f;
// The body centre keeps this far (in body radii) from any surface it moves towards.
constexpr float kBodyMargin = 1.2f;
// The body's ball is at most this share of the rest height, so that it never lifts the body off
// the surface it stands on.
constexpr float kClearanceOfRest = 0.9f;
// A leg cannot fold its foot closer to the hip than this share of its reach.
constexpr float kMinReachFraction = 0.35f;
// Planted feet keep within this share of the leg's reach (the IK's full stretch is not exact).
constexpr float kMaxReachFraction = 0.98f;
constexpr float kTurnSlowStart = 0.05f;  // radians
constexpr float kTurnSlowRange = 0.25f;
constexpr float kMinCornerSpeed = 0.1f;
// How far ahead (in rest heights plus body radii) the body feels for a surface to turn to.
constexpr float kAheadReach = 1.5f;
// A detached body looks this far (in rest heights) along its down for a surface.
constexpr float kRecoveryReach = 12.0f;
// Two feet stem across the body when their surfaces' normals are further apart than 120 degrees.
constexpr float kOpposedCosine = -0.5f;
// A foot is on the body's own surface when that surface's normal is within 60 degrees of up.
constexpr float kOwnSurfaceCosine = 0.5f;
// Past an edge with nothing along down, the direction away from the nearest surface point weighs
// this much against the feet's plane in the aim for up (a fin's top edge: 1 leaves the body
// stalling above it for seconds, 3 rolls it over); nearer than kEdgeMinDistance it has none.
constexpr float kEdgeTurnWeight = 3.0f;
constexpr float kEdgeMinDistance = 1e-4f;
// How far behind an edge (m) the test for a solid there starts: thinner solids read as sheets.
constexpr float kBehindStep = 0.005f;
// Two surfaces a swing goes between face each other when their normals are more than about 150
// degrees apart (|n0 + n1|^2 = 2 + 2 cos 150 = 0.27) and the landing is in front of the take-off.
constexpr float kFacingLiftSquared = 0.27f;
// A foothold is in the hip's sight when the point this far (m) off its surface is: the segment to
// the point itself ends on the surface.
constexpr float kSightLift = 1e-3f;
// How far (m) along a foothold's normal a solid covering it is looked for.
constexpr float kCoverReach = 10.0f;

float axis(float v) {
  return std::isfinite(v) ? std::clamp(v, -1.0f, 1.0f) : 0.0f;
}

glm::vec3 project_on_plane(const glm::vec3& v, const glm::vec3& n) {
  return v - n * glm::dot(v, n);
}

// How far the foot is from where the chain after the coxa starts, as a share of that chain's
// length: a coxa only turns about the body's up, so a foot far above or below the hip is out of
// reach sooner than the summed bone lengths say. Also the distance from the hip.
struct Stretch {
  float fraction;
  float from_hip;
};
Stretch leg_stretch(const LegLayout& layout, const glm::vec3& hip, const glm::vec3& up,
                    const glm::vec3& foot) {
  const glm::vec3 to_foot = foot - hip;
  glm::vec3 start = hip;
  float chain = layout.reach();
  if (layout.has_coxa()) {
    const float coxa = layout.bone_lengths[0];
    start = hip + core::normalize_or(project_on_plane(to_foot, up), glm::vec3(0.0f)) * coxa;
    chain -= coxa;
  }
  return {glm::length(foot - start) / chain, glm::length(to_foot)};
}

// Whether a planted foot at `point` is within what the leg can hold from the body as it is: no
// farther than kMaxReachFraction of the chain after the coxa and not folded nearer the hip than
// kMinReachFraction of its reach.
bool in_reach(const LegLayout& layout, const SpiderBody& body, const glm::vec3& point) {
  const Stretch stretch = leg_stretch(layout, body.to_world(layout.hip_local), body.up(), point);
  return stretch.fraction <= kMaxReachFraction &&
         stretch.from_hip >= kMinReachFraction * layout.reach();
}

// The first hit of the ray when it is a front face: a back face means the ray began inside
// geometry, where no foothold or surface is.
std::optional<RayHit> front_hit(const physics::MeshCollider& ground, const Ray& ray) {
  const auto hit = ground.closest_hit(ray);
  if (!hit || glm::dot(hit->normal, ray.direction) >= 0.0f) return std::nullopt;
  return hit;
}

Ray make_ray(const glm::vec3& origin, const glm::vec3& direction, float length) {
  Ray ray;
  ray.origin = origin;
  ray.direction = direction;
  ray.max_distance = length;
  return ray;
}

// Whether no face lies on the segment from a to b.
bool in_sight(const physics::MeshCollider& ground, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 d = b - a;
  const float length = glm::length(d);
  return length <= 0.0f || !ground.any_hit(make_ray(a, d / length, length));
}

// The body orientation with up along n and forward along the heading projected on the plane.
glm::quat surface_orientation(const glm::vec3& n, const glm::vec3& heading,
                              const glm::vec3& fallback_forward) {
  glm::vec3 f = project_on_plane(heading, n);
  if (glm::dot(f, f) < 1e-8f) f = project_on_plane(fallback_forward, n);
  f = core::normalize_or(f, glm::vec3(0, 0, 1));
  const glm::vec3 left = glm::normalize(glm::cross(n, f));
  f = glm::cross(left, n);
  return core::normalize_or_identity(glm::quat_cast(glm::mat3(left, n, f)));
}

// Whether a swing goes between facing surfaces, a floor and the ceiling over it, say: normals
// nearly opposed and the landing in front of the take-off surface. (Back to back, round a slab's
// edge from its underside to its top, is a convex turn.)
bool swings_between_facing_surfaces(const LegFix& leg) {
  const glm::vec3 mean = leg.planted_normal + leg.target_normal;
  return glm::dot(mean, mean) <= kFacingLiftSquared &&
         glm::dot(leg.arc.end - leg.arc.start, leg.planted_normal) > 0.0f;
}

// Which way a swing lifts: along the mean of the take-off and landing normals, or between facing
// surfaces, where that mean says nothing, towards the body parallel to both surfaces (so that the
// foot leaves neither by going behind it), which is where the free space between them is.
glm::vec3 swing_lift(const LegFix& leg, const glm::vec3& body_position) {
  if (!swings_between_facing_surfaces(leg)) {
    return core::normalize_or(leg.planted_normal + leg.target_normal, leg.target_normal);
  }
  const glm::vec3 across =
      core::normalize_or(leg.planted_normal - leg.target_normal, leg.planted_normal);
  const glm::vec3 to_body = body_position - 0.5f * (leg.arc.start + leg.arc.end);
  return core::normalize_or(to_body - across * glm::dot(to_body, across), leg.planted_normal);
}

// Where a swinging foot is at phase: the straight line from take-off to landing (progress delayed
// at both ends, as StepArc does), lifted along swing_lift by a sine bump that grows with the turn
// between the surfaces, so a swing around an edge clears it. Between facing surfaces the line
// runs through the free space between them and the bump is the step's own lift height.
glm::vec3 climb_arc_position(const LegFix& leg, const glm::vec3& lift, float phase) {
  const float t = std::isfinite(phase) ? std::clamp(phase, 0.0f, 1.0f) : 0.0f;
  if (t >= 1.0f) return leg.arc.end;
  const glm::vec3 chord = leg.arc.end - leg.arc.start;
  const float turn =
      swings_between_facing_surfaces(leg)
          ? 0.0f
          : 1.0f - std::clamp(glm::dot(leg.planted_normal, leg.target_normal), -1.0f, 1.0f);
  const float height = leg.arc.lift_height + std::abs(glm::dot(chord, lift)) * 0.5f +
                       turn * 0.5f * glm::length(chord);
  return leg.arc.start + chord * step_arc_horizontal_progress(t) +
         lift * (height * std::sin(core::kPi * t));
}

// Where the body centre may go from p0 towards p with orientation q so that no planted foot is
// folded nearer its hip than kMinReachFraction of the leg (the move is cut back for that, as a
// whole), then pulled towards every planted foot stretched past kMaxReachFraction by the excess
// (a few projection passes, since one leg's pull can stretch another): a turn of the body, not
// only a move, can stretch a leg, and a foot out of reach slides.
glm::vec3 keep_planted_feet_in_reach(const SpiderConfig& config, std::span<const LegFix> legs,
                                     const glm::quat& q0, const glm::quat& q, const glm::vec3& p0,
                                     glm::vec3 p) {
  const glm::vec3 up = q * glm::vec3(0, 1, 0);
  const glm::vec3 up0 = q0 * glm::vec3(0, 1, 0);
  const auto folds = [&](const glm::vec3& centre, std::size_t k) {
    const LegLayout& layout = config.legs[k];
    return leg_stretch(layout, centre + q * layout.hip_local, up, legs[k].planted_at).from_hip;
  };
  float scale = 1.0f;
  for (; scale > 0.0f; scale -= 0.25f) {
    const glm::vec3 trial = p0 + (p - p0) * scale;
    bool folded = false;
    for (int i = 0; i < config.leg_count && !folded; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (legs[k].airborne()) continue;
      const float limit = kMinReachFraction * config.legs[k].reach();
      folded = folds(trial, k) < limit && folds(trial, k) < folds(p0, k);
    }
    if (!folded) break;
  }
  p = p0 + (p - p0) * std::max(scale, 0.0f);
  for (int pass = 0; pass < 4; ++pass) {
    for (int i = 0; i < config.leg_count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (legs[k].airborne()) continue;
      const LegLayout& layout = config.legs[k];
      const glm::vec3 hip = p + q * layout.hip_local;
      const Stretch stretch = leg_stretch(layout, hip, up, legs[k].planted_at);
      const float before =
          leg_stretch(layout, p0 + q0 * layout.hip_local, up0, legs[k].planted_at).fraction;
      const float allowed = std::max(kMaxReachFraction, before);
      if (stretch.fraction <= allowed) continue;
      const float chain = layout.reach() - (layout.has_coxa() ? layout.bone_lengths[0] : 0.0f);
      const glm::vec3 to_foot = core::normalize_or(legs[k].planted_at - hip, glm::vec3(0.0f));
      p += to_foot * ((stretch.fraction - allowed) * chain);
    }
  }
  return p;
}

// The normal of the surface a leg bears on: where it is planted, or where it will land.
const glm::vec3& bearing_normal(const LegFix& leg) {
  return leg.airborne() ? leg.target_normal : leg.planted_normal;
}

// Whether two feet bear on surfaces that face each other across the body (opposed normals, each
// foot in front of the other's surface): the walls of a corridor, not two sides of a pillar.
bool feet_stem_across(const SpiderConfig& config, std::span<const LegFix> legs) {
  const auto n = static_cast<std::size_t>(config.leg_count);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const glm::vec3& na = bearing_normal(legs[a]);
      if (glm::dot(na, bearing_normal(legs[b])) < kOpposedCosine &&
          glm::dot(legs[b].support_point() - legs[a].support_point(), na) > 0.0f) {
        return true;
      }
    }
  }
  return false;
}

// The summed normals of the feet on the body's own surface: within kOwnSurfaceCosine of up.
glm::vec3 own_surface_normal_sum(const SpiderConfig& config, std::span<const LegFix> legs,
                                 const glm::vec3& up) {
  glm::vec3 sum(0.0f);
  for (int i = 0; i < config.leg_count; ++i) {
    const glm::vec3& m = bearing_normal(legs[static_cast<std::size_t>(i)]);
    if (glm::dot(m, up) > kOwnSurfaceCosine) sum += m;
  }
  return sum;
}

// p moved out to `clearance` from the surfaces it is in front of (two passes, for a crease).
glm::vec3 keep_clear_of_surfaces(const physics::MeshCollider& ground, glm::vec3 p,
                                 float clearance) {
  for (int pass = 0; pass < 2; ++pass) {
    const auto nearest = ground.closest_point(p, clearance);
    if (!nearest || nearest->distance <= kEdgeMinDistance || nearest->distance >= clearance) break;
    const glm::vec3 offset = p - nearest->point;
    if (glm::dot(offset, nearest->normal) <= 0.0f) break;  // behind the face: not ours to move
    p = nearest->point + offset * (clearance / nearest->distance);
  }
  return p;
}

// Whether a surface point is covered by a solid standing on it (the floor under a box that has no
// bottom face, which a cast starting inside the box finds): along its normal the first surface
// met is a solid's inside, and the hip does not see the point. (At the foot of a wall the first
// test alone can graze the wall; the hip sees such a point.)
bool under_a_solid(const physics::MeshCollider& ground, const RayHit& hit, const glm::vec3& hip) {
  const glm::vec3 off = hit.point + hit.normal * kSightLift;
  const auto cover = ground.closest_hit(make_ray(off, hit.normal, kCoverReach));
  return cover && glm::dot(cover->normal, hit.normal) > 0.0f && !in_sight(ground, hip, off);
}

// Whether the nearest surface point (of a body past an edge) is on the edge of a solid rather than
// the border of an open sheet: from just behind the point, a ray across the border in the nearest
// face's plane meets the inside of the solid's other face there. Beyond a sheet's border it meets
// nothing, or the front of something else.
bool solid_behind(const physics::MeshCollider& ground, const physics::ClosestPoint& nearest,
                  const glm::vec3& away, float reach) {
  const glm::vec3 across = project_on_plane(away, nearest.normal);
  if (glm::dot(across, across) < 1e-8f) return true;  // inside a face, not at its border
  const glm::vec3 d = glm::normalize(across);
  const auto hit = ground.closest_hit(make_ray(nearest.point - away * kBehindStep, d, reach));
  return hit && glm::dot(hit->normal, d) > 0.0f;
}

// What a body with nothing along its down does about the nearest surface point.
// - Past the edge of a solid (over a thin wall's top, whose far face is beyond the probe) it turns
//   towards the direction away from that point, so that it rolls over the edge rather than
//   climbing on past it with its feet left behind.
// - Past the border of an open sheet, where there is nothing to roll onto, it goes no farther out.
struct PastEdge {
  glm::vec3 turn{0.0f};     ///< added to the aim for up
  glm::vec3 outward{0.0f};  ///< unit, along the body's surface away from a sheet's border; or 0
};
PastEdge past_edge(const physics::MeshCollider& ground, const glm::vec3& p0, const glm::vec3& up0,
                   float reach, float rest) {
  const auto nearest = ground.closest_point(p0, reach);
  if (!nearest || nearest->distance <= kEdgeMinDistance) return {};
  const glm::vec3 offset = p0 - nearest->point;
  if (glm::dot(offset, nearest->normal) <= 0.0f) return {};
  const glm::vec3 away = offset / nearest->distance;
  if (solid_behind(ground, *nearest, away, rest)) {
    return {kEdgeTurnWeight * offset / nearest->distance, glm::vec3(0.0f)};
  }
  return {glm::vec3(0.0f), core::normalize_or(project_on_plane(away, up0), glm::vec3(0.0f))};
}

}  // namespace

std::optional<Foothold> find_foothold(const physics::MeshCollider& ground,
                                      const SpiderConfig& config, int leg,
                                      const glm::vec3& body_position,
                                      const glm::quat& body_orientation,
                                      const glm::vec3* predicted_home) {
  const LegLayout& layout = config.legs[static_cast<std::size_t>(leg)];
  const StepSettings& st = config.step;
  const glm::vec3 up = body_orientation * glm::vec3(0, 1, 0);
  const glm::vec3 forward = body_orientation * glm::vec3(0, 0, 1);
  const glm::vec3 hip = body_position + body_orientation * layout.hip_local;
  const glm::vec3 home = body_position + body_orientation * layout.home_local;
  const glm::vec3 outward_raw = project_on_plane(home - body_position, up);
  const glm::vec3 outward = core::normalize_or(outward_raw, forward);
  const float reach = st.overreach_fraction * layout.reach();
  const float down_length = st.cast_up + st.cast_down;

  struct Cast {
    Ray ray;
    FootholdCast kind;
  };
  std::array<Cast, 7> casts{};
  std::size_t count = 0;
  if (predicted_home != nullptr) {
    casts[count++] = {make_ray(*predicted_home + up * st.cast_up, -up, down_length),
                      FootholdCast::kPredicted};
  }
  casts[count++] = {make_ray(home + up * st.cast_up, -up, down_length), FootholdCast::kDown};
  // Forward in a fan tilting up: level finds a wall ahead, steeper rays the wall once the body is
  // close to it, where a level hit would be too near the hip for the leg to fold.
  for (const float elevation : {0.0f, 0.6f, 1.2f}) {
    const glm::vec3 d = forward * std::cos(elevation) + up * std::sin(elevation);
    casts[count++] = {make_ray(hip, d, reach), FootholdCast::kForward};
  }
  casts[count++] = {make_ray(hip, glm::normalize(outward - up), reach), FootholdCast::kOutwardDown};
  casts[count++] = {make_ray(home - up * config.rest_height, -outward, glm::length(outward_raw)),
                    FootholdCast::kInward};
  // The first front-face hit the leg can reach, not folded nearer the hip than it can bend.
  const float folded = kMinReachFraction * layout.reach();
  const auto reaches = [&](const glm::vec3& point) {
    const Stretch stretch = leg_stretch(layout, hip, up, point);
    return stretch.fraction <= st.overreach_fraction && stretch.from_hip >= folded;
  };
  const auto foothold_from = [&](const Ray& ray, FootholdCast kind) -> std::optional<Foothold> {
    const auto hit = front_hit(ground, ray);
    if (!hit || !reaches(hit->point) || under_a_solid(ground, *hit, hip)) return std::nullopt;
    // A cast down from above a home point beyond a thin wall the body stands at finds ground the
    // leg could only reach through the wall: the hip must see where such a cast began.
    const bool from_above = kind == FootholdCast::kPredicted || kind == FootholdCast::kDown;
    if (from_above && !in_sight(ground, hip, ray.origin)) return std::nullopt;
    return Foothold{hit->point, hit->normal, kind};
  };
  for (std::size_t i = 0; i < count; ++i) {
    if (const auto hold = foothold_from(casts[i].ray, casts[i].kind)) return hold;
  }
  // Last, a surface beside the hip nearer than the leg folds (the wall of a corridor narrower than
  // the legs' span): the leg stems against it, tilted up from the hip so that it meets the surface
  // halfway between folded and full reach.
  if (const auto side = front_hit(ground, make_ray(hip, outward, folded))) {
    const float preferred = 0.5f * (folded + reach);
    const float rise = std::sqrt(preferred * preferred - side->distance * side->distance);
    if (const auto hold =
            foothold_from(make_ray(hip, (outward * side->distance + up * rise) / preferred, reach),
                          FootholdCast::kStem)) {
      return hold;
    }
  }
  // Last of all, the surface point nearest the home point, in front of its face, within reach and
  // in the hip's sight: a leg whose casts all miss (its foot held at full stretch on a pillar's
  // face as the body steps off beside it) can still step, where it held the body for good.
  const auto nearest = ground.closest_point(home, reach);
  if (!nearest || glm::dot(home - nearest->point, nearest->normal) < 0.0f) return std::nullopt;
  if (!reaches(nearest->point)) return std::nullopt;
  if (!in_sight(ground, hip, nearest->point + nearest->normal * kSightLift)) return std::nullopt;
  return Foothold{nearest->point, nearest->normal, FootholdCast::kNearest};
}

void climb_reset(ClimbState& state, const SpiderConfig& config, const glm::vec3& position,
                 float yaw) {
  state.target = position;
  state.forward = forward_from_yaw(yaw);
  state.follow = Vec3Dynamics(config.position_dynamics, position);
  state.centre = Vec3Dynamics(config.height_dynamics, position);
  state.surface_normal = glm::vec3(0, 1, 0);
  state.active = config.climbing;
  state.detachments = 0;
  state.detached = false;
}

void climb_control(ClimbState& state, const SpiderConfig& config, const SpiderInput& input,
                   const SpiderController& controller, const SpiderBody& body, float dt) {
  if (!std::isfinite(dt) || dt <= 0.0f) return;
  if (controller.target_revision() != state.taken_target_revision) {
    state.taken_target_revision = controller.target_revision();
    state.target = controller.target_position();
    state.forward = forward_from_yaw(controller.target_yaw());
  }
  const glm::vec3 up = body.up();
  const glm::quat q = body.orientation();
  glm::vec3 forward = project_on_plane(state.forward, up);
  if (glm::dot(forward, forward) < 1e-8f) forward = q * glm::vec3(0, 0, 1);
  forward = core::normalize_or(forward, q * glm::vec3(0, 0, 1));
  // Turning clockwise seen from above the surface is a negative rotation about up.
  const float turn = -axis(input.turn) * config.turn_speed * dt;
  forward = core::quat_from_rotation_vector(up * turn) * forward;
  const glm::vec3 right = glm::cross(forward, up);
  glm::vec2 move(axis(input.forward), axis(input.strafe));
  const float len = glm::length(move);
  if (len > 1.0f) move /= len;
  // Round a corner the body slows while its up turns to the new surface, so that it keeps facing
  // the surface under it: full speed within kTurnSlowStart of the aim, down to kMinCornerSpeed.
  const float misalign = std::acos(std::clamp(glm::dot(up, state.surface_normal), -1.0f, 1.0f));
  const float corner =
      std::clamp(1.0f - (misalign - kTurnSlowStart) / kTurnSlowRange, kMinCornerSpeed, 1.0f);
  const float speed = (input.run ? config.run_speed : config.walk_speed) * corner;
  state.target += (forward * move.x + right * move.y) * (speed * dt);
  // Level with the body over the surface: a target that ran into a wall or off an edge comes back
  // to the body's plane, which the feet then carry round the corner.
  state.target -= up * glm::dot(state.target - body.position(), up);
  // A body held back (by its reach or by geometry) does not let the target run away from it.
  const glm::vec3 lead = state.target - body.position();
  const float max_lead = 2.0f * config.step.threshold;
  if (glm::length(lead) > max_lead)
    state.target = body.position() + lead * (max_lead / glm::length(lead));
  state.forward = forward;
  state.follow.update(dt, state.target);
}

void climb_body(ClimbState& state, const SpiderConfig& config, const physics::MeshCollider& ground,
                std::span<const LegFix> legs, SpiderBody& body, float dt) {
  if (!std::isfinite(dt) || dt <= 0.0f) return;
  const glm::vec3 up0 = body.up();
  const glm::vec3 p0 = body.position();
  const float rest = config.rest_height;
  std::array<glm::vec3, kMaxLegs> support{};
  glm::vec3 normal_sum(0.0f);
  for (int i = 0; i < config.leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // A swinging foot counts where it is: the plane turns as the foot travels to another surface,
    // not at lift-off, which the rotation dynamics could not follow round a corner.
    support[k] = legs[k].foot;
    normal_sum += bearing_normal(legs[k]);
  }
  const SurfacePlane plane = fit_surface_plane(
      std::span<const glm::vec3>(support.data(), static_cast<std::size_t>(config.leg_count)), up0);
  const float probe_reach = rest * (state.detached ? kRecoveryReach : 3.0f);
  const auto probe = front_hit(ground, make_ray(p0, -up0, probe_reach));
  PastEdge edge;

  glm::vec3 n = core::normalize_or(normal_sum, up0);
  glm::vec3 base = p0 - up0 * rest;
  if (feet_stem_across(config, legs)) {
    // Feet on both walls of a corridor: their plane says nothing of the body's surface, the feet
    // on that surface do, and the probe finds it.
    n = core::normalize_or(own_surface_normal_sum(config, legs, up0), up0);
    if (probe) base = probe->point;
  } else if (plane.valid) {
    n = plane.normal;
    base = plane.point;
  }
  if (state.detached && probe) {
    // Recovery: the surface along down is the one to reach for.
    n = probe->normal;
    base = probe->point;
  } else if (probe) {
    n = core::normalize_or(n + kProbeWeight * probe->normal, n);
  } else if (!state.detached) {
    edge = past_edge(ground, p0, up0, probe_reach, rest);
    n = core::normalize_or(n + edge.turn, n);
  }
  // A surface ahead (a wall, a pillar) turns the body towards itself before the body reaches it,
  // the nearer the more, so that the legs' casts along down begin to find it.
  const glm::vec3 ahead = core::normalize_or(
      project_on_plane(body.orientation() * glm::vec3(0, 0, 1), up0), glm::vec3(0.0f));
  const float ahead_reach = kAheadReach * (rest + config.body_radius);
  if (const auto wall = front_hit(ground, make_ray(p0, ahead, ahead_reach))) {
    if (glm::dot(wall->normal, n) < 0.9f) {
      n = core::normalize_or(n + (1.0f - wall->distance / ahead_reach) * wall->normal, n);
    }
  }
  state.surface_normal = n;
  const glm::quat aim_orientation =
      surface_orientation(n, state.forward, body.orientation() * glm::vec3(0, 0, 1));

  // The followed point brought onto the support plane; over a convex edge the feet's plane cuts
  // through the solid, so the surface found along -n there wins when it is higher.
  const glm::vec3 followed = state.follow.value();
  const glm::vec3 on_plane = followed - n * glm::dot(followed - base, n);
  float height = 0.0f;
  if (const auto under = front_hit(ground, make_ray(on_plane + n * rest, -n, 2.0f * rest))) {
    height = std::max(0.0f, glm::dot(under->point - on_plane, n));
  }
  const glm::vec3 aim_position = on_plane + n * (height + rest);
  glm::vec3 p = state.centre.update(dt, aim_position);

  // The body is a ball: it keeps its radius from every surface, which a centre that only stops
  // short of surfaces along its way does not (it cut a box's edge by 7 cm and slid into a wall
  // it passed flush).
  const glm::vec3 clear =
      keep_clear_of_surfaces(ground, p, std::min(config.body_radius, kClearanceOfRest * rest));
  if (clear != p) {
    p = clear;
    state.centre.reset(p);
  }
  // Never through geometry: the centre stops short of any surface on its way.
  const glm::vec3 move = p - p0;
  const float distance = glm::length(move);
  const float margin = kBodyMargin * config.body_radius;
  if (distance > 0.0f) {
    if (const auto hit = ground.closest_hit(make_ray(p0, move, distance + margin))) {
      p = p0 + move * (std::max(0.0f, hit->distance - margin) / distance);
      state.centre.reset(p);
    }
  }
  // Past an open sheet's border the body goes no farther out: nothing there bears its feet.
  if (const float out = glm::dot(p - p0, edge.outward); out > 0.0f) {
    p -= edge.outward * out;
    state.centre.reset(p);
  }
  // Planted feet stay within reach: the body goes no farther than they allow.
  const glm::quat q0 = body.orientation();
  body.update_surface(dt, p0, aim_orientation);
  const glm::vec3 reachable =
      keep_planted_feet_in_reach(config, legs, q0, body.orientation(), p0, p);
  if (reachable != p) {
    p = reachable;
    state.centre.reset(p);
  }
  body.place(p);
}

void climb_legs(ClimbState& state, const CreatureDefinition& definition,
                const physics::MeshCollider& ground, const SpiderBody& body,
                std::array<LegFix, kMaxLegs>& legs, GaitState& gait, float dt) {
  if (!std::isfinite(dt) || dt <= 0.0f) return;
  const SpiderConfig& c = definition.config;
  const StepSettings& st = c.step;
  const GaitRestPolicy rest = GaitRestPolicy::from(c.gait);
  const auto n = static_cast<std::size_t>(c.leg_count);
  const glm::vec3 position = body.position();
  const glm::quat orientation = body.orientation();
  const glm::vec3 up = body.up();
  const glm::vec3 velocity = state.centre.velocity();
  const float speed = glm::length(project_on_plane(velocity, up));
  const float angular_speed = glm::length(body.angular_velocity());

  // Footholds and urgencies of planted legs, then the gait's choice of who lifts.
  std::array<float, kMaxLegs> urgency{};
  std::array<bool, kMaxLegs> airborne{};
  std::array<bool, kMaxLegs> lift{};
  for (std::size_t i = 0; i < n; ++i) {
    LegFix& leg = legs[i];
    const LegLayout& layout = c.legs[i];
    airborne[i] = leg.airborne();
    leg.urgency = 0.0f;
    if (leg.airborne()) continue;
    const auto hold = find_foothold(ground, c, static_cast<int>(i), position, orientation);
    leg.ground_found = hold.has_value();
    const Stretch stretch =
        leg_stretch(layout, body.to_world(layout.hip_local), up, leg.planted_at);
    const float folded = (kMinReachFraction + 0.1f) * layout.reach() - stretch.from_hip;
    if (!hold) {
      // A leg folded against its hip with nowhere to step would hold the body for good (a foot
      // at a box's corner, its home point inside the box): it lifts anyway, and lands where a
      // foothold is found by then, or back where it was.
      if (folded > 0.0f) {
        leg.ground_target = leg.planted_at;
        leg.target_normal = leg.planted_normal;
        leg.urgency = urgency[i] = folded;
      }
      continue;
    }
    leg.ground_target = hold->point;
    leg.target_normal = hold->normal;
    const float off_target = glm::length(leg.planted_at - leg.ground_target);
    float u = off_target - st.threshold;
    u = std::max(u, (stretch.fraction - st.overreach_fraction) * layout.reach());
    u = std::max(u, folded);
    u = std::max(u, rest.rest_urgency(speed, angular_speed, off_target));
    leg.urgency = u;
    urgency[i] = u;
  }
  select_lifts(definition.gait, c.gait, st.threshold, legs, n, gait, urgency, airborne, lift);

  // Landing: every swinging foot re-aims at its foothold from where its home point will be.
  const float duration = swing_duration_for_speed(st, speed);
  const BodyMotion motion{position, velocity, body.angular_velocity()};
  const glm::vec3 lead = landing_lead(project_on_plane(state.follow.velocity(), up),
                                      st.lead_seconds, st.lead_max_fraction * st.threshold);
  int planted = 0;
  bool landing_found = false;
  for (std::size_t i = 0; i < n; ++i) {
    LegFix& leg = legs[i];
    if (lift[i]) {
      leg.phase = LegPhase::kSwinging;
      leg.swing_time = 0.0f;
      leg.swing_duration = duration;
      leg.arc.start = leg.foot;
      leg.arc.end = leg.ground_target;
      leg.arc.lift_height = st.height;
    }
    if (!leg.airborne()) {
      ++planted;
      continue;
    }
    const float remaining = std::max(0.0f, leg.swing_duration - leg.swing_time);
    const glm::vec3 predicted =
        predict_body_point(body.to_world(c.legs[i].home_local), motion, remaining) + lead;
    if (const auto hold =
            find_foothold(ground, c, static_cast<int>(i), position, orientation, &predicted)) {
      leg.arc.end = hold->point;
      leg.target_normal = hold->normal;
      landing_found = true;
    } else if (leg.ground_found && in_reach(c.legs[i], body, leg.ground_target)) {
      leg.arc.end = leg.ground_target;
      landing_found = true;
    }
  }
  state.detached = planted < 2 && !landing_found;
  if (state.detached) ++state.detachments;

  // Swings advance, touch down, and stay outside the surface.
  for (std::size_t i = 0; i < n; ++i) {
    LegFix& leg = legs[i];
    if (!leg.airborne()) continue;
    leg.swing_time += dt;
    // A foot touches down only where its leg reaches (the body may have moved or turned since the
    // foothold was found); it waits over the spot for up to one more swing before landing anyway.
    const bool reachable = in_reach(c.legs[i], body, leg.arc.end);
    if (leg.swing_time >= leg.swing_duration &&
        (reachable || leg.swing_time >= 2.0f * leg.swing_duration)) {
      leg.phase = LegPhase::kPlanted;
      leg.foot = leg.planted_at = leg.arc.end;
      leg.planted_normal = leg.target_normal;
      leg.swing_time = 0.0f;
      ++leg.step_count;
      continue;
    }
    const glm::vec3 lift = swing_lift(leg, position);
    const glm::vec3 from = leg.foot;
    leg.foot = climb_arc_position(leg, lift, leg.swing_time / leg.swing_duration);
    if (const auto hit =
            front_hit(ground, make_ray(leg.foot + lift * st.cast_up, -lift, st.cast_up))) {
      leg.foot = hit->point;
    }
    // Nor through it: a foot whose way since the last step enters a surface (a chord through a
    // box's corner, the arc under a slab) stops just off it until the arc comes out.
    const glm::vec3 way = leg.foot - from;
    if (const float length = glm::length(way); length > 0.0f) {
      if (const auto hit = front_hit(ground, make_ray(from, way / length, length))) {
        leg.foot = hit->point + hit->normal * kSightLift;
      }
    }
  }
}

}  // namespace skitter::anim
