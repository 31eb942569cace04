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
  leg.coxa_length = 0.1f;
  leg.femur_length = 0.3f;
  leg.tibia_length = 0.4f;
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
  EXPECT_NEAR(glm::length(p.foot - job.foot_target), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(p.coxa_end - p.hip), 0.1f, 1e-6f);
  EXPECT_NEAR(glm::length(p.knee - p.coxa_end), 0.3f, 1e-5f);
  EXPECT_NEAR(glm::length(p.foot - p.knee), 0.4f, 1e-5f);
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
  EXPECT_NEAR(p.coxa_end.y, 0.0f, 1e-6f);
  EXPECT_NEAR(p.coxa_end.x, 0.2f, 1e-6f);
  EXPECT_NEAR(p.coxa_end.z, 0.1f, 1e-6f);
  // The knee is above the straight line from the coxa end to the foot.
  const float t = (p.knee.z - p.coxa_end.z) / (p.foot.z - p.coxa_end.z);
  const float chord_y = p.coxa_end.y + t * (p.foot.y - p.coxa_end.y);
  EXPECT_GT(p.knee.y, chord_y + 0.05f);
}

TEST(LegChain, FollowsTheBodyOrientation) {
  const LegLayout leg = TestLeg();
  LegChainJob job;
  job.layout = &leg;
  // Body rolled upside down (half turn about Z): the hip at +0.2 x goes to -0.2 x.
  job.body_orientation = glm::quat(0, 0, 0, 1);
  job.foot_target = glm::vec3(-0.6f, 0.25f, 0.0f);
  ASSERT_TRUE(job.Run());
  EXPECT_NEAR(job.output.hip.x, -0.2f, 1e-6f);
  EXPECT_NEAR(glm::length(job.output.foot - job.foot_target), 0.0f, 1e-5f);
}

TEST(LegChain, OutOfReachIsFlaggedAndFallsShortAlongTheLine) {
  const LegLayout leg = TestLeg();
  LegChainJob job;
  job.layout = &leg;
  job.foot_target = glm::vec3(3.0f, 0, 0);
  ASSERT_TRUE(job.Run());
  EXPECT_FALSE(job.output.reachable);
  EXPECT_LT(job.output.foot.x, 0.2f + 0.1f + 0.7f + 1e-5f);
  EXPECT_NEAR(job.output.foot.y, 0.0f, 1e-5f);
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
