#pragma once
/// @file
/// Inverse kinematics of one leg of 2 to 5 bones (LegLayout). With a coxa, the first bone swings
/// about the body's up axis to face the foot. The bones after it are solved by the analytic
/// two-bone IK when there are two of them, and by FABRIK when there are three or more; a leg of
/// two bones without a coxa is a plain two-bone chain from the hip. Knees bend towards the leg's
/// knee_direction (body space), or, when that is zero, up and outward from the body, so a spider's
/// knees arch above it. FABRIK never starts from the last frame's pose, so the solved pose is a
/// function of the target alone, never of earlier frames. It starts from the bones laid along a
/// circular arc to the target that bulges towards the knee direction, so a few passes converge and
/// the knees stay on that side.

#include <array>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/spider_config.hpp"

namespace skitter::anim {

/// The joints of one posed leg, world space, from the hip to the foot tip.
struct LegChainPose {
  std::array<glm::vec3, kMaxLegBones + 1> joints{};
  int joint_count = 0;     ///< bone_count + 1 once solved
  bool reachable = false;  ///< the foot is on the target (within the IK's soft-reach zone)

  const glm::vec3& hip() const { return joints[0]; }
  /// Where the solved leg's tip actually is.
  const glm::vec3& foot() const {
    return joints[static_cast<std::size_t>(joint_count > 0 ? joint_count - 1 : 0)];
  }
};

/// IK job for one leg: fill the inputs, Validate(), Run().
struct LegChainJob {
  const LegLayout* layout = nullptr;
  glm::vec3 body_position{0.0f};
  glm::quat body_orientation{1, 0, 0, 0};
  glm::vec3 foot_target{0.0f};
  float soften = 0.98f;        ///< two-bone IK soft reach, see TwoBoneIkJob
  int fabrik_iterations = 32;  ///< passes for chains of 3 or more solved bones

  LegChainPose output{};

  [[nodiscard]] bool Validate() const;
  /// Returns false (output untouched) when Validate() fails.
  [[nodiscard]] bool Run();
};

}  // namespace skitter::anim
