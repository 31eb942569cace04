#pragma once
/// @file
/// The path a foot takes through the air. The foot lifts first and lands last: horizontal travel
/// follows a smoothstep of the phase, delayed a little at both ends, while the height follows the
/// straight line between take-off and landing plus a sine bump over the higher end, so a foot
/// climbing a step clears its edge.

#include <glm/vec3.hpp>

namespace skitter::anim {

/// A foot's path through the air from take-off to landing.
struct StepArc {
  glm::vec3 start{0.0f};     ///< take-off point
  glm::vec3 end{0.0f};       ///< landing point
  float lift_height = 0.1f;  ///< clearance above the higher of start and end at mid-swing

  /// Foot position at phase in [0, 1] (clamped; NaN counts as 0). position(0) == start and
  /// position(1) == end exactly.
  glm::vec3 position(float phase) const;
};

/// Horizontal progress along the arc at a phase in [0, 1]: 0 until kLiftPhase, 1 after
/// 1 - kLiftPhase, a smoothstep between.
float step_arc_horizontal_progress(float phase);
inline constexpr float kStepArcLiftPhase = 0.12f;

}  // namespace skitter::anim
