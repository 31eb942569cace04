#include "skitter/anim/spider_pose_blend.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace skitter::anim {
namespace {

SpiderPose PoseAt(const glm::vec3& offset, float yaw) {
  SpiderPose p;
  p.leg_count = 4;
  p.body_position = offset;
  p.body_orientation = glm::quat(std::cos(0.5f * yaw), 0, std::sin(0.5f * yaw), 0);
  for (int i = 0; i < 4; ++i) {
    p.legs[i].joint_count = 4;
    p.legs[i].joints[0] = offset + glm::vec3(i, 0, 0);
    p.legs[i].joints[1] = offset + glm::vec3(i, 1, 0);
    p.legs[i].joints[2] = offset + glm::vec3(i, 2, 0);
    p.legs[i].joints[3] = offset + glm::vec3(i, 3, 0);
  }
  return p;
}

TEST(SpiderPoseBlend, EndsAreTheInputsAndTheMiddleIsHalfway) {
  const SpiderPose a = PoseAt(glm::vec3(0), 0.0f);
  const SpiderPose b = PoseAt(glm::vec3(2, 0, 4), 1.0f);
  SpiderPose out;
  blend_poses(a, b, 0.0f, out);
  EXPECT_EQ(out.body_position, a.body_position);
  blend_poses(a, b, 1.0f, out);
  EXPECT_EQ(out.legs[3].joints[2], b.legs[3].joints[2]);
  blend_poses(a, b, 0.5f, out);
  EXPECT_EQ(out.body_position, glm::vec3(1, 0, 2));
  EXPECT_EQ(out.legs[2].joints[3], glm::vec3(3, 3, 2));
  // Halfway between yaw 0 and yaw 1 is yaw 0.5 about +Y.
  EXPECT_NEAR(out.body_orientation.w, std::cos(0.25f), 1e-6f);
  EXPECT_NEAR(out.body_orientation.y, std::sin(0.25f), 1e-6f);
}

TEST(SpiderPoseBlend, TakesTheShortWayRoundAndClampsAlpha) {
  const SpiderPose a = PoseAt(glm::vec3(0), 0.2f);
  SpiderPose b = PoseAt(glm::vec3(0), 0.4f);
  b.body_orientation = -b.body_orientation;  // the same rotation
  SpiderPose out;
  blend_poses(a, b, 0.5f, out);
  EXPECT_NEAR(std::abs(out.body_orientation.y), std::sin(0.15f), 1e-6f);
  blend_poses(a, b, 7.0f, out);
  EXPECT_NEAR(std::abs(out.body_orientation.y), std::sin(0.2f), 1e-6f);
  blend_poses(a, b, std::nanf(""), out);
  EXPECT_NEAR(std::abs(out.body_orientation.y), std::sin(0.2f), 1e-6f);
}

TEST(SpiderPoseBlend, OutputMayAliasAnInput) {
  SpiderPose a = PoseAt(glm::vec3(0), 0.0f);
  const SpiderPose b = PoseAt(glm::vec3(2, 0, 0), 0.0f);
  blend_poses(a, b, 0.25f, a);
  EXPECT_EQ(a.body_position, glm::vec3(0.5f, 0, 0));
  EXPECT_EQ(a.legs[1].joints[0], glm::vec3(1.5f, 0, 0));
}

}  // namespace
}  // namespace skitter::anim
