#pragma once
/// @file
/// Locomotion relative to the surface, for creatures with SpiderConfig::climbing: walls, ceilings,
/// overhangs and pillars. The ground walk (locomotion_systems.cpp) assumes world up; here every
/// direction is the body's:
///
///   control  input moves the target in the body's surface plane (forward stays forward across an
///            edge; the body slows while its up turns round a corner); the followed point chases
///            it through the position dynamics
///   body     up aims at the normal of the support plane of the feet (a total least squares fit;
///            swinging feet count where they are), helped by a probe along body down and by one
///            along body forward that turns the body towards a wall ahead; no tilt limit. Feet
///            that stem across the body (on a corridor's facing walls) have no such plane: up
///            then aims at the mean normal of the feet on the body's own surface. Past an edge
///            with nothing along down (over a thin wall's top) up also turns away from the
///            nearest surface point, so that the body rolls over the edge. The
///            centre sits rest_height over that plane, or over the surface found along its normal
///            where that is higher (a convex edge), never moves through geometry, and goes no
///            farther than its planted feet reach
///   legs     per leg, ordered casts in the body frame; the first front-face hit within reach wins
///            (find_foothold). Swings lift along the mean of the take-off and landing normals and
///            stay outside the surface. A step with fewer than two planted feet in which no
///            swinging leg finds a surface is a detachment; the body then reaches along its down
///            for the nearest surface
///
/// The casts are single rays (not batched), each from this creature's state alone, so results do
/// not depend on threads. Nothing allocates.

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/creature.hpp"
#include "skitter/anim/gait.hpp"
#include "skitter/anim/leg_fix.hpp"
#include "skitter/anim/second_order_dynamics.hpp"
#include "skitter/anim/spider_body.hpp"
#include "skitter/anim/spider_config.hpp"
#include "skitter/anim/spider_controller.hpp"
#include "skitter/physics/mesh_collider.hpp"

namespace skitter::anim {

struct SpiderInput;

/// The steering and body state of a climbing creature (CreatureControl::climb).
struct ClimbState {
  glm::vec3 target{
      0.0f};  ///< where the body centre is steered, kept level with it over the surface
  glm::vec3 forward{0.0f, 0.0f, 1.0f};                     ///< heading, in the body's surface plane
  Vec3Dynamics follow{DynamicsParams{}, glm::vec3(0.0f)};  ///< chases target (position dynamics)
  Vec3Dynamics centre{DynamicsParams{}, glm::vec3(0.0f)};  ///< the body centre (height dynamics)
  glm::vec3 surface_normal{0.0f, 1.0f, 0.0f};              ///< the body's last aim for up
  bool active = false;  ///< the creature climbs (set at spawn from SpiderConfig::climbing)
  std::uint32_t detachments = 0;  ///< steps counted as detached since spawn
  bool detached = false;          ///< the last step was one
  /// SpiderController::target_revision when the climber last took a placed target.
  std::uint32_t taken_target_revision = 0;
};

/// Which of the ordered casts found a foothold.
enum class FootholdCast : std::uint8_t {
  kPredicted,
  kDown,
  kForward,
  kOutwardDown,
  kInward,
  kStem,
  kNearest
};

struct Foothold {
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  FootholdCast cast = FootholdCast::kDown;
};

/// The ordered casts of one leg for a body at (position, orientation); the first front-face hit
/// the leg can reach wins: within overreach_fraction of the chain after the coxa (which only
/// turns about body up) and not nearer the hip than 0.35 of the leg's reach, where it cannot fold:
///   predicted  along body down from cast_up above predicted_home (when given);
///   down       along body down from cast_up above the home point, cast_up + cast_down long;
///   forward    from the hip along body forward, level, then tilted 0.6 and 1.2 rad towards body up
///              (a wall ahead, and the same wall once the body is close to it);
///   outward    from the hip, outward and down at 45 degrees (over a convex edge);
///   inward     from rest_height below the home point back towards the body (the far side of a
///              ledge);
///   stem       when a surface lies beside the hip (outward, level) nearer than the leg folds, as
///              a corridor's wall does: from the hip, outward and tilted up so that it meets that
///              surface halfway between folded and overreach_fraction of the chain;
///   nearest    last of all, no ray: the surface point nearest the home point, when the home point
///              is in front of its face, it is in reach and the hip sees it (a foot held at full
///              stretch on a pillar's face as the body steps off beside it, whose casts all miss).
/// A ray whose first hit is a back face started inside geometry and finds nothing; a predicted or
/// down cast whose start the hip cannot see (beyond a thin wall) finds nothing either.
std::optional<Foothold> find_foothold(const physics::MeshCollider& ground,
                                      const SpiderConfig& config, int leg,
                                      const glm::vec3& body_position,
                                      const glm::quat& body_orientation,
                                      const glm::vec3* predicted_home = nullptr);

/// Starts the climbing state at rest for a body at position facing yaw on level ground.
void climb_reset(ClimbState& state, const SpiderConfig& config, const glm::vec3& position,
                 float yaw);
/// Moves the target by the input over dt in the body's surface plane; the followed point chases it.
/// A target placed on the controller since the last step (SpiderController::set_target, a scripted
/// path) is taken first, with its heading: as seen on the body's surface, level with the body
/// over it and at most two step thresholds ahead, like one moved by input.
void climb_control(ClimbState& state, const SpiderConfig& config, const SpiderInput& input,
                   const SpiderController& controller, const SpiderBody& body, float dt);
/// Body up, height and position from the support points of the legs and the probe along down.
void climb_body(ClimbState& state, const SpiderConfig& config, const physics::MeshCollider& ground,
                std::span<const LegFix> legs, SpiderBody& body, float dt);
/// Footholds, gait, swings and touchdowns; counts detachments.
void climb_legs(ClimbState& state, const CreatureDefinition& definition,
                const physics::MeshCollider& ground, const SpiderBody& body,
                std::array<LegFix, kMaxLegs>& legs, GaitState& gait, float dt);

}  // namespace skitter::anim
