#include "skitter/core/math.hpp"

#include <cmath>

namespace skitter::core {

bool is_finite(float v) {
  return std::isfinite(v);
}
bool is_finite(const glm::vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}
bool is_finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool is_finite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

glm::vec3 normalize_or(const glm::vec3& v, const glm::vec3& fallback) {
  if (!is_finite(v)) return fallback;
  const float len = glm::length(v);
  if (!(len > 1e-20f) || !std::isfinite(len)) return fallback;
  return v / len;
}

glm::quat normalize_or_identity(const glm::quat& q) {
  if (!is_finite(q)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  const float len = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(len > 1e-20f) || !std::isfinite(len)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  return glm::quat(q.w / len, q.x / len, q.y / len, q.z / len);
}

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
