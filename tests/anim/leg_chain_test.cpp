#include "skitter/anim/leg_chain.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace skitter::anim {
namespace {

LegLayout TestLeg() {
  LegLayout leg;
  leg.hip_local = glm::vec3(0.2f, 0, 0);
  leg.bone_lengths[0] = 0.1f;
  leg.bone_lengths[1] = 0.3f;
  leg.bone_lengths[2] = 0.4f;
  return leg;
}

TEST(LegChain, ReachesAFootInReachWithSegmentLengthsKept) {
  const LegLayout leg = TestLeg();
  LegChainJob job;
  job.layout = &leg;
  job.foot_target = glm::vec3(0.6f, -0.25f, 0.1f);
  ASSERT_TRUE(job.Run());
  const LegChainPose& p = job.output;
  EXPECT_TRUE(p.reachable);
  EXPECT_NEAR(glm::length(p.joints[3] - job.foot_target), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(p.joints[1] - p.joints[0]), 0.1f, 1e-6f);
  EXPECT_NEAR(glm::length(p.joints[2] - p.joints[1]), 0.3f, 1e-5f);
  EXPECT_NEAR(glm::length(p.joints[3] - p.joints[2]), 0.4f, 1e-5f);
}

//   side view along the coxa:      knee
//                                 /    .
//   hip --coxa-- *---------------'      .
//                                        foot (below, ahead)
TEST(LegChain, CoxaFacesTheFootAndKneeArchesAboveTheChord) {
  const LegLayout leg = TestLeg();
  LegChainJob job;
  job.layout = &leg;
  job.foot_target = glm::vec3(0.2f, -0.2f, 0.5f);  // straight ahead of the hip (+Z)
  ASSERT_TRUE(job.Run());
  const LegChainPose& p = job.output;
  // The coxa lies in the body's horizontal plane, pointing at the foot's projection.
  EXPECT_NEAR(p.joints[1].y, 0.0f, 1e-6f);
  EXPECT_NEAR(p.joints[1].x, 0.2f, 1e-6f);
  EXPECT_NEAR(p.joints[1].z, 0.1f, 1e-6f);
  // The knee is above the straight line from the coxa end to the foot.
  const float t = (p.joints[2].z - p.joints[1].z) / (p.joints[3].z - p.joints[1].z);
  const float chord_y = p.joints[1].y + t * (p.joints[3].y - p.joints[1].y);
  EXPECT_GT(p.joints[2].y, chord_y + 0.05f);
}

TEST(LegChain, FollowsTheBodyOrientation) {
  const LegLayout leg = TestLeg();
  LegChainJob job;
  job.layout = &leg;
  // Body rolled upside down (half turn about Z): the hip at +0.2 x goes to -0.2 x.
  job.body_orientation = glm::quat(0, 0, 0, 1);
  job.foot_target = glm::vec3(-0.6f, 0.25f, 0.0f);
  ASSERT_TRUE(job.Run());
  EXPECT_NEAR(job.output.joints[0].x, -0.2f, 1e-6f);
  EXPECT_NEAR(glm::length(job.output.joints[3] - job.foot_target), 0.0f, 1e-5f);
}

TEST(LegChain, OutOfReachIsFlaggedAndFallsShortAlongTheLine) {
  const LegLayout leg = TestLeg();
  LegChainJob job;
  job.layout = &leg;
  job.foot_target = glm::vec3(3.0f, 0, 0);
  ASSERT_TRUE(job.Run());
  EXPECT_FALSE(job.output.reachable);
  EXPECT_LT(job.output.joints[3].x, 0.2f + 0.1f + 0.7f + 1e-5f);
  EXPECT_NEAR(job.output.joints[3].y, 0.0f, 1e-5f);
}

TEST(LegChain, InvalidInputIsRejected) {
  const LegLayout leg = TestLeg();
  LegChainJob job;
  EXPECT_FALSE(job.Validate());  // no layout
  job.layout = &leg;
  job.foot_target = glm::vec3(std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(job.Run());
  job.foot_target = glm::vec3(0.5f, -0.2f, 0);
  job.soften = 0.0f;
  EXPECT_FALSE(job.Run());
}

}  // namespace
}  // namespace skitter::anim
