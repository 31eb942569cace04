#pragma once
/// @file
/// One leg's foothold logic, the thesis's LegFix: a home point fixed to the body is projected onto
/// the ground by a ray cast; the foot stays planted in world space until that ground target is
/// farther than the step threshold (or the leg is over-stretched, or the body has stopped with the
/// foot off home), then, when the gait allows it, it swings along a StepArc to a landing point
/// predicted from the body's motion. The Spider drives these; the struct only holds the state.

#include <cstdint>

#include <glm/vec3.hpp>

#include "skitter/anim/step_arc.hpp"

namespace skitter::anim {

enum class LegPhase : std::uint8_t { kPlanted, kSwinging };

/// One leg's foothold state (the thesis's LegFix); the Spider drives it.
struct LegFix {
  LegPhase phase = LegPhase::kPlanted;
  glm::vec3 foot{0.0f};           ///< the foot target IK reaches for this step (world)
  glm::vec3 planted_at{0.0f};     ///< the last touchdown point (world)
  glm::vec3 ground_target{0.0f};  ///< the ground under the home point, from the latest ray cast
  bool ground_found = false;      ///< false while the ray under the home point hits nothing
  StepArc arc{};                  ///< the current or last swing
  float swing_time = 0.0f;        ///< seconds into the current swing
  float swing_duration = 0.0f;
  float urgency = 0.0f;          ///< metres beyond what the leg tolerates; > 0 wants a step
  std::uint32_t step_count = 0;  ///< completed steps
  /// Climbing creatures only: the surface normals at planted_at and at ground_target / arc.end
  /// (a swing between surfaces lifts along their mean).
  glm::vec3 planted_normal{0.0f, 1.0f, 0.0f};
  glm::vec3 target_normal{0.0f, 1.0f, 0.0f};

  bool airborne() const { return phase == LegPhase::kSwinging; }
  /// Progress through the current swing in [0, 1]; 0 while planted.
  float swing_phase() const {
    return airborne() && swing_duration > 0.0f ? swing_time / swing_duration : 0.0f;
  }
  /// Where the leg bears (or will bear) weight: the planted point, or the landing point mid-swing.
  const glm::vec3& support_point() const { return airborne() ? arc.end : planted_at; }
};

}  // namespace skitter::anim
