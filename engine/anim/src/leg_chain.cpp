#include "skitter/anim/leg_chain.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "skitter/anim/fabrik.hpp"
#include "skitter/anim/two_bone_ik.hpp"
#include "skitter/core/math.hpp"

namespace skitter::anim {

namespace {

// Lays the bones after joints[first] out along a circular arc from there to the target that bulges
// towards `hint`, with the arc as long as the bones. FABRIK starts from this, so it converges in a
// few passes, keeps the knees on the hint's side, and the result varies smoothly with the target.
void bend_towards(std::array<glm::vec3, kMaxLegBones + 1>& joints, std::size_t first,
                  std::size_t bones, const std::array<float, kMaxLegBones>& lengths,
                  const glm::vec3& target, const glm::vec3& hint, const glm::vec3& fallback_axis) {
  const glm::vec3 root = joints[first];
  float total = 0.0f;
  for (std::size_t b = 0; b < bones; ++b) total += lengths[first + b];
  const float distance = glm::length(target - root);
  const glm::vec3 axis = core::normalize_or(target - root, fallback_axis);
  glm::vec3 side = hint - axis * glm::dot(hint, axis);
  side = core::normalize_or(side, core::normalize_or(glm::cross(axis, glm::vec3(1, 0, 0)),
                                                     glm::cross(axis, glm::vec3(0, 0, 1))));
  // The arc's total turn theta: its chord 2 sin(theta / 2) / theta * total equals the distance.
  float theta = 0.0f;
  if (distance < total) {
    const float ratio = std::max(distance / total, 1e-3f);
    float lo = 0.0f;
    float hi = 2.0f * core::kPi;
    for (int i = 0; i < 30; ++i) {
      const float mid = 0.5f * (lo + hi);
      const float chord = mid > 0.0f ? std::sin(0.5f * mid) / (0.5f * mid) : 1.0f;
      (chord > ratio ? lo : hi) = mid;
    }
    theta = 0.5f * (lo + hi);
  }
  float along = 0.0f;
  for (std::size_t b = 0; b < bones; ++b) {
    const float length = lengths[first + b];
    const float angle = 0.5f * theta - theta * (along + 0.5f * length) / total;
    joints[first + b + 1] =
        joints[first + b] + (axis * std::cos(angle) + side * std::sin(angle)) * length;
    along += length;
  }
}

}  // namespace

bool LegChainJob::Validate() const {
  return layout != nullptr && layout->bone_count >= kMinLegBones &&
         layout->bone_count <= kMaxLegBones && core::is_finite(body_position) &&
         core::is_finite(body_orientation) && core::is_finite(foot_target) &&
         std::isfinite(soften) && soften > 0.0f && soften <= 1.0f && fabrik_iterations >= 1;
}

bool LegChainJob::Run() {
  if (!Validate()) return false;
  const glm::quat q = core::normalize_or_identity(body_orientation);
  const glm::vec3 up = q * glm::vec3(0, 1, 0);
  const glm::vec3 hip = body_position + q * layout->hip_local;
  const glm::vec3 outward_local(layout->hip_local.x, 0.0f, layout->hip_local.z);
  const glm::vec3 outward = core::normalize_or(q * outward_local, q * glm::vec3(0, 0, 1));

  LegChainPose pose;
  pose.joint_count = layout->bone_count + 1;
  pose.joints[0] = hip;
  std::size_t first = 0;  // the joint the IK solves from
  // The coxa turns about the body's up axis to face the foot; a foot straight below the hip keeps
  // it pointing outward.
  const glm::vec3 to_foot = foot_target - hip;
  const glm::vec3 facing = core::normalize_or(to_foot - up * glm::dot(to_foot, up), outward);
  if (layout->has_coxa()) {
    pose.joints[1] = hip + facing * layout->bone_lengths[0];
    first = 1;
  }
  const glm::vec3 knee_hint =
      glm::length(layout->knee_direction) > 0.0f ? q * layout->knee_direction : up + facing * 0.5f;
  const std::size_t solved_bones = static_cast<std::size_t>(layout->bone_count) - first;
  if (solved_bones == 2) {
    TwoBoneIkJob ik;
    ik.root_position = pose.joints[first];
    ik.target_position = foot_target;
    ik.pole_direction = knee_hint;
    ik.upper_length = layout->bone_lengths[first];
    ik.lower_length = layout->bone_lengths[first + 1];
    ik.soften = soften;
    if (!ik.Run()) return false;
    pose.joints[first + 1] = ik.mid_position;
    pose.joints[first + 2] = ik.end_position;
    pose.reachable = ik.reachable;
  } else {
    bend_towards(pose.joints, first, solved_bones, layout->bone_lengths, foot_target, knee_hint,
                 -up);
    FabrikJob fabrik;
    fabrik.joints = std::span<glm::vec3>(pose.joints.data() + first, solved_bones + 1);
    fabrik.bone_lengths = std::span<const float>(layout->bone_lengths.data() + first, solved_bones);
    fabrik.target = foot_target;
    fabrik.pole_direction = knee_hint;
    fabrik.max_iterations = fabrik_iterations;
    fabrik.tolerance = 1e-4f * layout->reach();
    if (!fabrik.Run()) return false;
    pose.reachable = fabrik.reached;
  }
  output = pose;
  return true;
}

}  // namespace skitter::anim
