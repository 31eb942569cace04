#pragma once
// Internal to skitter::anim: the gait's choice of which legs lift this step, shared by the ground
// walk (locomotion_systems.cpp) and the climbing walk (surface_locomotion.cpp).

#include <array>
#include <cstddef>

#include "skitter/anim/gait.hpp"
#include "skitter/anim/leg_fix.hpp"
#include "skitter/anim/spider_config.hpp"

namespace skitter::anim {

// select_steps() for the urgencies, then group mates already well off their targets
// (group_join_fraction * step_threshold) lift with a leg of their group. Writes lift[0..n).
void select_lifts(const GaitTopology& topology, const GaitSettings& gait, float step_threshold,
                  const std::array<LegFix, kMaxLegs>& legs, std::size_t n, GaitState& state,
                  const std::array<float, kMaxLegs>& urgency,
                  const std::array<bool, kMaxLegs>& airborne, std::array<bool, kMaxLegs>& lift);

// Swing time at a body speed (StepSettings::duration shortened with speed, never below
// min_duration).
float swing_duration_for_speed(const StepSettings& s, float speed);

}  // namespace skitter::anim
