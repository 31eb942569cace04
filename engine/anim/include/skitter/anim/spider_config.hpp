#pragma once
/// @file
/// Everything that shapes one spider: body size, the legs' layout and segment lengths, how legs
/// step, and the three dynamics (planar position, height, orientation) that make the body lag,
/// overshoot and settle. Defaults describe a spider about 1 m across that walks at 0.8 m/s.

#include <array>
#include <cstddef>
#include <string>

#include <glm/vec3.hpp>

#include "skitter/anim/dynamics_params.hpp"

namespace skitter::anim {

inline constexpr int kMaxLegs = 8;

/// Body frame: +Y up, +Z forward, +X to the spider's left (right-handed, glTF's convention).
/// Legs come in left/right pairs from front to back: leg i is pair i / 2, side i % 2 (0 left, 1
/// right).
struct LegLayout {
  glm::vec3 hip_local{0.0f};   ///< where the leg joins the body, body space
  glm::vec3 home_local{0.0f};  ///< the rest foothold, body space (y is the ground at rest height)
  float coxa_length = 0.08f;   ///< hip yaw segment
  float femur_length = 0.30f;  ///< upper leg
  float tibia_length = 0.38f;  ///< lower leg
  float reach() const { return coxa_length + femur_length + tibia_length; }
};

/// How legs step: thresholds, swing height and timing, landing lead, foothold casts.
struct StepSettings {
  /// A planted foot steps when it is farther than this from its ground target (thesis: LegFix).
  float threshold = 0.22f;
  float height = 0.10f;    ///< extra lift at mid-swing, above the higher of take-off and landing
  float duration = 0.28f;  ///< swing time when standing still, seconds
  float min_duration = 0.14f;  ///< swing time never drops below this, however fast the body moves
  float speed_for_half_duration = 1.2f;  ///< body speed (m/s) at which the swing takes half as long
  /// How far ahead of the predicted home point the foot lands, in seconds of body velocity, capped
  /// at lead_max_fraction * threshold so a fast body cannot throw the foot out of reach.
  float lead_seconds = 0.25f;
  float lead_max_fraction = 0.6f;
  /// When the body is still, a foot farther than this from its home point takes a rest step.
  float rest_tolerance = 0.03f;
  float rest_speed = 0.05f;  ///< m/s under which the body counts as stopped
  /// When a leg lifts, planted legs of its diagonal group join it once they are this fraction of
  /// the threshold off their targets, so a group swings together.
  float group_join_fraction = 0.4f;
  /// A planted foot also steps when the leg is stretched beyond this fraction of its reach.
  float overreach_fraction = 0.96f;
  /// Ray casts for footholds start this far above the home point and reach this far below it.
  float cast_up = 0.6f;
  float cast_down = 0.9f;
};

/// Everything that shapes one spider; default_spider_config() gives a working one.
struct SpiderConfig {
  int leg_count = 4;
  std::array<LegLayout, kMaxLegs> legs{};
  float body_radius = 0.22f;
  float rest_height = 0.26f;  ///< body centre above the plane of the feet, along its normal

  /// The thesis's neutral set for the body following the target.
  DynamicsParams position_dynamics{0.5f, 0.5f, 1.0f};
  DynamicsParams height_dynamics{2.0f, 0.9f, 0.0f};
  DynamicsParams orientation_dynamics{1.2f, 0.8f, 0.0f};

  StepSettings step{};

  float walk_speed = 0.8f;  ///< m/s of the target under full input
  float run_speed = 1.6f;   ///< with the run modifier (Shift in the game)
  float turn_speed = 1.6f;  ///< rad/s of the target's yaw under full input

  /// Throws std::invalid_argument naming the first field that is out of range.
  void validate() const;
};

/// The default spider with 4, 6 or 8 legs (throws std::invalid_argument for other counts).
SpiderConfig default_spider_config(int leg_count = 4);

}  // namespace skitter::anim
