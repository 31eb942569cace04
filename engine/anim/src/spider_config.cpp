#include "skitter/anim/spider_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "skitter/core/math.hpp"

namespace skitter::anim {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("skitter::anim::SpiderConfig: " + what);
}

bool positive(float v) {
  return std::isfinite(v) && v > 0.0f;
}

// Leg angles from the forward axis, front pair first; mirrored for the right side.
std::array<float, kMaxLegs / 2> leg_angles_degrees(int pairs) {
  switch (pairs) {
    case 2:
      return {45.0f, 135.0f, 0.0f, 0.0f};
    case 3:
      return {40.0f, 90.0f, 140.0f, 0.0f};
    default:
      return {35.0f, 72.0f, 108.0f, 145.0f};
  }
}

}  // namespace

void SpiderConfig::validate() const {
  require(leg_count >= 4 && leg_count <= kMaxLegs && leg_count % 2 == 0,
          "leg_count must be 4, 6 or 8 (got " + std::to_string(leg_count) + ")");
  require(positive(body_radius), "body_radius must be finite and > 0");
  require(positive(rest_height), "rest_height must be finite and > 0");
  require(positive(walk_speed) && positive(run_speed), "walk_speed and run_speed must be > 0");
  require(std::isfinite(turn_speed) && turn_speed >= 0.0f, "turn_speed must be finite and >= 0");
  const StepSettings& s = step;
  require(positive(s.threshold), "step.threshold must be finite and > 0");
  require(std::isfinite(s.height) && s.height >= 0.0f, "step.height must be finite and >= 0");
  require(positive(s.duration) && positive(s.min_duration) && s.min_duration <= s.duration,
          "step.duration and step.min_duration must be > 0 with min_duration <= duration");
  require(positive(s.speed_for_half_duration), "step.speed_for_half_duration must be > 0");
  require(std::isfinite(s.lead_seconds) && s.lead_seconds >= 0.0f,
          "step.lead_seconds must be >= 0");
  require(std::isfinite(s.lead_max_fraction) && s.lead_max_fraction >= 0.0f,
          "step.lead_max_fraction must be >= 0");
  require(positive(s.rest_tolerance) && s.rest_tolerance < s.threshold,
          "step.rest_tolerance must be > 0 and below step.threshold");
  require(std::isfinite(s.group_join_fraction) && s.group_join_fraction >= 0.0f,
          "step.group_join_fraction must be finite and >= 0");
  require(std::isfinite(s.rest_speed) && s.rest_speed >= 0.0f, "step.rest_speed must be >= 0");
  require(s.overreach_fraction > 0.5f && s.overreach_fraction <= 1.0f,
          "step.overreach_fraction must be in (0.5, 1]");
  require(positive(s.cast_up) && positive(s.cast_down),
          "step.cast_up and step.cast_down must be > 0");
  position_dynamics.validate();
  height_dynamics.validate();
  orientation_dynamics.validate();
  for (int i = 0; i < leg_count; ++i) {
    const LegLayout& leg = legs[static_cast<std::size_t>(i)];
    const std::string name = "legs[" + std::to_string(i) + "]";
    require(core::is_finite(leg.hip_local) && core::is_finite(leg.home_local),
            name + " hip_local and home_local must be finite");
    require(positive(leg.coxa_length) && positive(leg.femur_length) && positive(leg.tibia_length),
            name + " segment lengths must be finite and > 0");
    const float hip_to_home = glm::length(leg.home_local - leg.hip_local);
    require(hip_to_home < leg.reach() * s.overreach_fraction,
            name + " home point is out of the leg's reach");
  }
}

SpiderConfig default_spider_config(int leg_count) {
  SpiderConfig config;
  config.leg_count = leg_count;
  if (leg_count < 4 || leg_count > kMaxLegs || leg_count % 2 != 0) {
    config.validate();  // throws with the message naming leg_count
  }
  const int pairs = leg_count / 2;
  const auto angles = leg_angles_degrees(pairs);
  const float home_radius = 0.50f;  // feet about 1 m apart across the body
  for (int p = 0; p < pairs; ++p) {
    const float a = angles[static_cast<std::size_t>(p)] * core::kPi / 180.0f;
    for (int side = 0; side < 2; ++side) {
      const float sx = side == 0 ? 1.0f : -1.0f;  // +X is the spider's left
      const glm::vec3 outward(sx * std::sin(a), 0.0f, std::cos(a));
      LegLayout& leg = config.legs[static_cast<std::size_t>(2 * p + side)];
      leg.hip_local = outward * config.body_radius;
      leg.home_local = outward * home_radius - glm::vec3(0.0f, config.rest_height, 0.0f);
    }
  }
  config.validate();
  return config;
}

}  // namespace skitter::anim
