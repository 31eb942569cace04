#include "skitter/anim/landing_prediction.hpp"

#include <cmath>

#include "skitter/core/math.hpp"

namespace skitter::anim {

glm::vec3 predict_body_point(const glm::vec3& point_world, const BodyMotion& motion,
                             float seconds) {
  if (!core::is_finite(point_world) || !core::is_finite(motion.position) ||
      !core::is_finite(motion.linear_velocity) || !core::is_finite(motion.angular_velocity) ||
      !std::isfinite(seconds)) {
    return point_world;
  }
  const glm::quat turn = core::quat_from_rotation_vector(motion.angular_velocity * seconds);
  return motion.position + motion.linear_velocity * seconds +
         turn * (point_world - motion.position);
}

glm::vec3 landing_lead(const glm::vec3& linear_velocity, float lead_seconds, float max_lead) {
  if (!core::is_finite(linear_velocity) || !std::isfinite(lead_seconds) ||
      !std::isfinite(max_lead)) {
    return glm::vec3(0.0f);
  }
  const glm::vec3 lead = linear_velocity * lead_seconds;
  const float length = glm::length(lead);
  if (!(length > max_lead) || length <= 0.0f) return lead;
  return lead * (max_lead / length);
}

}  // namespace skitter::anim
