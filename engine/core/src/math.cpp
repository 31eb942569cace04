#include "skitter/core/math.hpp"

#include <cmath>

namespace skitter::core {

glm::quat quat_from_rotation_vector(const glm::vec3& v) {
  const float angle = glm::length(v);
  const float half = 0.5f * angle;
  // sin(half)/angle without dividing by a tiny angle: Taylor series below 1e-4 rad.
  const float s = angle < 1e-4f ? 0.5f - angle * angle / 48.0f : std::sin(half) / angle;
  return normalize_or_identity(glm::quat(std::cos(half), v.x * s, v.y * s, v.z * s));
}

glm::vec3 rotation_vector_from_quat(const glm::quat& q_in) {
  glm::quat q = normalize_or_identity(q_in);
  if (q.w < 0.0f) q = glm::quat(-q.w, -q.x, -q.y, -q.z);
  const glm::vec3 axis(q.x, q.y, q.z);
  const float s = glm::length(axis);
  // atan2 is accurate for every angle, unlike acos(w) near zero.
  const float angle = 2.0f * std::atan2(s, q.w);
  if (s < 1e-7f) return axis * 2.0f;  // angle ~ 2*s: first-order exact
  return axis * (angle / s);
}

glm::quat rotation_between(const glm::vec3& from, const glm::vec3& to) {
  const glm::vec3 a = normalize_or(from, glm::vec3(0, 1, 0));
  const glm::vec3 b = normalize_or(to, glm::vec3(0, 1, 0));
  const float d = glm::dot(a, b);
  if (d < -0.999999f) {
    // Opposite: any axis perpendicular to a.
    glm::vec3 axis = glm::cross(glm::vec3(1, 0, 0), a);
    if (glm::dot(axis, axis) < 1e-6f) axis = glm::cross(glm::vec3(0, 0, 1), a);
    axis = glm::normalize(axis);
    return glm::quat(0.0f, axis.x, axis.y, axis.z);
  }
  const glm::vec3 c = glm::cross(a, b);
  return normalize_or_identity(glm::quat(1.0f + d, c.x, c.y, c.z));
}

}  // namespace skitter::core
