#pragma once
/// @file
/// Small math helpers shared by the modules: finiteness checks, safe normalisation, and the
/// quaternion exponential and logarithm maps (rotation vector <-> unit quaternion) used to work
/// with rotations on SO(3) without leaving the unit sphere.

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace skitter::core {

inline constexpr float kPi = 3.14159265358979323846f;

bool is_finite(float v);
bool is_finite(const glm::vec2& v);
bool is_finite(const glm::vec3& v);
bool is_finite(const glm::quat& q);

/// v / |v|, or fallback when v is zero, tiny or not finite.
glm::vec3 normalize_or(const glm::vec3& v, const glm::vec3& fallback);

/// q / |q|, or identity when q is zero or not finite.
glm::quat normalize_or_identity(const glm::quat& q);

/// The unit quaternion rotating by |v| radians about v / |v| (exact near zero).
glm::quat quat_from_rotation_vector(const glm::vec3& v);

/// The rotation vector (axis * angle, angle in [0, pi]) of q, taking the shorter of q and -q.
glm::vec3 rotation_vector_from_quat(const glm::quat& q);

/// The rotation that takes unit vector from onto unit vector to along the shortest arc.
glm::quat rotation_between(const glm::vec3& from, const glm::vec3& to);

}  // namespace skitter::core
