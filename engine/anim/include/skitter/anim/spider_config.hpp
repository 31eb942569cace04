#pragma once
/// @file
/// Everything that shapes one creature: body size, the legs' layout and bone lengths, how legs
/// step, how the gait coordinates them, and the three dynamics (planar position, height,
/// orientation) that make the body lag, overshoot and settle. Defaults describe a spider about 1 m
/// across that walks at 0.8 m/s. Creature files (creature_file.hpp) hold the same fields.

#include <array>
#include <cstddef>
#include <span>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/dynamics_params.hpp"
#include "skitter/anim/error.hpp"

namespace skitter::anim {

inline constexpr int kMinLegs = 2;
inline constexpr int kMaxLegs = 16;
inline constexpr int kMinLegBones = 2;
inline constexpr int kMaxLegBones = 5;

/// Body frame: +Y up, +Z forward, +X to the creature's left (right-handed, glTF's convention).
/// Legs may be laid out in any order and any arrangement around the body: the gait takes each
/// leg's neighbours from the angular order of the hips (gait.hpp). The built-in spiders list them
/// in left/right pairs from front to back (leg i is pair i / 2, side i % 2, 0 left).
///
/// A leg is a chain of bone_count bones from the hip to the foot tip. With `coxa` (3 or more
/// bones) the first bone only turns about the body's up axis to face the foot, as a spider's coxa
/// does; the bones after it are solved by analytic two-bone IK when there are two of them and by
/// FABRIK when there are more (leg_chain.hpp).
struct LegLayout {
  glm::vec3 hip_local{0.0f};   ///< where the leg joins the body, body space, metres
  glm::vec3 home_local{0.0f};  ///< the rest foothold, body space (y is the ground at rest height)
  int bone_count = 3;          ///< in [kMinLegBones, kMaxLegBones]
  /// Hip to tip, metres; only the first bone_count are used. Default: coxa, femur, tibia.
  std::array<float, kMaxLegBones> bone_lengths{0.08f, 0.30f, 0.38f, 0.0f, 0.0f};
  /// Body-space direction the knees bend towards; zero means up and outward (a spider's arch).
  glm::vec3 knee_direction{0.0f};
  bool coxa = true;  ///< the first bone is a coxa (ignored with 2 bones)
  /// How far above the foothold, along the body's up, the chain's tip is held, metres. 0 for a
  /// leg whose tip touches the ground; a rig whose leaf joint is a wrist or an ankle above the paw
  /// it carries (exporters drop bone tails) holds the joint that high, so the paw stands on the
  /// ground instead of sinking into it.
  float tip_clearance = 0.0f;

  std::span<const float> bones() const {
    return {bone_lengths.data(), static_cast<std::size_t>(bone_count)};
  }
  bool has_coxa() const { return coxa && bone_count >= 3; }
  bool operator==(const LegLayout&) const = default;
  /// Where the held tip is from the foothold: tip_clearance along the body's up.
  glm::vec3 tip_offset(const glm::quat& body_orientation) const {
    return body_orientation * glm::vec3(0.0f, tip_clearance, 0.0f);
  }
  float reach() const {
    float sum = 0.0f;
    for (const float length : bones()) sum += length;
    return sum;
  }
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
  /// A planted foot also steps when the leg is stretched beyond this fraction of its reach.
  float overreach_fraction = 0.96f;
  /// Ray casts for footholds start this far above the home point and reach this far below it.
  float cast_up = 0.6f;
  float cast_down = 0.9f;
};

/// How the gait coordinates the legs (the rules themselves are in gait.hpp).
struct GaitSettings {
  /// At most this share of the legs is in the air at once, in (0, 0.5]; at least one leg may lift.
  float max_airborne_fraction = 0.5f;
  /// When a leg lifts, planted legs of its group join it once they are this fraction of the step
  /// threshold off their targets, so a group swings together.
  float group_join_fraction = 0.4f;
  /// When the body is still, a foot farther than this (m) from its home point takes a rest step.
  float rest_tolerance = 0.03f;
  float rest_speed = 0.05f;          ///< m/s under which the body counts as stopped...
  float rest_angular_speed = 0.10f;  ///< ...and rad/s under which it counts as not turning
};

/// Everything that shapes one creature; default_spider_config() gives a working one.
struct SpiderConfig {
  int leg_count = 4;  ///< in [kMinLegs, kMaxLegs]
  std::array<LegLayout, kMaxLegs> legs{};
  float body_radius = 0.22f;
  float rest_height = 0.26f;  ///< body centre above the plane of the feet, along its normal

  /// The thesis's neutral set for the body following the target.
  DynamicsParams position_dynamics{0.5f, 0.5f, 1.0f};
  DynamicsParams height_dynamics{2.0f, 0.9f, 0.0f};
  DynamicsParams orientation_dynamics{1.2f, 0.8f, 0.0f};

  StepSettings step{};
  GaitSettings gait{};

  float walk_speed = 0.8f;  ///< m/s of the target under full input
  float run_speed = 1.6f;   ///< with the run modifier (Shift in the game)
  float turn_speed = 1.6f;  ///< rad/s of the target's yaw under full input

  /// Walks on any surface (walls, ceilings): the body's up follows the feet's support plane with
  /// no tilt limit, leg probes are cast in the body frame and steering is relative to the
  /// surface (surface_locomotion.hpp). False: ground-only walking, tilt limited.
  bool climbing = false;

  /// Throws ConfigError for the first field that is out of range, naming it by its creature-file
  /// key path (creature_file.hpp), e.g. "/legs/3/bones/1/length".
  void validate() const;
};

/// An invalid SpiderConfig: which field (as a creature-file key path) and why.
class ConfigError : public Error {
 public:
  ConfigError(std::string key_path, std::string reason);
  const std::string& key_path() const { return key_path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string key_path_;
  std::string reason_;
};

/// The built-in spider with 4, 6 or 8 legs in left/right pairs (throws anim::Error for
/// other counts).
SpiderConfig default_spider_config(int leg_count = 4);

}  // namespace skitter::anim
