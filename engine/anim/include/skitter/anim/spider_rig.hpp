#pragma once
// The skeleton of the spider mesh and how the simulation's SpiderPose drives it. Joints come in
// depth-first order with parent indices (ozz style), so a parent always precedes its children:
//
//   0 body (root)   1 head   then per leg i: leg{i}_coxa  (at the hip)
//                                           leg{i}_femur (at the coxa end)
//                                           leg{i}_tibia (at the knee)
//                                           leg{i}_foot  (at the foot tip, an end joint)
//
// The bind pose is the standing pose: body at the origin with identity orientation and every leg
// solved by LegChainJob toward its home point. Bind rotations are all identity, so a joint's
// global rotation is its rotation away from the bind pose and its translation is the joint's
// position. A leg bone turns its bind direction (joint -> child joint) onto the current one, with
// the twist about the bone fixed by the leg plane (body up and coxa direction, where knees bend),
// so the mesh never twists around a leg.

#include <array>
#include <span>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/error.hpp"
#include "skitter/anim/spider.hpp"
#include "skitter/anim/spider_config.hpp"

namespace skitter::anim {

enum class LegJoint : int { coxa = 0, femur = 1, tibia = 2, foot = 3 };

inline constexpr int kRigJointsPerLeg = 4;
inline constexpr int kRigBodyJoint = 0;
inline constexpr int kRigHeadJoint = 1;
inline constexpr int kRigFirstLegJoint = 2;
inline constexpr int kMaxRigJoints = kRigFirstLegJoint + kRigJointsPerLeg * kMaxLegs;

// The joint index of one joint of leg `leg`.
constexpr int rig_leg_joint(int leg, LegJoint joint) {
  return kRigFirstLegJoint + kRigJointsPerLeg * leg + static_cast<int>(joint);
}

// Where the head joint (the neck) sits in the body frame, from the body size.
glm::vec3 rig_head_local(const SpiderConfig& config);

// The standing pose: body at the origin, identity orientation, each leg solved by LegChainJob
// toward its home point. Throws anim::Error for an invalid config.
SpiderPose rest_pose(const SpiderConfig& config);

struct SpiderRig {
  // Builds the skeleton from the config's rest pose. Throws anim::Error for an invalid
  // config or a leg that is not coxa, femur and tibia (the generated spider mesh's legs).
  explicit SpiderRig(const SpiderConfig& config);

  int leg_count = 0;
  int joint_count = 0;
  glm::vec3 head_local{0.0f};
  std::array<int, kMaxRigJoints> parents{};               // -1 for the root
  std::array<glm::vec3, kMaxRigJoints> bind_positions{};  // model space, rest pose
  std::array<glm::mat4, kMaxRigJoints> bind_globals{};    // translate(bind_positions[j])
  std::array<glm::mat4, kMaxRigJoints> inverse_binds{};   // glTF's inverse bind matrices
  // Per leg bone (coxa, femur, tibia): the bind frame, columns (bone direction, leg plane
  // normal, their cross product).
  std::array<glm::mat3, kMaxLegs * 3> bind_bone_frames{};

  std::span<const int> parent_indices() const {
    return {parents.data(), static_cast<std::size_t>(joint_count)};
  }
  // "body", "head", "leg2_femur", ... Throws std::out_of_range for a joint outside the rig.
  std::string joint_name(int joint) const;
};

// Each joint's world transform for `pose` (see the header comment). Writes out[0, joint_count)
// and returns true. Per-frame code, so it never throws: it returns false and leaves out untouched
// when out is shorter than rig.joint_count, the pose's leg count differs from the rig's, or the
// pose holds a non-finite value. Allocates nothing.
[[nodiscard]] bool compute_joint_globals(const SpiderRig& rig, const SpiderPose& pose,
                                         std::span<glm::mat4> out);

// Skinning matrices: out[j] = globals[j] * inverse_binds[j], then true. Returns false and writes
// nothing when either span is shorter than rig.joint_count (never throws). Allocates nothing.
[[nodiscard]] bool compute_skin_matrices(const SpiderRig& rig, std::span<const glm::mat4> globals,
                                         std::span<glm::mat4> out);

}  // namespace skitter::anim
