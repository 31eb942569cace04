#include "skitter/anim/spider.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <limits>

#include "skitter/core/math.hpp"
#include "skitter/physics/terrain.hpp"

namespace skitter::anim {
namespace {

using skitter::core::kPi;

physics::MeshCollider FlatGround() {
  return physics::MeshCollider(physics::Heightfield(physics::TerrainDesc::flat()).to_mesh());
}

// A 40 m square plane y = slope * x, as two triangles.
physics::MeshCollider SlopedPlane(float slope) {
  physics::TriangleMesh mesh;
  const float h = 20.0f;
  mesh.positions = {glm::vec3(-h, -slope * h, -h), glm::vec3(h, slope * h, -h),
                    glm::vec3(h, slope * h, h), glm::vec3(-h, -slope * h, h)};
  mesh.indices = {0, 2, 1, 0, 3, 2};  // counter-clockwise seen from above
  return physics::MeshCollider(mesh);
}

// Checks the gait rules and planted-foot stillness on every step, independently of the spider's
// own bookkeeping: it tracks touchdowns itself from the airborne flags.
struct GaitWatch {
  explicit GaitWatch(const Spider& s) {
    for (int i = 0; i < s.config().leg_count; ++i) {
      was_airborne[i] = s.legs()[i].airborne();
      touchdown[i] = s.pose().legs[i].foot();
    }
  }
  void check(const Spider& s) {
    const int n = s.config().leg_count;
    int airborne = 0;
    for (int i = 0; i < n; ++i) {
      const bool up = s.legs()[i].airborne();
      airborne += up ? 1 : 0;
      if (!up) {
        if (was_airborne[i]) touchdown[i] = s.pose().legs[i].foot();
        max_slide = std::max(max_slide, glm::length(s.pose().legs[i].foot() - touchdown[i]));
      }
      if (was_airborne[i] && !up) ++touchdowns[i];
      was_airborne[i] = up;
      // Neighbours: same side front/back, and the pair partner.
      for (const int j : {i - 2, i + 2, i ^ 1}) {
        if (j >= 0 && j < n && up && s.legs()[j].airborne()) neighbour_overlap = true;
      }
    }
    max_airborne = std::max(max_airborne, airborne);
  }
  std::array<bool, kMaxLegs> was_airborne{};
  std::array<glm::vec3, kMaxLegs> touchdown{};
  std::array<int, kMaxLegs> touchdowns{};
  float max_slide = 0.0f;
  int max_airborne = 0;
  bool neighbour_overlap = false;
};

TEST(Spider, StandsAtRestHeightWithFeetOnTheirHomePoints) {
  const auto ground = FlatGround();
  const Spider spider(default_spider_config(4), ground, glm::vec3(1, 5, 2), 0.0f);
  EXPECT_NEAR(spider.body().position().y, spider.config().rest_height, 1e-6f);
  EXPECT_NEAR(spider.body().position().x, 1.0f, 1e-6f);
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 home = spider.home_point(i);
    EXPECT_NEAR(home.y, 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(spider.legs()[i].planted_at - home), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(spider.pose().legs[i].foot() - home), 0.0f, 1e-4f)
        << "IK reaches the foot";
  }
}

class SpiderWalk : public ::testing::TestWithParam<int> {};

TEST_P(SpiderWalk, WalksForwardWithoutSlidingOrBreakingTheGait) {
  const auto ground = FlatGround();
  Spider spider(default_spider_config(GetParam()), ground, glm::vec3(0), kPi / 2);  // facing +X
  GaitWatch watch(spider);
  spider.set_input(SpiderInput{1, 0, 0, false});
  const float dt = 1.0f / 60.0f;
  for (int i = 0; i < 600; ++i) {
    spider.step(dt);
    watch.check(spider);
  }
  EXPECT_LE(watch.max_airborne, GetParam() / 2);
  EXPECT_FALSE(watch.neighbour_overlap);
  EXPECT_LT(watch.max_slide, 1e-4f) << "planted feet stay put in world space";
  for (int i = 0; i < GetParam(); ++i) EXPECT_GE(watch.touchdowns[i], 10) << "leg " << i;
  // 10 s at 0.8 m/s: the target is 8 m out; the body trails by the dynamics' lag
  // (k1 - k3) v = (zeta / (pi f) - r zeta / (2 pi f)) v = 0.127 m at the thesis's neutral set.
  EXPECT_NEAR(spider.body().position().x, 8.0f - 0.127f, 0.01f);
  EXPECT_NEAR(spider.body().position().z, 0.0f, 1e-3f);
  EXPECT_TRUE(spider.finite());
}

INSTANTIATE_TEST_SUITE_P(LegCounts, SpiderWalk, ::testing::Values(4, 6, 8));

TEST(Spider, LegsReturnToRestWhenTheBodyStops) {
  const auto ground = FlatGround();
  Spider spider(default_spider_config(4), ground, glm::vec3(0), 0.0f);
  spider.set_input(SpiderInput{1, 0, 0.3f, false});
  for (int i = 0; i < 150; ++i) spider.step(0.02f);
  spider.set_input(SpiderInput{});
  for (int i = 0; i < 500; ++i) spider.step(0.02f);
  EXPECT_EQ(spider.airborne_count(), 0);
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 home = spider.home_point(i);
    const glm::vec3 foot = spider.legs()[i].planted_at;
    EXPECT_LE(glm::length(glm::vec2(foot.x - home.x, foot.z - home.z)),
              spider.config().gait.rest_tolerance + 1e-4f)
        << "leg " << i;
  }
  EXPECT_LT(glm::length(spider.body_velocity()), 1e-3f);
}

TEST(Spider, BodyTiltsToASlopeAndKeepsRestHeightAboveIt) {
  const float slope = 0.25f;
  const auto ground = SlopedPlane(slope);
  Spider spider(default_spider_config(4), ground, glm::vec3(0), 0.0f);
  for (int i = 0; i < 400; ++i) spider.step(0.02f);
  const glm::vec3 n = glm::normalize(glm::vec3(-slope, 1, 0));
  const glm::vec3 up = spider.body().up();
  EXPECT_NEAR(glm::dot(up, n), 1.0f, 1e-4f);
  // Height above the plane y = slope x along its normal: dot(p - (x, slope x, z), n).
  const glm::vec3 p = spider.body().position();
  EXPECT_NEAR(glm::dot(p - glm::vec3(p.x, slope * p.x, p.z), n), spider.config().rest_height,
              2e-3f);
}

TEST(Spider, ClimbsAStaircaseAndEndsRestHeightAboveTheTopTread) {
  physics::TerrainDesc desc = physics::TerrainDesc::steps(1);
  ASSERT_EQ(desc.staircases.size(), 1u);
  const physics::StepsDesc stairs = desc.staircases[0];
  const auto ground = physics::MeshCollider(physics::Heightfield(desc).to_mesh());
  const float start_x = stairs.position.x - 2.0f;
  Spider spider(default_spider_config(6), ground, glm::vec3(start_x, 0, 0), kPi / 2);
  GaitWatch watch(spider);
  // Walk up to 3 m past the top riser, then stand.
  const float top_x = stairs.position.x + stairs.step_depth * static_cast<float>(stairs.count - 1);
  const float stop_x = top_x + 3.0f;
  const float dt = 0.02f;
  for (int i = 0; i < 5000 && spider.controller().target_position().x < stop_x; ++i) {
    spider.set_input(SpiderInput{1, 0, 0, false});
    spider.step(dt);
    watch.check(spider);
  }
  spider.set_input(SpiderInput{});
  for (int i = 0; i < 300; ++i) {
    spider.step(dt);
    watch.check(spider);
  }
  const float top_height = stairs.step_height * static_cast<float>(stairs.count);
  EXPECT_NEAR(spider.body().position().y, top_height + spider.config().rest_height, 0.01f);
  EXPECT_LT(watch.max_slide, 1e-4f);
  EXPECT_FALSE(watch.neighbour_overlap);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(spider.legs()[i].planted_at.y, top_height, 1e-3f);
}

TEST(Spider, SameMotionAtThirtyAndTwoHundredFortyHertz) {
  const auto ground = FlatGround();
  Spider slow(default_spider_config(4), ground, glm::vec3(0), 0.0f);
  Spider fast(default_spider_config(4), ground, glm::vec3(0), 0.0f);
  const SpiderInput input{1, 0, 0.5f, false};
  slow.set_input(input);
  fast.set_input(input);
  for (int i = 0; i < 60; ++i) slow.step(1.0f / 30.0f);
  for (int i = 0; i < 480; ++i) fast.step(1.0f / 240.0f);
  // The target moves along the same arc; the exact dynamics give the same body at any rate. What
  // differs is the piecewise-linear sampling of the curved target path (chord error).
  EXPECT_NEAR(glm::length(slow.body().position() - fast.body().position()), 0.0f, 2e-3f);
}

TEST(Spider, IdenticalRunsGiveIdenticalState) {
  const auto ground =
      physics::MeshCollider(physics::Heightfield(physics::TerrainDesc::hills(7)).to_mesh());
  auto run = [&] {
    Spider s(default_spider_config(8), ground, glm::vec3(0), 0.3f);
    for (int i = 0; i < 300; ++i) {
      s.set_input(SpiderInput{1, (i / 50) % 2 ? 0.5f : -0.5f, 0.2f, i > 150});
      s.step(0.02f);
    }
    core::StateHash h;
    s.hash_state(h);
    return h.value();
  };
  EXPECT_EQ(run(), run());
}

TEST(Spider, BadStepsAndInputsLeaveAFiniteState) {
  const auto ground = FlatGround();
  Spider spider(default_spider_config(4), ground, glm::vec3(0), 0.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  spider.step(nan);
  spider.step(-1.0f);
  spider.step(0.0f);
  spider.set_input(SpiderInput{nan, nan, nan, false});
  for (int i = 0; i < 50; ++i) spider.step(0.02f);
  EXPECT_TRUE(spider.finite());
  EXPECT_THROW(spider.set_dynamics(DynamicsParams{-1, 0.5f, 1}, DynamicsParams{}, DynamicsParams{}),
               anim::Error);
  StepSettings bad = spider.config().step;
  bad.threshold = nan;
  EXPECT_THROW(spider.set_step_settings(bad), anim::Error);
  EXPECT_TRUE(std::isfinite(spider.config().step.threshold));
}

TEST(Spider, WalkingOffTheTerrainKeepsFeetWhereTheyLastFoundGround) {
  // A 4 m square plane: walk 8 m off its edge.
  physics::TriangleMesh mesh;
  mesh.positions = {glm::vec3(-2, 0, -2), glm::vec3(2, 0, -2), glm::vec3(2, 0, 2),
                    glm::vec3(-2, 0, 2)};
  mesh.indices = {0, 2, 1, 0, 3, 2};
  const physics::MeshCollider ground(mesh);
  Spider spider(default_spider_config(4), ground, glm::vec3(0), kPi / 2);
  spider.set_input(SpiderInput{1, 0, 0, false});
  for (int i = 0; i < 500; ++i) spider.step(0.02f);
  EXPECT_TRUE(spider.finite());
  for (int i = 0; i < 4; ++i) EXPECT_LE(spider.legs()[i].planted_at.x, 2.0f + 1e-4f);
}

}  // namespace
}  // namespace skitter::anim
