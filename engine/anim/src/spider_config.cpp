#include "skitter/anim/spider_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "skitter/anim/error.hpp"
#include "skitter/core/math.hpp"

namespace skitter::anim {

namespace {

std::string number_text(float v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Checks one field; `path` is its creature-file key path.
void require(bool ok, const std::string& path, const std::string& rule, float got) {
  if (!ok) throw ConfigError(path, rule + " (got " + number_text(got) + ")");
}
void require_positive(float v, const std::string& path) {
  require(std::isfinite(v) && v > 0.0f, path, "must be > 0", v);
}
void require_non_negative(float v, const std::string& path) {
  require(std::isfinite(v) && v >= 0.0f, path, "must be >= 0", v);
}
void require_finite(const glm::vec3& v, const std::string& path) {
  for (int i = 0; i < 3; ++i) {
    require(std::isfinite(v[i]), path + "/" + std::to_string(i), "must be finite", v[i]);
  }
}

void validate_dynamics(const DynamicsParams& d, const std::string& path) {
  require_positive(d.frequency_hz, path + "/frequency_hz");
  require_non_negative(d.damping, path + "/damping");
  require(std::isfinite(d.response), path + "/response", "must be finite", d.response);
}

void validate_leg(const LegLayout& leg, const std::string& path, float overreach_fraction) {
  require_finite(leg.hip_local, path + "/hip");
  require_finite(leg.home_local, path + "/home");
  require_finite(leg.knee_direction, path + "/knee");
  require(leg.bone_count >= kMinLegBones && leg.bone_count <= kMaxLegBones, path + "/bones",
          "must hold " + std::to_string(kMinLegBones) + " to " + std::to_string(kMaxLegBones) +
              " bones",
          static_cast<float>(leg.bone_count));
  for (int b = 0; b < leg.bone_count; ++b) {
    require_positive(leg.bone_lengths[static_cast<std::size_t>(b)],
                     path + "/bones/" + std::to_string(b) + "/length");
  }
  require(std::isfinite(leg.tip_clearance) && leg.tip_clearance >= 0.0f &&
              leg.tip_clearance < 0.5f * leg.reach(),
          path + "/tip_clearance", "must be >= 0 and under half the leg's reach",
          leg.tip_clearance);
  // The tip is held tip_clearance above the home point.
  const float hip_to_home =
      glm::length(leg.home_local + glm::vec3(0.0f, leg.tip_clearance, 0.0f) - leg.hip_local);
  require(hip_to_home < leg.reach() * overreach_fraction, path + "/home",
          "must be within " + number_text(overreach_fraction) + " of the leg's reach of " +
              number_text(leg.reach()) + " m from the hip; it is at",
          hip_to_home);
}

// Leg angles from the forward axis, front pair first; mirrored for the right side.
std::array<float, 4> leg_angles_degrees(int pairs) {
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

ConfigError::ConfigError(std::string key_path, std::string reason)
    : Error(key_path + ": " + reason), key_path_(std::move(key_path)), reason_(std::move(reason)) {}

void SpiderConfig::validate() const {
  require(leg_count >= kMinLegs && leg_count <= kMaxLegs, "/legs",
          "must hold " + std::to_string(kMinLegs) + " to " + std::to_string(kMaxLegs) + " legs",
          static_cast<float>(leg_count));
  require_positive(body_radius, "/body/radius");
  require_positive(rest_height, "/body/rest_height");
  require_positive(walk_speed, "/speeds/walk");
  require_positive(run_speed, "/speeds/run");
  require_non_negative(turn_speed, "/speeds/turn");
  const StepSettings& s = step;
  require_positive(s.threshold, "/step/threshold");
  require_non_negative(s.height, "/step/height");
  require_positive(s.duration, "/step/duration");
  require_positive(s.min_duration, "/step/min_duration");
  require(s.min_duration <= s.duration, "/step/min_duration", "must be <= /step/duration",
          s.min_duration);
  require_positive(s.speed_for_half_duration, "/step/speed_for_half_duration");
  require_non_negative(s.lead_seconds, "/step/lead_seconds");
  require_non_negative(s.lead_max_fraction, "/step/lead_max_fraction");
  require(s.overreach_fraction > 0.5f && s.overreach_fraction <= 1.0f, "/step/overreach_fraction",
          "must be in (0.5, 1]", s.overreach_fraction);
  require_positive(s.cast_up, "/step/cast_up");
  require_positive(s.cast_down, "/step/cast_down");
  const GaitSettings& g = gait;
  require(g.max_airborne_fraction > 0.0f && g.max_airborne_fraction <= 0.5f,
          "/gait/max_airborne_fraction", "must be in (0, 0.5]", g.max_airborne_fraction);
  require_non_negative(g.group_join_fraction, "/gait/group_join_fraction");
  require_positive(g.rest_tolerance, "/gait/rest_tolerance");
  require(g.rest_tolerance < s.threshold, "/gait/rest_tolerance", "must be below /step/threshold",
          g.rest_tolerance);
  require_non_negative(g.rest_speed, "/gait/rest_speed");
  require_non_negative(g.rest_angular_speed, "/gait/rest_angular_speed");
  validate_dynamics(position_dynamics, "/dynamics/position");
  validate_dynamics(height_dynamics, "/dynamics/height");
  validate_dynamics(orientation_dynamics, "/dynamics/orientation");
  for (int i = 0; i < leg_count; ++i) {
    validate_leg(legs[static_cast<std::size_t>(i)], "/legs/" + std::to_string(i),
                 s.overreach_fraction);
  }
}

SpiderConfig default_spider_config(int leg_count) {
  SpiderConfig config;
  config.leg_count = leg_count;
  if (leg_count != 4 && leg_count != 6 && leg_count != 8) {
    throw Error(
        "skitter::anim::default_spider_config: the built-in spider has 4, "
        "6 or 8 legs (got " +
        std::to_string(leg_count) + ")");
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
