#pragma once
/// @file
/// The components of a walking creature. Each is plain data that one system writes; whatever is the
/// same for every creature of a kind lives in the shared CreatureDefinition behind CreatureRef.
///
///   CreatureRef       the definition (config, gait topology, rig binding), shared by handle
///   CreatureControl   steering input, the invisible target and the planar dynamics (control)
///   SpiderBody        height and tilt dynamics over the support plane of the feet (body)
///   CreatureLegs      every leg's LegFix state and the gait's turn-taking state (legs)
///   CreaturePose      body transform and every joint of every leg chain (ik)

#include <array>
#include <cstdint>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/creature.hpp"
#include "skitter/anim/gait.hpp"
#include "skitter/anim/leg_chain.hpp"
#include "skitter/anim/leg_fix.hpp"
#include "skitter/anim/spider_body.hpp"
#include "skitter/anim/spider_controller.hpp"
#include "skitter/anim/surface_locomotion.hpp"

namespace skitter::anim {

/// The creature's kind: never null in a spawned creature.
struct CreatureRef {
  CreatureHandle definition;
};

/// Steering and the target the body follows.
struct CreatureControl {
  SpiderInput input{};  ///< applied on every step until changed (the game's WASD)
  SpiderController controller;
  ClimbState climb{};  ///< used by climbing creatures only (SpiderConfig::climbing)
};

/// Every leg's foothold state and the gait's state; legs beyond the definition's leg_count are
/// unused.
struct CreatureLegs {
  std::array<LegFix, kMaxLegs> legs{};
  GaitState gait{};
};

/// Everything a renderer needs to draw a creature: body transform and every leg's joints.
struct CreaturePose {
  glm::vec3 body_position{0.0f};
  glm::quat body_orientation{1, 0, 0, 0};
  int leg_count = 0;
  std::array<LegChainPose, kMaxLegs> legs{};
  /// Whether the last ik step solved each leg. A leg whose IK run failed (a non-finite foot target
  /// or body transform) keeps its previous joints and reads false here.
  std::array<bool, kMaxLegs> solved{};
  /// Leg solves that failed since the creature was spawned; 0 in a healthy walk.
  /// Not part of the state hash: it only reports, it changes no state.
  std::uint32_t ik_failures = 0;
};

}  // namespace skitter::anim
