#include "skitter/anim/spider_rig.hpp"
#include "expect_math.hpp"
#include "skitter/core/math.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skitter::anim {
namespace {

using skitter::core::kPi;

using Matrices = std::array<glm::mat4, kMaxRigJoints>;

glm::vec3 Translation(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

// The leg points in joint order hip, coxa end, knee, foot.
glm::vec3 LegPoint(const LegChainPose& leg, int k) {
  switch (k) {
    case 0:
      return leg.joints[0];
    case 1:
      return leg.joints[1];
    case 2:
      return leg.joints[2];
    default:
      return leg.joints[3];
  }
}

Matrices Skin(const SpiderRig& rig, const SpiderPose& pose) {
  Matrices globals{};
  Matrices skin{};
  EXPECT_TRUE(compute_joint_globals(rig, pose, globals));
  EXPECT_TRUE(compute_skin_matrices(rig, globals, skin));
  return skin;
}

TEST(SpiderRig, JointsAreDepthFirstWithNamedParents) {
  const SpiderRig rig(default_spider_config(4));
  ASSERT_EQ(rig.joint_count, 2 + 4 * 4);
  EXPECT_EQ(rig.joint_name(0), "body");
  EXPECT_EQ(rig.parents[0], -1);
  EXPECT_EQ(rig.joint_name(1), "head");
  EXPECT_EQ(rig.parents[1], 0);
  // Leg 2 takes joints 10..13: coxa on the body, then a chain.
  EXPECT_EQ(rig_leg_joint(2, LegJoint::coxa), 10);
  EXPECT_EQ(rig.joint_name(10), "leg2_coxa");
  EXPECT_EQ(rig.joint_name(11), "leg2_femur");
  EXPECT_EQ(rig.joint_name(12), "leg2_tibia");
  EXPECT_EQ(rig.joint_name(13), "leg2_foot");
  EXPECT_EQ(rig.parents[10], 0);
  EXPECT_EQ(rig.parents[11], 10);
  EXPECT_EQ(rig.parents[12], 11);
  EXPECT_EQ(rig.parents[13], 12);
  for (int j = 1; j < rig.joint_count; ++j) EXPECT_LT(rig.parents[j], j) << j;
  EXPECT_EQ(SpiderRig(default_spider_config(8)).joint_count, 34);
  EXPECT_EQ(rig.parent_indices().size(), 18u);
}

TEST(SpiderRig, RestPoseStandsOnTheHomePoints) {
  const SpiderConfig config = default_spider_config(6);
  const SpiderPose pose = rest_pose(config);
  EXPECT_EQ(pose.leg_count, 6);
  EXPECT_VEC3_WITHIN(pose.body_position, glm::vec3(0.0f), 0.0f) << "body";
  for (int i = 0; i < 6; ++i) {
    const LegLayout& leg = config.legs[static_cast<std::size_t>(i)];
    EXPECT_VEC3_WITHIN(pose.legs[i].joints[0], leg.hip_local, 1e-6f) << "hip";
    EXPECT_VEC3_WITHIN(pose.legs[i].joints[3], leg.home_local, 1e-4f) << "foot on home point";
  }
}

TEST(SpiderRig, BindPositionsAreTheRestPoseJoints) {
  const SpiderConfig config = default_spider_config(4);
  const SpiderRig rig(config);
  const SpiderPose rest = rest_pose(config);
  EXPECT_VEC3_WITHIN(rig.bind_positions[1], glm::vec3(0, 0, 1.1f * 0.22f), 1e-6f) << "head";
  for (int leg = 0; leg < 4; ++leg) {
    for (int k = 0; k < 4; ++k) {
      const int j = rig_leg_joint(leg, static_cast<LegJoint>(k));
      EXPECT_VEC3_WITHIN(rig.bind_positions[j], LegPoint(rest.legs[leg], k), 0.0f)
          << rig.joint_name(j);
      EXPECT_MAT4_NEAR(rig.inverse_binds[j] * rig.bind_globals[j], glm::mat4(1.0f), 1e-6f)
          << "inverse bind";
    }
  }
}

TEST(SpiderRig, RestPoseGivesIdentityJointMatrices) {
  const SpiderConfig config = default_spider_config(8);
  const SpiderRig rig(config);
  Matrices globals{};
  ASSERT_TRUE(compute_joint_globals(rig, rest_pose(config), globals));
  Matrices skin{};
  ASSERT_TRUE(compute_skin_matrices(rig, globals, skin));
  for (int j = 0; j < rig.joint_count; ++j) {
    EXPECT_MAT4_NEAR(globals[j], rig.bind_globals[j], 1e-6f) << rig.joint_name(j) + " global";
    EXPECT_MAT4_NEAR(skin[j], glm::mat4(1.0f), 1e-6f) << rig.joint_name(j) + " skin";
  }
}

// The whole standing spider moved and turned as one rigid body: every joint matrix is that
// rigid transform.
TEST(SpiderRig, RigidlyMovedSpiderGivesTheBodyTransformEverywhere) {
  const SpiderConfig config = default_spider_config(4);
  const SpiderRig rig(config);
  const glm::vec3 position(1.5f, 0.3f, -2.0f);
  const glm::quat orientation = glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.2f, 1.0f, -0.3f)));
  SpiderPose pose = rest_pose(config);
  pose.body_position = position;
  pose.body_orientation = orientation;
  for (int i = 0; i < 4; ++i) {
    LegChainPose& leg = pose.legs[i];
    leg.joints[0] = position + orientation * leg.joints[0];
    leg.joints[1] = position + orientation * leg.joints[1];
    leg.joints[2] = position + orientation * leg.joints[2];
    leg.joints[3] = position + orientation * leg.joints[3];
  }
  const glm::mat4 expected =
      glm::translate(glm::mat4(1.0f), position) * glm::mat4_cast(orientation);
  const Matrices skin = Skin(rig, pose);
  for (int j = 0; j < rig.joint_count; ++j) {
    EXPECT_MAT4_NEAR(skin[j], expected, 2e-5f) << rig.joint_name(j);
  }
}

// Leg 0 (front left) with its knee bent further by 30 degrees in the leg plane:
//
//        knee                       knee
//       /    \          ->         /   \___
//   coxa      \                coxa        foot'
//              foot            (the tibia turns about the leg plane normal)
//
// The coxa and femur stay put; the tibia and foot joints turn by exactly that rotation about
// the knee.
TEST(SpiderRig, BentKneeTurnsTheTibiaByTheBendAngle) {
  const SpiderConfig config = default_spider_config(4);
  const SpiderRig rig(config);
  SpiderPose pose = rest_pose(config);
  LegChainPose& leg = pose.legs[0];
  // The default leg 0 points 45 degrees left of forward; its plane holds up and that direction.
  const glm::vec3 outward = glm::normalize(glm::vec3(1, 0, 1));
  const glm::vec3 plane_normal = glm::normalize(glm::cross(outward, glm::vec3(0, 1, 0)));
  const float bend = 30.0f * kPi / 180.0f;
  const glm::quat turn = glm::angleAxis(bend, plane_normal);
  const glm::vec3 knee = leg.joints[2];
  const glm::vec3 bind_foot = leg.joints[3];
  leg.joints[3] = knee + turn * (bind_foot - knee);

  const Matrices skin = Skin(rig, pose);
  EXPECT_MAT4_NEAR(skin[rig_leg_joint(0, LegJoint::coxa)], glm::mat4(1.0f), 1e-5f) << "coxa";
  EXPECT_MAT4_NEAR(skin[rig_leg_joint(0, LegJoint::femur)], glm::mat4(1.0f), 1e-5f) << "femur";
  const glm::mat4 about_knee = glm::translate(glm::mat4(1.0f), knee) * glm::mat4_cast(turn) *
                               glm::translate(glm::mat4(1.0f), -knee);
  EXPECT_MAT4_NEAR(skin[rig_leg_joint(0, LegJoint::tibia)], about_knee, 1e-5f) << "tibia";
  EXPECT_MAT4_NEAR(skin[rig_leg_joint(0, LegJoint::foot)], about_knee, 1e-5f) << "foot";
  // A point on the mesh's shin, halfway down in the bind pose, lands halfway down the new shin.
  const glm::vec3 shin = 0.5f * (knee + bind_foot);
  EXPECT_VEC3_WITHIN(glm::vec3(skin[rig_leg_joint(0, LegJoint::tibia)] * glm::vec4(shin, 1.0f)),
                     0.5f * (knee + leg.joints[3]), 1e-5f)
      << "shin point";
  // The other legs did not move.
  for (int j = rig_leg_joint(1, LegJoint::coxa); j < rig.joint_count; ++j) {
    EXPECT_MAT4_NEAR(skin[j], glm::mat4(1.0f), 1e-6f) << rig.joint_name(j);
  }
}

// A pose the simulation could produce: the body moved and tilted, each foot somewhere new, legs
// solved by LegChainJob.
SpiderPose SolvedPose(const SpiderConfig& config) {
  SpiderPose pose;
  pose.leg_count = config.leg_count;
  pose.body_position = glm::vec3(0.4f, 0.35f, 0.9f);
  pose.body_orientation = glm::angleAxis(0.3f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.1f)));
  for (int i = 0; i < config.leg_count; ++i) {
    LegChainJob job;
    job.layout = &config.legs[static_cast<std::size_t>(i)];
    job.body_position = pose.body_position;
    job.body_orientation = pose.body_orientation;
    const glm::vec3 offset(0.05f * static_cast<float>(i % 3) - 0.05f, -0.04f,
                           0.08f * static_cast<float>(i % 2) - 0.03f);
    job.foot_target = pose.body_position + pose.body_orientation * job.layout->home_local + offset;
    EXPECT_TRUE(job.Run());
    pose.legs[static_cast<std::size_t>(i)] = job.output;
  }
  return pose;
}

TEST(SpiderRig, ChildJointsSitAtTheirBindOffsetsFromTheParentGlobal) {
  const SpiderConfig config = default_spider_config(6);
  const SpiderRig rig(config);
  const SpiderPose pose = SolvedPose(config);
  Matrices globals{};
  ASSERT_TRUE(compute_joint_globals(rig, pose, globals));
  for (int j = 1; j < rig.joint_count; ++j) {
    const int parent = rig.parents[j];
    const glm::vec3 offset = rig.bind_positions[j] - rig.bind_positions[parent];
    EXPECT_VEC3_WITHIN(glm::vec3(globals[parent] * glm::vec4(offset, 1.0f)),
                       Translation(globals[j]), 2e-5f)
        << rig.joint_name(j);
  }
}

TEST(SpiderRig, BonesPointAlongThePoseAndBendInTheLegPlane) {
  const SpiderConfig config = default_spider_config(8);
  const SpiderRig rig(config);
  const SpiderPose pose = SolvedPose(config);
  Matrices globals{};
  ASSERT_TRUE(compute_joint_globals(rig, pose, globals));
  const glm::vec3 up = pose.body_orientation * glm::vec3(0, 1, 0);
  for (int leg = 0; leg < 8; ++leg) {
    const LegChainPose& chain = pose.legs[leg];
    const glm::vec3 plane_normal =
        glm::normalize(glm::cross(chain.joints[1] - chain.joints[0], up));
    for (int k = 0; k < 4; ++k) {
      const int j = rig_leg_joint(leg, static_cast<LegJoint>(k));
      const glm::mat3 rotation(globals[j]);
      EXPECT_VEC3_WITHIN(Translation(globals[j]), LegPoint(chain, k), 1e-6f) << rig.joint_name(j);
      // Orthonormal and proper.
      EXPECT_MAT4_NEAR(glm::mat4(glm::transpose(rotation) * rotation), glm::mat4(1.0f), 1e-5f)
          << rig.joint_name(j) + " orthonormal";
      EXPECT_NEAR(glm::determinant(rotation), 1.0f, 1e-5f);
      if (k == 3) continue;  // the foot has no child
      const glm::vec3 bind_dir = glm::normalize(rig.bind_positions[j + 1] - rig.bind_positions[j]);
      const glm::vec3 dir = glm::normalize(LegPoint(chain, k + 1) - LegPoint(chain, k));
      EXPECT_VEC3_WITHIN(rotation * bind_dir, dir, 1e-5f) << rig.joint_name(j) + " direction";
      // No twist: the bind leg plane's normal turns onto the current one.
      const glm::vec3 bind_normal = glm::normalize(glm::cross(
          rig.bind_positions[j + 1 - k] - rig.bind_positions[j - k], glm::vec3(0, 1, 0)));
      EXPECT_VEC3_WITHIN(rotation * bind_normal, plane_normal, 1e-5f)
          << rig.joint_name(j) + " twist";
    }
  }
}

TEST(SpiderRig, HeadFollowsTheBodyRigidly) {
  const SpiderConfig config = default_spider_config(4);
  const SpiderRig rig(config);
  const SpiderPose pose = SolvedPose(config);
  Matrices globals{};
  ASSERT_TRUE(compute_joint_globals(rig, pose, globals));
  const glm::mat4 body =
      glm::translate(glm::mat4(1.0f), pose.body_position) * glm::mat4_cast(pose.body_orientation);
  EXPECT_MAT4_NEAR(globals[0], body, 1e-6f) << "body";
  EXPECT_MAT4_NEAR(globals[1], body * glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.242f)),
                   1e-6f)
      << "head";
}

TEST(SpiderRig, InvalidConfigThrows) {
  SpiderConfig config = default_spider_config(4);
  config.leg_count = 17;
  EXPECT_THROW(SpiderRig{config}, anim::Error);
  EXPECT_THROW(rest_pose(config), anim::Error);
  // The generated mesh's rig has coxa, femur and tibia: a 4-bone leg is refused.
  SpiderConfig four_bones = default_spider_config(4);
  four_bones.legs[2].bone_count = 4;
  four_bones.legs[2].bone_lengths[3] = 0.1f;
  EXPECT_NO_THROW(rest_pose(four_bones));
  EXPECT_THROW(SpiderRig{four_bones}, anim::Error);
}

TEST(SpiderRig, JointNameOutsideTheRigThrows) {
  const SpiderRig rig(default_spider_config(4));
  EXPECT_THROW(rig.joint_name(-1), std::out_of_range);
  EXPECT_THROW(rig.joint_name(18), std::out_of_range);
}

// Per-frame calls never throw: a span too short for the rig is reported by false, and nothing is
// written.
TEST(SpiderRig, ShortOutputSpanIsRefusedUntouched) {
  const SpiderConfig config = default_spider_config(4);
  const SpiderRig rig(config);
  std::array<glm::mat4, 17> short_out{};
  short_out.fill(glm::mat4(2.0f));
  EXPECT_FALSE(compute_joint_globals(rig, rest_pose(config), short_out));
  Matrices globals{};
  EXPECT_FALSE(compute_skin_matrices(rig, std::span<const glm::mat4>(globals.data(), 17), globals));
  EXPECT_FALSE(compute_skin_matrices(rig, globals, short_out));
  for (const glm::mat4& m : short_out) EXPECT_MAT4_NEAR(m, glm::mat4(2.0f), 0.0f) << "untouched";
}

TEST(SpiderRig, PoseWithAnotherLegCountIsRefused) {
  const SpiderRig rig(default_spider_config(4));
  Matrices out{};
  EXPECT_FALSE(compute_joint_globals(rig, rest_pose(default_spider_config(6)), out));
}

TEST(SpiderRig, NonFinitePoseLeavesTheOutputUntouched) {
  const SpiderConfig config = default_spider_config(4);
  const SpiderRig rig(config);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Matrices out{};
  out.fill(glm::mat4(2.0f));
  SpiderPose pose = rest_pose(config);
  pose.legs[3].joints[2].y = nan;
  EXPECT_FALSE(compute_joint_globals(rig, pose, out));
  pose = rest_pose(config);
  pose.body_orientation.w = nan;
  EXPECT_FALSE(compute_joint_globals(rig, pose, out));
  pose = rest_pose(config);
  pose.body_position.x = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(compute_joint_globals(rig, pose, out));
  for (const glm::mat4& m : out) EXPECT_MAT4_NEAR(m, glm::mat4(2.0f), 0.0f) << "untouched";
}

// A collapsed tibia (knee on the foot) has no direction: the bone keeps its bind direction
// carried by the body, and the result stays finite.
TEST(SpiderRig, ZeroLengthBoneKeepsItsBindDirection) {
  const SpiderConfig config = default_spider_config(4);
  const SpiderRig rig(config);
  SpiderPose pose = rest_pose(config);
  pose.legs[1].joints[3] = pose.legs[1].joints[2];
  Matrices globals{};
  ASSERT_TRUE(compute_joint_globals(rig, pose, globals));
  EXPECT_MAT4_NEAR(glm::mat4(glm::mat3(globals[rig_leg_joint(1, LegJoint::tibia)])),
                   glm::mat4(1.0f), 1e-6f)
      << "collapsed tibia";
}

}  // namespace
}  // namespace skitter::anim
