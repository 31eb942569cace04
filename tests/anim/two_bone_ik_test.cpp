#include "skitter/anim/two_bone_ik.hpp"
#include "expect_math.hpp"
#include "skitter/core/math.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace {

using skitter::anim::TwoBoneIkJob;

using skitter::core::kPi;

TwoBoneIkJob make_job(glm::vec3 root, float l1, float l2, glm::vec3 target, glm::vec3 pole,
                      float soften = 1.0f) {
  TwoBoneIkJob job;
  job.root_position = root;
  job.upper_length = l1;
  job.lower_length = l2;
  job.target_position = target;
  job.pole_direction = pole;
  job.soften = soften;
  return job;
}

// l1 = l2 = 1, hip at the origin, target at (1, -1, 0) (distance sqrt 2), pole up:
//
//   y
//   ^     knee (1, 0, 0)
//   hip o-----o
//   |         |
//   |         o foot (1, -1, 0)
//
// The right triangle hip-knee-foot has its right angle at the knee.
TEST(TwoBoneIk, RightAngleKneeHandWorked) {
  TwoBoneIkJob job = make_job({0, 0, 0}, 1.0f, 1.0f, {1, -1, 0}, {0, 1, 0}, 0.98f);
  ASSERT_TRUE(job.Validate());
  ASSERT_TRUE(job.Run());
  EXPECT_TRUE(job.reachable);
  EXPECT_VEC3_NEAR(job.mid_position, glm::vec3(1, 0, 0), 1e-5f);
  EXPECT_VEC3_NEAR(job.end_position, glm::vec3(1, -1, 0), 1e-5f);
  EXPECT_NEAR(job.knee_angle(), kPi / 2.0f, 1e-5f);
  EXPECT_VEC3_NEAR(job.upper_direction, glm::vec3(1, 0, 0), 1e-5f);
  EXPECT_VEC3_NEAR(job.lower_direction, glm::vec3(0, -1, 0), 1e-5f);
}

// Same triangle moved and bent the other way: pole down puts the knee at (0, -1, 0) from the hip.
TEST(TwoBoneIk, PoleChoosesKneeSide) {
  const glm::vec3 root(2, 3, -1);
  TwoBoneIkJob job = make_job(root, 1.0f, 1.0f, root + glm::vec3(1, -1, 0), {-1, -1, 0});
  ASSERT_TRUE(job.Run());
  EXPECT_VEC3_NEAR(job.mid_position, root + glm::vec3(0, -1, 0), 1e-5f);
}

// 3-4-5 triangle: l1 = 3, l2 = 4, target at distance 5 along +X, pole +Z. The knee angle is 90
// degrees; the knee sits at 3 * (cos a, 0, sin a) with cos a = 3/5: (1.8, 0, 2.4).
TEST(TwoBoneIk, ThreeFourFiveTriangle) {
  TwoBoneIkJob job = make_job({0, 0, 0}, 3.0f, 4.0f, {5, 0, 0}, {0, 0, 1});
  ASSERT_TRUE(job.Run());
  EXPECT_TRUE(job.reachable);
  EXPECT_VEC3_NEAR(job.mid_position, glm::vec3(1.8f, 0.0f, 2.4f), 1e-5f);
  EXPECT_VEC3_NEAR(job.end_position, glm::vec3(5, 0, 0), 1e-5f);
  EXPECT_NEAR(job.knee_angle(), kPi / 2.0f, 1e-5f);
}

TEST(TwoBoneIk, RandomCasesKeepLengthsPlaneAndLawOfCosines) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_real_distribution<float> length(0.2f, 1.5f);
  int solved = 0;
  for (int i = 0; i < 500; ++i) {
    const glm::vec3 root(unit(rng) * 3, unit(rng) * 3, unit(rng) * 3);
    const float l1 = length(rng);
    const float l2 = length(rng);
    const glm::vec3 dir = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f);
    // Distances strictly inside the reachable range, below the soft zone.
    const float lo = std::abs(l1 - l2), hi = l1 + l2;
    const float d = lo + (0.05f + 0.85f * (unit(rng) * 0.5f + 0.5f)) * (0.98f * hi - lo);
    const glm::vec3 target = root + dir * d;
    const glm::vec3 pole(unit(rng), unit(rng), unit(rng));
    TwoBoneIkJob job = make_job(root, l1, l2, target, pole, 0.98f);
    ASSERT_TRUE(job.Run());
    ++solved;
    EXPECT_TRUE(job.reachable);
    EXPECT_NEAR(glm::length(job.mid_position - root), l1, 1e-5f);
    EXPECT_NEAR(glm::length(job.end_position - job.mid_position), l2, 1e-5f);
    EXPECT_VEC3_NEAR(job.end_position, target, 1e-5f);
    // Law of cosines at the knee: d^2 = l1^2 + l2^2 - 2 l1 l2 cos(knee).
    const float cos_knee = (l1 * l1 + l2 * l2 - d * d) / (2.0f * l1 * l2);
    EXPECT_NEAR(std::cos(job.knee_angle()), cos_knee, 1e-4f);
    // The knee lies in the plane of root, target and pole, on the pole's side of the leg line.
    const glm::vec3 plane_normal = glm::normalize(glm::cross(target - root, pole));
    EXPECT_NEAR(glm::dot(job.mid_position - root, plane_normal), 0.0f, 1e-4f);
    const glm::vec3 side = pole - glm::dot(pole, dir) * dir;
    EXPECT_GE(glm::dot(job.mid_position - root, side), -1e-5f);
  }
  EXPECT_EQ(solved, 500);
}

// Beyond reach: the foot stops on the hip->target line at full extension, the leg straight.
TEST(TwoBoneIk, UnreachableFarTargetStraightensTowardsIt) {
  TwoBoneIkJob job = make_job({0, 0, 0}, 1.0f, 0.5f, {0, 0, 10}, {0, 1, 0}, 1.0f);
  ASSERT_TRUE(job.Run());
  EXPECT_FALSE(job.reachable);
  EXPECT_VEC3_NEAR(job.mid_position, glm::vec3(0, 0, 1), 1e-5f);
  EXPECT_VEC3_NEAR(job.end_position, glm::vec3(0, 0, 1.5f), 1e-5f);
  EXPECT_NEAR(job.knee_angle(), kPi, 1e-3f);
}

// With soften = 0.9 and L = 2 the soft zone starts at 1.8 (width 0.2). A target at 1.9 is eased
// to 1.8 + 0.2 * (1 - exp(-0.5)); far away the foot approaches, but never passes, full reach.
TEST(TwoBoneIk, SoftReachEasesTheDistance) {
  const float soft_start = 1.8f, width = 0.2f;
  TwoBoneIkJob job = make_job({0, 0, 0}, 1.0f, 1.0f, {1.9f, 0, 0}, {0, 1, 0}, 0.9f);
  ASSERT_TRUE(job.Run());
  EXPECT_TRUE(job.reachable);
  const float eased = soft_start + width * (1.0f - std::exp(-0.1f / width));
  EXPECT_VEC3_NEAR(job.end_position, glm::vec3(eased, 0, 0), 1e-5f);
  EXPECT_LT(job.knee_angle(), kPi - 0.01f);  // still bent

  // Documented bound: at exactly full reach the shortfall is width / e.
  job.target_position = {2.0f, 0, 0};
  ASSERT_TRUE(job.Run());
  EXPECT_NEAR(2.0f - job.end_position.x, width / std::exp(1.0f), 1e-5f);

  job.target_position = {50.0f, 0, 0};
  ASSERT_TRUE(job.Run());
  EXPECT_FALSE(job.reachable);
  EXPECT_LE(job.end_position.x, 2.0f);
  EXPECT_NEAR(job.end_position.x, 2.0f, 1e-5f);

  // Below the soft zone the target is met exactly.
  job.target_position = {1.7f, 0, 0};
  ASSERT_TRUE(job.Run());
  EXPECT_VEC3_NEAR(job.end_position, glm::vec3(1.7f, 0, 0), 1e-5f);
}

// Soft reach is continuous: a small target motion across the soft-zone start moves the foot by
// about as much, and the knee angle never jumps.
TEST(TwoBoneIk, SoftReachIsContinuous) {
  TwoBoneIkJob job = make_job({0, 0, 0}, 1.0f, 1.0f, {0, 0, 0}, {0, 1, 0}, 0.95f);
  float previous_angle = -1.0f;
  for (int i = 0; i <= 400; ++i) {
    job.target_position = {1.5f + 0.0025f * i, 0, 0};
    ASSERT_TRUE(job.Run());
    if (previous_angle >= 0.0f) {
      EXPECT_LT(std::abs(job.knee_angle() - previous_angle), 0.05f);
    }
    previous_angle = job.knee_angle();
  }
}

// Too close: l1 = 1, l2 = 0.4 can bring the foot no nearer than 0.6. The leg folds flat, the foot
// at 0.6 along the line to the target, the knee at 1.0 along it.
TEST(TwoBoneIk, UnreachableNearTargetFoldsTheLeg) {
  TwoBoneIkJob job = make_job({0, 0, 0}, 1.0f, 0.4f, {0.2f, 0, 0}, {0, 1, 0});
  ASSERT_TRUE(job.Run());
  EXPECT_FALSE(job.reachable);
  EXPECT_VEC3_NEAR(job.end_position, glm::vec3(0.6f, 0, 0), 1e-5f);
  EXPECT_VEC3_NEAR(job.mid_position, glm::vec3(1.0f, 0, 0), 1e-5f);
  EXPECT_NEAR(job.knee_angle(), 0.0f, 1e-3f);
}

// Target on the hip with equal bones: the foot folds back onto the hip and the knee goes straight
// along the pole (the fallback leg line is perpendicular to the pole).
TEST(TwoBoneIk, TargetAtRootFoldsAlongThePole) {
  TwoBoneIkJob job = make_job({1, 1, 1}, 0.5f, 0.5f, {1, 1, 1}, {0, 2, 0});
  ASSERT_TRUE(job.Run());
  EXPECT_TRUE(job.reachable);
  EXPECT_VEC3_NEAR(job.end_position, glm::vec3(1, 1, 1), 1e-5f);
  EXPECT_VEC3_NEAR(job.mid_position, glm::vec3(1, 1.5f, 1), 1e-5f);
}

// Pole parallel to the leg line: the documented fallback is the world axis least aligned with the
// line. Line along +Y: X and Z tie, X wins. For the 1-1-sqrt2 leg the knee is sqrt(1/2) along the
// line and sqrt(1/2) off it: (0.7071, 0.7071, 0).
TEST(TwoBoneIk, PoleParallelToLegUsesDocumentedFallback) {
  const float h = std::sqrt(0.5f);
  TwoBoneIkJob job = make_job({0, 0, 0}, 1.0f, 1.0f, {0, std::sqrt(2.0f), 0}, {0, 1, 0});
  ASSERT_TRUE(job.Run());
  EXPECT_VEC3_NEAR(job.mid_position, glm::vec3(h, h, 0), 1e-5f);
  // Line along +X: Y and Z tie, Y wins.
  job.target_position = {std::sqrt(2.0f), 0, 0};
  job.pole_direction = {-3, 0, 0};
  ASSERT_TRUE(job.Run());
  EXPECT_VEC3_NEAR(job.mid_position, glm::vec3(h, h, 0), 1e-5f);
}

TEST(TwoBoneIk, LengthsFromPose) {
  TwoBoneIkJob job;
  job.root_position = {1, 0, 0};
  job.set_lengths_from_pose({1, 3, 0}, {1, 3, 4});
  EXPECT_FLOAT_EQ(job.upper_length, 3.0f);
  EXPECT_FLOAT_EQ(job.lower_length, 4.0f);
}

TEST(TwoBoneIk, InvalidInputsFailAndWriteNothing) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const TwoBoneIkJob good = make_job({0, 0, 0}, 1.0f, 1.0f, {1, -1, 0}, {0, 1, 0}, 0.98f);
  ASSERT_TRUE(good.Validate());

  std::vector<TwoBoneIkJob> bad(14, good);
  bad[0].root_position.x = nan;
  bad[1].target_position.y = inf;
  bad[2].pole_direction.z = nan;
  bad[3].pole_direction = {0, 0, 0};
  bad[4].upper_length = 0.0f;
  bad[5].lower_length = -1.0f;
  bad[6].upper_length = nan;
  bad[7].lower_length = inf;
  bad[8].soften = 0.0f;
  bad[9].soften = 1.5f;
  bad[10].soften = nan;
  bad[11].target_position = {2e6f, 0, 0};
  bad[12].root_position = {0, -2e6f, 0};
  bad[13].upper_length = 2e6f;
  for (std::size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE(i);
    TwoBoneIkJob job = bad[i];
    job.mid_position = {7, 7, 7};
    job.end_position = {8, 8, 8};
    job.reachable = true;
    EXPECT_FALSE(job.Validate());
    EXPECT_FALSE(job.Run());
    EXPECT_EQ(job.mid_position, glm::vec3(7, 7, 7));
    EXPECT_EQ(job.end_position, glm::vec3(8, 8, 8));
    EXPECT_TRUE(job.reachable);
  }
}

}  // namespace
