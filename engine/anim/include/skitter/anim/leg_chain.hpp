#pragma once
/// @file
/// Inverse kinematics of one spider leg: a coxa that swings about the body's up axis to face the
/// foot, then femur and tibia solved by the analytic two-bone IK, with the knee hint taken from the
/// body frame (up and outward) so knees arch above the body like a spider's.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/spider_config.hpp"

namespace skitter::anim {

/// The joints of one posed leg, world space.
struct LegChainPose {
  glm::vec3 hip{0.0f};       ///< coxa root, on the body
  glm::vec3 coxa_end{0.0f};  ///< femur root
  glm::vec3 knee{0.0f};
  glm::vec3 foot{0.0f};    ///< where the solved leg's tip actually is
  bool reachable = false;  ///< the foot is on the target (within the IK's soft-reach zone)
};

/// IK job for one spider leg: coxa yaw, then femur and tibia by two-bone IK.
struct LegChainJob {
  const LegLayout* layout = nullptr;
  glm::vec3 body_position{0.0f};
  glm::quat body_orientation{1, 0, 0, 0};
  glm::vec3 foot_target{0.0f};
  float soften = 0.98f;  ///< two-bone IK soft reach, see TwoBoneIkJob

  LegChainPose output{};

  bool Validate() const;
  /// Returns false (output untouched) when Validate() fails.
  bool Run();
};

}  // namespace skitter::anim
