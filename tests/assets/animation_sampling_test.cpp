#include "skitter/assets/animation_sampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gltf_test_util.hpp"

namespace skitter::assets {
namespace {

using test::GltfBuilder;
using test::kFloat;

AnimationSampler sampler(std::vector<float> times, std::vector<glm::vec4> values,
                         Interpolation interpolation) {
  return AnimationSampler{std::move(times), std::move(values), interpolation};
}

TEST(AnimationSampling, StepHoldsTheLastKeyAtOrBeforeT) {
  const auto s =
      sampler({0, 1, 2}, {{0, 0, 0, 0}, {10, 0, 0, 0}, {20, 0, 0, 0}}, Interpolation::kStep);
  EXPECT_FLOAT_EQ(sample_channel(s, AnimationPath::kTranslation, 0.5f).x, 0.0f);
  EXPECT_FLOAT_EQ(sample_channel(s, AnimationPath::kTranslation, 1.0f).x, 10.0f);
  EXPECT_FLOAT_EQ(sample_channel(s, AnimationPath::kTranslation, 1.99f).x, 10.0f);
  EXPECT_FLOAT_EQ(sample_channel(s, AnimationPath::kTranslation, 5.0f).x, 20.0f);  // clamped
  EXPECT_FLOAT_EQ(sample_channel(s, AnimationPath::kTranslation, -1.0f).x, 0.0f);  // clamped
}

TEST(AnimationSampling, LinearTranslationLerps) {
  const auto s = sampler({0, 2}, {{0, 0, 0, 0}, {4, -2, 8, 0}}, Interpolation::kLinear);
  const glm::vec4 v = sample_channel(s, AnimationPath::kTranslation, 0.5f);  // a quarter of the way
  EXPECT_FLOAT_EQ(v.x, 1.0f);
  EXPECT_FLOAT_EQ(v.y, -0.5f);
  EXPECT_FLOAT_EQ(v.z, 2.0f);
}

TEST(AnimationSampling, LinearRotationSlerpsHalfway) {
  // Identity to 90 degrees about +Z; halfway is 45 degrees: (0, 0, sin 22.5, cos 22.5).
  const float h = std::sqrt(0.5f);
  const auto s = sampler({0, 1}, {{0, 0, 0, 1}, {0, 0, h, h}}, Interpolation::kLinear);
  const glm::vec4 q = sample_channel(s, AnimationPath::kRotation, 0.5f);
  EXPECT_NEAR(q.x, 0.0f, 1e-6f);
  EXPECT_NEAR(q.z, 0.38268343f, 1e-6f);
  EXPECT_NEAR(q.w, 0.92387953f, 1e-6f);
  // Slerp, not nlerp: at a quarter the angle is 22.5 degrees: (0, 0, sin 11.25, cos 11.25).
  const glm::vec4 q4 = sample_channel(s, AnimationPath::kRotation, 0.25f);
  EXPECT_NEAR(q4.z, 0.19509032f, 1e-6f);
  EXPECT_NEAR(q4.w, 0.98078528f, 1e-6f);
}

TEST(AnimationSampling, LinearRotationTakesTheShortestPath) {
  // The second key is -q for 90 degrees about +Z (the same rotation): the halfway rotation is
  // still 45 degrees about +Z, up to sign, not the long way round.
  const float h = std::sqrt(0.5f);
  const auto s = sampler({0, 1}, {{0, 0, 0, 1}, {0, 0, -h, -h}}, Interpolation::kLinear);
  const glm::vec4 q = sample_channel(s, AnimationPath::kRotation, 0.5f);
  const float sign = q.w < 0 ? -1.0f : 1.0f;
  EXPECT_NEAR(sign * q.z, 0.38268343f, 1e-6f);
  EXPECT_NEAR(sign * q.w, 0.92387953f, 1e-6f);
}

TEST(AnimationSampling, CubicSplineMatchesHandWorkedHermite) {
  // Keys at t = 0 and 2 (interval 2), each (in-tangent, value, out-tangent), only x used:
  //   v0 = 0, out0 = 1, v1 = 1, in1 = 0.
  // At t = 1, s = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125
  //   p = 0.5*0 + 2*0.125*1 + 0.5*1 + 2*(-0.125)*0 = 0.75
  const auto s = sampler(
      {0, 2}, {{9, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {9, 0, 0, 0}},
      Interpolation::kCubicSpline);
  EXPECT_NEAR(sample_channel(s, AnimationPath::kTranslation, 1.0f).x, 0.75f, 1e-6f);
  // With in1 = 3 at t = 0.5 (s = 0.25): h10 = 0.140625, h01 = 0.15625, h11 = -0.046875
  //   p = 2*0.140625*1 + 0.15625*1 + 2*(-0.046875)*3 = 0.15625
  const auto s2 = sampler(
      {0, 2}, {{9, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {3, 0, 0, 0}, {1, 0, 0, 0}, {9, 0, 0, 0}},
      Interpolation::kCubicSpline);
  EXPECT_NEAR(sample_channel(s2, AnimationPath::kTranslation, 0.5f).x, 0.15625f, 1e-6f);
  // The ends are the key values, never the tangents (the 9s).
  EXPECT_FLOAT_EQ(sample_channel(s, AnimationPath::kTranslation, 0.0f).x, 0.0f);
  EXPECT_FLOAT_EQ(sample_channel(s, AnimationPath::kTranslation, 3.0f).x, 1.0f);
}

TEST(AnimationSampling, NonFiniteTimeSamplesTheFirstKey) {
  const auto s = sampler({0, 1}, {{3, 0, 0, 0}, {5, 0, 0, 0}}, Interpolation::kLinear);
  EXPECT_FLOAT_EQ(sample_channel(s, AnimationPath::kScale, std::nanf("")).x, 3.0f);
  EXPECT_FLOAT_EQ(
      sample_channel(s, AnimationPath::kScale, std::numeric_limits<float>::infinity()).x, 3.0f);
}

TEST(AnimationSampling, SampleAnimationWritesTheTargetedPathsOfALoadedClip) {
  GltfBuilder b;
  b.add(std::vector<float>{0, 1}, kFloat, "SCALAR");
  b.add(std::vector<float>{0, 0, 0, 2, 4, 6}, kFloat, "VEC3");
  const float h = std::sqrt(0.5f);
  b.add(std::vector<float>{0, 0, 0, 1, 0, 0, h, h}, kFloat, "VEC4");
  b.add(std::vector<float>{1, 1, 1, 3, 3, 3}, kFloat, "VEC3");
  const Model m = test::load_text(b.json(
      R"("nodes":[{"translation":[7,7,7]},{}],"animations":[{"channels":[)"
      R"({"sampler":0,"target":{"node":1,"path":"translation"}},)"
      R"({"sampler":1,"target":{"node":1,"path":"rotation"}},)"
      R"({"sampler":2,"target":{"node":1,"path":"scale"}}],"samplers":[)"
      R"({"input":0,"output":1},{"input":0,"output":2},{"input":0,"output":3,"interpolation":"STEP"}]}])"));
  Pose pose = make_rest_pose(m);
  sample_animation(m, 0, 0.5f, pose);
  EXPECT_EQ(pose.local[0].translation, glm::vec3(7));  // untouched node
  EXPECT_NEAR(pose.local[1].translation.y, 2.0f, 1e-6f);
  EXPECT_NEAR(pose.local[1].rotation.z, 0.38268343f, 1e-6f);
  EXPECT_NEAR(pose.local[1].rotation.w, 0.92387953f, 1e-6f);
  EXPECT_EQ(pose.local[1].scale, glm::vec3(1));  // STEP holds the first key until t = 1
}

TEST(AnimationSampling, BadArgumentsThrow) {
  const Model m = test::load_text(GltfBuilder().json(R"("nodes":[{}])"));
  Pose pose = make_rest_pose(m);
  EXPECT_THROW(sample_animation(m, 0, 0.0f, pose), assets::Error);
  const auto empty = sampler({}, {}, Interpolation::kLinear);
  EXPECT_THROW(sample_channel(empty, AnimationPath::kScale, 0.0f), assets::Error);
}

TEST(AnimationSampling, CesiumManClipMovesJointsWithinItsRange) {
  const Model m = load_gltf(test::shared_models_dir() + "/CesiumMan.gltf");
  Pose a = make_rest_pose(m);
  Pose b = make_rest_pose(m);
  sample_animation(m, 0, 0.0f, a);
  sample_animation(m, 0, 1.0f, b);
  float max_change = 0.0f;
  for (std::size_t i = 0; i < a.local.size(); ++i) {
    max_change = std::max(
        max_change,
        std::abs(glm::dot(a.local[i].rotation, b.local[i].rotation)) < 0.999f ? 1.0f : 0.0f);
    ASSERT_NEAR(glm::length(b.local[i].rotation), 1.0f, 1e-5f);
  }
  EXPECT_EQ(max_change, 1.0f);  // half a walk cycle later some joint has turned
}

}  // namespace
}  // namespace skitter::assets
