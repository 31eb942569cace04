#include "skitter/anim/fabrik.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "expect_math.hpp"
#include "skitter/anim/two_bone_ik.hpp"

namespace {

using skitter::anim::FabrikJob;

std::vector<float> lengths_of(const std::vector<glm::vec3>& joints) {
  std::vector<float> lengths;
  for (std::size_t i = 0; i + 1 < joints.size(); ++i) {
    lengths.push_back(glm::length(joints[i + 1] - joints[i]));
  }
  return lengths;
}

// A 4-bone chain bent like a spider leg: hip, coxa, femur, tibia, tarsus.
std::vector<glm::vec3> bent_chain() {
  return {{0, 0, 0}, {0.3f, 0.1f, 0}, {0.6f, 0.4f, 0.05f}, {0.9f, 0.1f, 0.1f}, {1.0f, -0.3f, 0.1f}};
}

TEST(Fabrik, ReachesReachableTargetAndKeepsLengths) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<glm::vec3> joints = bent_chain();
    const std::vector<float> before = lengths_of(joints);
    float total = 0.0f;
    for (float l : before) total += l;
    const glm::vec3 dir = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f);
    const float distance = (0.3f + 0.6f * (unit(rng) * 0.5f + 0.5f)) * total;
    FabrikJob job;
    job.joints = joints;
    job.target = dir * distance;
    job.max_iterations = 200;
    job.tolerance = 1e-4f;
    if (trial % 2 == 1) job.pole_direction = {0, 1, 0};
    ASSERT_TRUE(job.Run());
    EXPECT_TRUE(job.reached);
    EXPECT_LE(job.final_error, 1e-4f);
    EXPECT_NEAR(glm::length(joints.back() - job.target), job.final_error, 1e-6f);
    EXPECT_GE(job.iterations, 1);
    EXPECT_LE(job.iterations, 200);
    EXPECT_VEC3_NEAR(joints[0], glm::vec3(0, 0, 0), 0.0f);  // root fixed
    const std::vector<float> after = lengths_of(joints);
    for (std::size_t i = 0; i < before.size(); ++i) {
      EXPECT_NEAR(after[i], before[i], 1e-5f);
    }
  }
}

// Out of reach: the chain lies straight along the root->target line, joint k at the sum of the
// first k lengths. Lengths 1, 2, 3 (total 6) from the root (1, 1, 1), target 10 away along
// (0, 0.6, 0.8).
TEST(Fabrik, UnreachableTargetGivesStraightChain) {
  std::vector<glm::vec3> joints = {{1, 1, 1}, {2, 1, 1}, {2, 3, 1}, {5, 3, 1}};
  const glm::vec3 dir(0, 0.6f, 0.8f);
  FabrikJob job;
  job.joints = joints;
  job.target = glm::vec3(1, 1, 1) + 10.0f * dir;
  ASSERT_TRUE(job.Run());
  EXPECT_FALSE(job.reached);
  EXPECT_EQ(job.iterations, 0);
  EXPECT_NEAR(job.final_error, 4.0f, 1e-5f);
  EXPECT_VEC3_NEAR(joints[1], glm::vec3(1, 1, 1) + 1.0f * dir, 1e-5f);
  EXPECT_VEC3_NEAR(joints[2], glm::vec3(1, 1, 1) + 3.0f * dir, 1e-5f);
  EXPECT_VEC3_NEAR(joints[3], glm::vec3(1, 1, 1) + 6.0f * dir, 1e-5f);
}

// The same answer with lengths given explicitly and a pose that does not match them.
TEST(Fabrik, ExplicitLengthsOverrideThePose) {
  std::vector<glm::vec3> joints = {{0, 0, 0}, {0.1f, 0, 0}, {0.1f, 0.1f, 0}};
  const std::array<float, 2> lengths = {1.0f, 2.0f};
  FabrikJob job;
  job.joints = joints;
  job.bone_lengths = lengths;
  job.target = {0, 0, 5};
  ASSERT_TRUE(job.Run());
  EXPECT_VEC3_NEAR(joints[1], glm::vec3(0, 0, 1), 1e-5f);
  EXPECT_VEC3_NEAR(joints[2], glm::vec3(0, 0, 3), 1e-5f);

  // Reachable with explicit lengths: the solved pose takes the given lengths.
  job.target = {1.5f, 0.5f, 0.5f};
  ASSERT_TRUE(job.Run());
  EXPECT_TRUE(job.reached);
  EXPECT_NEAR(glm::length(joints[1] - joints[0]), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(joints[2] - joints[1]), 2.0f, 1e-5f);
}

// Two bones with a pole: the knee must be where the analytic solution puts it. Hand-worked (see
// two_bone_ik_test): l1 = l2 = 1, target (1, -1, 0), pole up -> knee (1, 0, 0). The start pose
// bends the other way round (knee below and behind), so the pole has real work to do.
TEST(Fabrik, TwoBoneChainMatchesAnalyticSolution) {
  std::vector<glm::vec3> joints = {{0, 0, 0}, {0, -1, 0}, {0, -1, 1}};
  FabrikJob job;
  job.joints = joints;
  job.target = {1, -1, 0};
  job.pole_direction = {0, 1, 0};
  job.max_iterations = 500;
  job.tolerance = 1e-6f;
  ASSERT_TRUE(job.Run());
  EXPECT_TRUE(job.reached);
  EXPECT_VEC3_NEAR(joints[1], glm::vec3(1, 0, 0), 1e-3f);
  EXPECT_VEC3_NEAR(joints[2], glm::vec3(1, -1, 0), 1e-5f);

  // And against the analytic job on random cases.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  int compared = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const float l1 = 0.5f + 0.5f * (unit(rng) + 1.0f), l2 = 0.5f + 0.5f * (unit(rng) + 1.0f);
    const glm::vec3 knee_dir = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f);
    const glm::vec3 foot_dir = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f);
    std::vector<glm::vec3> chain = {{0, 0, 0}, l1 * knee_dir, l1 * knee_dir + l2 * foot_dir};
    const glm::vec3 target_dir = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f);
    const float lo = std::abs(l1 - l2), hi = l1 + l2;
    const glm::vec3 target = target_dir * (lo + (0.2f + 0.3f * (unit(rng) + 1.0f)) * (hi - lo));
    const glm::vec3 pole(unit(rng), unit(rng), unit(rng));

    FabrikJob fabrik;
    fabrik.joints = chain;
    fabrik.target = target;
    fabrik.pole_direction = pole;
    fabrik.max_iterations = 2000;
    fabrik.tolerance = 1e-6f;
    ASSERT_TRUE(fabrik.Run());
    if (!fabrik.reached) continue;  // very slow convergence near a fold: not the point here

    skitter::anim::TwoBoneIkJob analytic;
    analytic.upper_length = l1;
    analytic.lower_length = l2;
    analytic.target_position = target;
    analytic.pole_direction = pole;
    analytic.soften = 1.0f;
    ASSERT_TRUE(analytic.Run());
    SCOPED_TRACE(trial);
    EXPECT_VEC3_NEAR(chain[1], analytic.mid_position, 2e-3f);
    ++compared;
  }
  EXPECT_GE(compared, 45);
}

// A straight chain aimed along the target line, target closer than full reach:
//
//   start:  0----1----2----3        solved (pole +Y):     1----2
//                     ^ target                            /      \   (bent up)
//                                                        0        3 = target (x = 2)
//
// FABRIK alone keeps collinear joints on their line; with a pole (+Y) the chain must bend up.
TEST(Fabrik, StraightStartBendsTowardsThePole) {
  std::vector<glm::vec3> joints = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  FabrikJob job;
  job.joints = joints;
  job.target = {2, 0, 0};
  job.pole_direction = {0, 1, 0};
  job.max_iterations = 200;
  ASSERT_TRUE(job.Run());
  EXPECT_TRUE(job.reached);
  EXPECT_VEC3_NEAR(joints[3], glm::vec3(2, 0, 0), 1e-4f);
  EXPECT_GT(joints[1].y, 0.1f);
  EXPECT_GT(joints[2].y, 0.1f);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(glm::length(joints[i + 1] - joints[i]), 1.0f, 1e-5f);
    EXPECT_NEAR(joints[i].z, 0.0f, 1e-5f);  // stays in the plane of the chain and the pole
  }
}

// A chain already on the target stays put (no pole).
TEST(Fabrik, SolvedPoseIsKept) {
  std::vector<glm::vec3> joints = bent_chain();
  const std::vector<glm::vec3> start = joints;
  FabrikJob job;
  job.joints = joints;
  job.target = start.back();
  ASSERT_TRUE(job.Run());
  EXPECT_TRUE(job.reached);
  for (std::size_t i = 0; i < joints.size(); ++i) EXPECT_VEC3_NEAR(joints[i], start[i], 1e-5f);
}

// Target on the root: a 1-1 chain folds back on itself, lengths kept, no NaN.
TEST(Fabrik, TargetAtRootIsFinite) {
  std::vector<glm::vec3> joints = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  FabrikJob job;
  job.joints = joints;
  job.target = {0, 0, 0};
  ASSERT_TRUE(job.Run());
  for (const glm::vec3& j : joints) {
    EXPECT_TRUE(std::isfinite(j.x + j.y + j.z));
  }
  EXPECT_NEAR(glm::length(joints[1] - joints[0]), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(joints[2] - joints[1]), 1.0f, 1e-5f);
  EXPECT_TRUE(job.reached);
}

TEST(Fabrik, InvalidInputsFailAndTouchNothing) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<glm::vec3> good_pose = bent_chain();
  const std::array<float, 3> wrong_count = {1, 1, 1};
  const std::array<float, 4> zero_length = {1, 0, 1, 1};
  const std::array<float, 4> nan_length = {1, nan, 1, 1};

  std::vector<glm::vec3> pose;
  const auto check = [&](const char* what, auto&& spoil) {
    SCOPED_TRACE(what);
    pose = good_pose;
    FabrikJob job;
    job.joints = pose;
    job.target = {0.5f, 0, 0};
    job.iterations = 77;
    ASSERT_TRUE(job.Validate());
    spoil(job);
    const std::vector<glm::vec3> before = pose;
    EXPECT_FALSE(job.Validate());
    EXPECT_FALSE(job.Run());
    EXPECT_EQ(job.iterations, 77);
    // Bytewise: a NaN joint must stay the same NaN.
    EXPECT_EQ(std::memcmp(pose.data(), before.data(), pose.size() * sizeof(glm::vec3)), 0);
  };
  check("no joints", [&](FabrikJob& j) { j.joints = {}; });
  check("one joint", [&](FabrikJob& j) { j.joints = std::span<glm::vec3>(pose.data(), 1); });
  check("NaN joint", [&](FabrikJob&) { pose[2].y = nan; });
  check("huge joint", [&](FabrikJob&) { pose[1].x = 5e6f; });
  check("coincident joints", [&](FabrikJob&) { pose[2] = pose[1]; });
  check("NaN target", [&](FabrikJob& j) { j.target.z = nan; });
  check("NaN pole", [&](FabrikJob& j) { j.pole_direction.x = nan; });
  check("zero iterations", [&](FabrikJob& j) { j.max_iterations = 0; });
  check("zero tolerance", [&](FabrikJob& j) { j.tolerance = 0.0f; });
  check("NaN tolerance", [&](FabrikJob& j) { j.tolerance = nan; });
  check("length count", [&](FabrikJob& j) { j.bone_lengths = wrong_count; });
  check("zero length", [&](FabrikJob& j) { j.bone_lengths = zero_length; });
  check("NaN length", [&](FabrikJob& j) { j.bone_lengths = nan_length; });

  // More joints than the fixed pose-length array holds, without explicit lengths.
  std::vector<glm::vec3> long_chain(FabrikJob::kMaxPoseJoints + 1);
  for (std::size_t i = 0; i < long_chain.size(); ++i) long_chain[i] = {float(i), 0, 0};
  FabrikJob job;
  job.joints = long_chain;
  job.target = {3, 3, 0};
  EXPECT_FALSE(job.Validate());
  EXPECT_FALSE(job.Run());
  // ...which is fine with explicit lengths.
  std::vector<float> ones(long_chain.size() - 1, 1.0f);
  job.bone_lengths = ones;
  EXPECT_TRUE(job.Run());
  EXPECT_TRUE(job.reached);
}

}  // namespace
