#include "skitter/anim/fabrik.hpp"

#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "skitter/core/math.hpp"

namespace skitter::anim {
namespace {

bool within(const glm::vec3& v, float limit) {
  return core::is_finite(v) && std::abs(v.x) <= limit && std::abs(v.y) <= limit &&
         std::abs(v.z) <= limit;
}

// Turns each interior joint about the line through its neighbours onto the pole's side.
void apply_pole(std::span<glm::vec3> joints, const glm::vec3& pole) {
  for (std::size_t j = 1; j + 1 < joints.size(); ++j) {
    const glm::vec3 a = joints[j - 1];
    const glm::vec3 axis = joints[j + 1] - a;
    const float axis_length = glm::length(axis);
    if (axis_length < FabrikJob::kMinBoneLength) continue;  // folded flat: no defined circle
    const glm::vec3 u = axis / axis_length;
    const glm::vec3 offset = joints[j] - a;
    const float along = glm::dot(offset, u);
    const float radius = glm::length(offset - along * u);
    if (radius < FabrikJob::kMinBoneLength) continue;  // straight: turning it changes nothing
    const glm::vec3 side = pole - glm::dot(pole, u) * u;
    const float side_length = glm::length(side);
    if (side_length < 1e-6f * glm::length(pole)) continue;  // pole along the line: keep the bend
    joints[j] = a + along * u + (radius / side_length) * side;
  }
}

}  // namespace

bool FabrikJob::Validate() const {
  if (joints.size() < 2) return false;
  if (!bone_lengths.empty() && bone_lengths.size() != joints.size() - 1) return false;
  if (bone_lengths.empty() && joints.size() > kMaxPoseJoints) return false;
  if (!within(target, kMaxMagnitude) || !within(pole_direction, kMaxMagnitude)) return false;
  if (max_iterations < 1 || !std::isfinite(tolerance) || !(tolerance > 0.0f)) return false;
  for (const glm::vec3& joint : joints) {
    if (!within(joint, kMaxMagnitude)) return false;
  }
  for (std::size_t i = 0; i + 1 < joints.size(); ++i) {
    const float length =
        bone_lengths.empty() ? glm::length(joints[i + 1] - joints[i]) : bone_lengths[i];
    if (!std::isfinite(length) || length < kMinBoneLength || length > kMaxMagnitude) return false;
  }
  return true;
}

bool FabrikJob::Run() {
  if (!Validate()) return false;

  const std::size_t bones = joints.size() - 1;
  std::array<float, kMaxPoseJoints> pose_lengths{};
  if (bone_lengths.empty()) {
    for (std::size_t i = 0; i < bones; ++i)
      pose_lengths[i] = glm::length(joints[i + 1] - joints[i]);
  }
  const auto length_of = [&](std::size_t i) {
    return bone_lengths.empty() ? pose_lengths[i] : bone_lengths[i];
  };
  float total = 0.0f;
  for (std::size_t i = 0; i < bones; ++i) total += length_of(i);

  const glm::vec3 root = joints[0];
  const glm::vec3 to_target = target - root;
  const float distance = glm::length(to_target);
  const bool has_pole = glm::length(pole_direction) > 0.0f;
  const glm::vec3 pole = has_pole ? glm::normalize(pole_direction) : glm::vec3(0.0f);

  if (distance >= total) {
    // Out of reach (or just at it): straight at the target.
    const glm::vec3 dir = to_target / distance;  // distance >= total > 0
    for (std::size_t i = 0; i < bones; ++i) joints[i + 1] = joints[i] + dir * length_of(i);
    iterations = 0;
    final_error = glm::length(joints[bones] - target);
    reached = final_error <= tolerance;
    return true;
  }

  // Where two joints coincide the bone direction is undefined; any fixed choice keeps the passes
  // deterministic, and the next pass straightens it out.
  const glm::vec3 fallback = core::normalize_or(to_target, glm::vec3(0.0f, 1.0f, 0.0f));

  // A chain that starts straight along the target line would stay on it (FABRIK only moves joints
  // towards their neighbours): nudge the interior joints to the pole side so it bends there.
  if (has_pole) {
    const float nudge = 1e-3f * total;
    for (std::size_t j = 1; j < bones; ++j) joints[j] += pole * nudge;
  }

  int done = 0;
  float error = glm::length(joints[bones] - target);
  while (done < max_iterations) {
    // Backward: end on the target, walk to the root.
    joints[bones] = target;
    for (std::size_t i = bones; i-- > 0;) {
      const glm::vec3 dir = core::normalize_or(joints[i] - joints[i + 1], -fallback);
      joints[i] = joints[i + 1] + dir * length_of(i);
    }
    // Forward: root back in place, walk to the end.
    joints[0] = root;
    for (std::size_t i = 0; i < bones; ++i) {
      const glm::vec3 dir = core::normalize_or(joints[i + 1] - joints[i], fallback);
      joints[i + 1] = joints[i] + dir * length_of(i);
    }
    ++done;
    error = glm::length(joints[bones] - target);
    if (error <= tolerance) break;
  }

  if (has_pole) apply_pole(joints, pole);

  iterations = done;
  final_error = glm::length(joints[bones] - target);
  reached = final_error <= tolerance;
  return true;
}

}  // namespace skitter::anim
