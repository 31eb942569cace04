#include "skitter/anim/spider_rig.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "skitter/anim/error.hpp"
#include "skitter/core/math.hpp"

namespace skitter::anim {
namespace {

constexpr int kBonesPerLeg = 3;  // coxa, femur, tibia; the foot is an end joint

// The points of a leg from the hip to the foot tip, one per leg joint.
std::array<glm::vec3, kRigJointsPerLeg> leg_points(const LegChainPose& leg) {
  return {leg.joints[0], leg.joints[1], leg.joints[2], leg.joints[3]};
}

// A unit vector perpendicular to unit `axis`, from the world axis least aligned with it.
glm::vec3 any_perpendicular(const glm::vec3& axis) {
  const glm::vec3 a = glm::abs(axis);
  glm::vec3 world(1, 0, 0);
  if (a.y < a.x && a.y <= a.z) {
    world = glm::vec3(0, 1, 0);
  } else if (a.z < a.x && a.z < a.y) {
    world = glm::vec3(0, 0, 1);
  }
  return glm::normalize(world - glm::dot(world, axis) * axis);
}

// The normal of the plane a leg bends in: perpendicular to the body's up axis and the coxa.
glm::vec3 leg_plane_normal(const glm::vec3& up, const glm::vec3& hip, const glm::vec3& coxa_end,
                           const glm::vec3& fallback) {
  return core::normalize_or(glm::cross(coxa_end - hip, up), fallback);
}

// Columns: the bone direction, the plane normal made perpendicular to it, and their cross.
glm::mat3 bone_frame(const glm::vec3& direction, const glm::vec3& plane_normal) {
  glm::vec3 side = plane_normal - direction * glm::dot(plane_normal, direction);
  side = core::normalize_or(side, any_perpendicular(direction));
  return glm::mat3(direction, side, glm::cross(direction, side));
}

bool pose_finite(const SpiderPose& pose) {
  if (!core::is_finite(pose.body_position) || !core::is_finite(pose.body_orientation)) {
    return false;
  }
  for (int i = 0; i < pose.leg_count; ++i) {
    const LegChainPose& leg = pose.legs[static_cast<std::size_t>(i)];
    for (const glm::vec3& joint : leg.joints) {
      if (!core::is_finite(joint)) return false;
    }
  }
  return true;
}

}  // namespace

glm::vec3 rig_head_local(const SpiderConfig& config) {
  return glm::vec3(0.0f, 0.0f, 1.1f * config.body_radius);
}

SpiderPose rest_pose(const SpiderConfig& config) {
  config.validate();
  SpiderPose pose;
  pose.leg_count = config.leg_count;
  for (int i = 0; i < config.leg_count; ++i) {
    LegChainJob job;
    job.layout = &config.legs[static_cast<std::size_t>(i)];
    job.foot_target = job.layout->home_local;
    if (!job.Run()) {
      throw Error("skitter::anim::rest_pose: leg " + std::to_string(i) +
                  " has no IK solution toward its home point");
    }
    pose.legs[static_cast<std::size_t>(i)] = job.output;
  }
  return pose;
}

SpiderRig::SpiderRig(const SpiderConfig& config) {
  const SpiderPose rest = rest_pose(config);  // validates the config
  for (int leg = 0; leg < config.leg_count; ++leg) {
    if (!config.legs[static_cast<std::size_t>(leg)].has_coxa() ||
        config.legs[static_cast<std::size_t>(leg)].bone_count != kBonesPerLeg) {
      throw Error("skitter::anim::SpiderRig: leg " + std::to_string(leg) +
                  " must have 3 bones with a coxa (coxa, femur, tibia)");
    }
  }
  leg_count = config.leg_count;
  joint_count = kRigFirstLegJoint + kRigJointsPerLeg * leg_count;
  head_local = rig_head_local(config);

  parents[kRigBodyJoint] = -1;
  bind_positions[kRigBodyJoint] = glm::vec3(0.0f);
  parents[kRigHeadJoint] = kRigBodyJoint;
  bind_positions[kRigHeadJoint] = head_local;
  const glm::vec3 up(0, 1, 0);
  for (int leg = 0; leg < leg_count; ++leg) {
    const LegChainPose& chain = rest.legs[static_cast<std::size_t>(leg)];
    const auto points = leg_points(chain);
    for (int k = 0; k < kRigJointsPerLeg; ++k) {
      const int joint = kRigFirstLegJoint + kRigJointsPerLeg * leg + k;
      parents[static_cast<std::size_t>(joint)] = k == 0 ? kRigBodyJoint : joint - 1;
      bind_positions[static_cast<std::size_t>(joint)] = points[static_cast<std::size_t>(k)];
    }
    const glm::vec3 outward =
        core::normalize_or(glm::vec3(chain.hip().x, 0.0f, chain.hip().z), glm::vec3(0, 0, 1));
    const glm::vec3 normal =
        leg_plane_normal(up, chain.joints[0], chain.joints[1], glm::cross(outward, up));
    for (int b = 0; b < kBonesPerLeg; ++b) {
      const glm::vec3 d = core::normalize_or(
          points[static_cast<std::size_t>(b + 1)] - points[static_cast<std::size_t>(b)], outward);
      bind_bone_frames[static_cast<std::size_t>(kBonesPerLeg * leg + b)] = bone_frame(d, normal);
    }
  }
  for (int j = 0; j < joint_count; ++j) {
    const auto index = static_cast<std::size_t>(j);
    bind_globals[index] = glm::translate(glm::mat4(1.0f), bind_positions[index]);
    inverse_binds[index] = glm::translate(glm::mat4(1.0f), -bind_positions[index]);
  }
}

std::string SpiderRig::joint_name(int joint) const {
  if (joint < 0 || joint >= joint_count) {
    throw std::out_of_range("skitter::anim::SpiderRig::joint_name: joint " + std::to_string(joint) +
                            " is outside the rig's " + std::to_string(joint_count) + " joints");
  }
  if (joint == kRigBodyJoint) return "body";
  if (joint == kRigHeadJoint) return "head";
  static constexpr const char* kParts[kRigJointsPerLeg] = {"coxa", "femur", "tibia", "foot"};
  const int leg = (joint - kRigFirstLegJoint) / kRigJointsPerLeg;
  const int part = (joint - kRigFirstLegJoint) % kRigJointsPerLeg;
  return "leg" + std::to_string(leg) + "_" + kParts[part];
}

bool compute_joint_globals(const SpiderRig& rig, const SpiderPose& pose, std::span<glm::mat4> out) {
  if (out.size() < static_cast<std::size_t>(rig.joint_count)) return false;
  if (pose.leg_count != rig.leg_count) return false;
  if (!pose_finite(pose)) return false;

  const glm::quat q = core::normalize_or_identity(pose.body_orientation);
  const glm::mat3 body_rotation = glm::mat3_cast(q);
  const glm::vec3 up = body_rotation[1];
  glm::mat4 body = glm::mat4(body_rotation);
  body[3] = glm::vec4(pose.body_position, 1.0f);
  out[kRigBodyJoint] = body;
  out[kRigHeadJoint] = body * rig.bind_globals[kRigHeadJoint];

  for (int leg = 0; leg < rig.leg_count; ++leg) {
    const LegChainPose& chain = pose.legs[static_cast<std::size_t>(leg)];
    const auto points = leg_points(chain);
    const std::size_t first_frame = static_cast<std::size_t>(kBonesPerLeg * leg);
    // The bind plane normal carried along by the body, for a coxa with no length.
    const glm::vec3 normal = leg_plane_normal(up, chain.joints[0], chain.joints[1],
                                              body_rotation * rig.bind_bone_frames[first_frame][1]);
    glm::mat3 rotation(1.0f);
    for (int k = 0; k < kRigJointsPerLeg; ++k) {
      if (k < kBonesPerLeg) {
        const glm::mat3& bind = rig.bind_bone_frames[first_frame + static_cast<std::size_t>(k)];
        // A zero-length bone keeps its bind direction carried along by the body.
        const glm::vec3 d = core::normalize_or(
            points[static_cast<std::size_t>(k + 1)] - points[static_cast<std::size_t>(k)],
            body_rotation * bind[0]);
        rotation = bone_frame(d, normal) * glm::transpose(bind);
      }
      // The foot, an end joint, keeps the tibia's rotation.
      glm::mat4 global(rotation);
      global[3] = glm::vec4(points[static_cast<std::size_t>(k)], 1.0f);
      out[static_cast<std::size_t>(kRigFirstLegJoint + kRigJointsPerLeg * leg + k)] = global;
    }
  }
  return true;
}

bool compute_skin_matrices(const SpiderRig& rig, std::span<const glm::mat4> globals,
                           std::span<glm::mat4> out) {
  const auto needed = static_cast<std::size_t>(rig.joint_count);
  if (globals.size() < needed || out.size() < needed) return false;
  for (std::size_t j = 0; j < needed; ++j) out[j] = globals[j] * rig.inverse_binds[j];
  return true;
}

}  // namespace skitter::anim
