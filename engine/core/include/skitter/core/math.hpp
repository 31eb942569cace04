#pragma once
/// @file
/// Small math helpers shared by the modules: finiteness checks, safe normalisation, and the
/// quaternion exponential and logarithm maps (rotation vector <-> unit quaternion) used to work
/// with rotations on SO(3) without leaving the unit sphere.

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace skitter::core {

inline constexpr float kPi = 3.14159265358979323846f;

// Inline: the per-step code calls these for every leg and every ray.
inline bool is_finite(float v) {
  return std::isfinite(v);
}
inline bool is_finite(const glm::vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}
inline bool is_finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool is_finite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

/// v / |v|, or fallback when v is zero, tiny or not finite.
inline glm::vec3 normalize_or(const glm::vec3& v, const glm::vec3& fallback) {
  if (!is_finite(v)) return fallback;
  const float len = glm::length(v);
  if (!(len > 1e-20f) || !std::isfinite(len)) return fallback;
  return v / len;
}

/// q / |q|, or identity when q is zero or not finite.
inline glm::quat normalize_or_identity(const glm::quat& q) {
  if (!is_finite(q)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  const float len = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(len > 1e-20f) || !std::isfinite(len)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  return glm::quat(q.w / len, q.x / len, q.y / len, q.z / len);
}

/// The unit quaternion rotating by |v| radians about v / |v| (exact near zero).
glm::quat quat_from_rotation_vector(const glm::vec3& v);

/// The rotation vector (axis * angle, angle in [0, pi]) of q, taking the shorter of q and -q.
glm::vec3 rotation_vector_from_quat(const glm::quat& q);

/// The rotation that takes unit vector from onto unit vector to along the shortest arc.
glm::quat rotation_between(const glm::vec3& from, const glm::vec3& to);

}  // namespace skitter::core
