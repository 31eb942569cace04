#include "skitter/assets/model.hpp"

#include <gtest/gtest.h>

namespace skitter::assets {
namespace {

TEST(Trs, MatrixAppliesScaleThenRotationThenTranslation) {
  // Scale 2, then 90 degrees about +Z, then move by (1, 2, 3): (1,0,0) -> (2,0,0) -> (0,2,0)
  // -> (1,4,3).
  Trs trs;
  trs.translation = {1, 2, 3};
  trs.rotation = glm::quat(0.70710678f, 0, 0, 0.70710678f);
  trs.scale = glm::vec3(2);
  const glm::vec4 p = trs.to_matrix() * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 1.0f, 1e-6f);
  EXPECT_NEAR(p.y, 4.0f, 1e-6f);
  EXPECT_NEAR(p.z, 3.0f, 1e-6f);
}

TEST(Trs, DefaultIsIdentity) {
  EXPECT_EQ(Trs{}.to_matrix(), glm::mat4(1.0f));
}

TEST(Model, FindNodeByName) {
  Model m;
  m.nodes.resize(3);
  m.nodes[1].name = "hip";
  m.nodes[2].name = "hip";
  EXPECT_EQ(m.find_node("hip"), 1);
  EXPECT_EQ(m.find_node("knee"), -1);
}

TEST(Animation, DurationIsEndMinusStart) {
  Animation a;
  a.start_time = 0.5f;
  a.end_time = 2.0f;
  EXPECT_FLOAT_EQ(a.duration(), 1.5f);
}

TEST(Primitive, SkinnedNeedsJointsAndWeights) {
  Primitive p;
  EXPECT_FALSE(p.is_skinned());
  p.joints.resize(1);
  EXPECT_FALSE(p.is_skinned());
  p.weights.resize(1);
  EXPECT_TRUE(p.is_skinned());
}

}  // namespace
}  // namespace skitter::assets
