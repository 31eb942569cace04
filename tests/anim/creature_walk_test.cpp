// Creatures other than the built-in spiders: any leg count from 2 to 16, odd counts, asymmetric
// layouts, and legs of 2 to 5 bones, walked over hills through the locomotion systems. Each step
// checks the gait's rules from the outside (who is airborne, against the ring of the hips), and
// planted feet are checked for sliding from the solved tips.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "skitter/anim/spider.hpp"
#include "skitter/core/math.hpp"
#include "skitter/physics/terrain.hpp"

namespace skitter::anim {
namespace {

const physics::MeshCollider& hills() {
  static const physics::MeshCollider ground(
      physics::Heightfield(physics::TerrainDesc::hills(7)).to_mesh());
  return ground;
}

// n legs around the body at the given angles (degrees from forward, towards +X = left), with
// `bones` bones each: a coxa and then equal thirds of the spider's femur + tibia.
SpiderConfig ring_creature(int n, int bones, float angle_offset_deg = 0.0f, bool uneven = false) {
  SpiderConfig c = default_spider_config(4);
  c.leg_count = n;
  for (int i = 0; i < n; ++i) {
    float a = 360.0f * (static_cast<float>(i) + 0.5f) / static_cast<float>(n) + angle_offset_deg;
    if (uneven) a += 12.0f * std::sin(1.7f * static_cast<float>(i));
    const float r = a * core::kPi / 180.0f;
    const glm::vec3 out(std::sin(r), 0.0f, std::cos(r));
    LegLayout& leg = c.legs[static_cast<std::size_t>(i)];
    leg = LegLayout{};
    leg.hip_local = out * c.body_radius;
    leg.home_local = out * 0.5f - glm::vec3(0.0f, c.rest_height, 0.0f);
    leg.bone_count = bones;
    if (bones == 2) {
      leg.bone_lengths = {0.36f, 0.40f, 0.0f, 0.0f, 0.0f};
    } else {
      leg.bone_lengths = {0.08f, 0.0f, 0.0f, 0.0f, 0.0f};
      for (int b = 1; b < bones; ++b) {
        leg.bone_lengths[static_cast<std::size_t>(b)] = 0.74f / static_cast<float>(bones - 1);
      }
    }
  }
  return c;
}

struct WalkReport {
  int max_airborne = 0;
  int neighbour_overlaps = 0;
  int group_overlaps = 0;
  float max_slide = 0.0f;
  float distance = 0.0f;
  std::uint32_t steps = 0;
  bool finite = true;
};

WalkReport walk(const SpiderConfig& config, float turn, float seconds = 12.0f) {
  Spider spider(config, hills(), glm::vec3(1.0f, 0.0f, -2.0f), 0.3f);
  spider.set_input(SpiderInput{1.0f, 0.0f, turn, false});
  const GaitTopology& gait = spider.gait();
  const int n = config.leg_count;
  std::array<bool, kMaxLegs> was_up{};
  std::array<glm::vec3, kMaxLegs> touchdown{};
  for (int i = 0; i < n; ++i) touchdown[i] = spider.pose().legs[i].foot();
  const glm::vec3 start = spider.body().position();
  WalkReport r;
  const int total = static_cast<int>(seconds * 50.0f);
  for (int step = 0; step < total; ++step) {
    spider.step(0.02f);
    const auto legs = spider.legs();
    int up = 0;
    for (int i = 0; i < n; ++i) {
      if (legs[i].airborne()) {
        ++up;
        was_up[i] = true;
        for (int j = 0; j < n; ++j) {
          if (j == i || !legs[j].airborne()) continue;
          if (gait.are_neighbours(i, j)) ++r.neighbour_overlaps;
          if (gait.group[i] != gait.group[j]) ++r.group_overlaps;
        }
        continue;
      }
      const glm::vec3 tip = spider.pose().legs[i].foot();
      if (was_up[i]) touchdown[i] = tip;
      was_up[i] = false;
      r.max_slide = std::max(r.max_slide, glm::length(tip - touchdown[i]));
    }
    r.max_airborne = std::max(r.max_airborne, up);
    r.finite = r.finite && spider.finite();
  }
  for (const LegFix& leg : spider.legs()) r.steps += leg.step_count;
  r.distance = glm::length(spider.body().position() - start);
  return r;
}

void expect_good_walk(const SpiderConfig& config, const std::string& what, float turn = 0.15f) {
  const WalkReport r = walk(config, turn);
  const int n = config.leg_count;
  EXPECT_TRUE(r.finite) << what;
  EXPECT_LE(r.max_airborne, std::max(1, n / 2)) << what;
  EXPECT_GE(r.max_airborne, 1) << what;
  EXPECT_EQ(r.neighbour_overlaps, 0) << what;
  EXPECT_EQ(r.group_overlaps, 0) << what;
  EXPECT_LT(r.max_slide, 1e-3f) << what;
  EXPECT_GT(r.distance, 4.0f) << what << ": the body followed the target";
  EXPECT_GT(r.steps, static_cast<std::uint32_t>(2 * n)) << what << ": every leg stepped";
}

TEST(CreatureWalk, BipedStepsOneFootAtATime) {
  SpiderConfig c = ring_creature(2, 2, 90.0f);  // hips left and right
  c.walk_speed = 0.5f;
  const WalkReport r = walk(c, 0.0f);
  EXPECT_EQ(r.max_airborne, 1);
  EXPECT_TRUE(r.finite);
  EXPECT_GT(r.steps, 8u);
  EXPECT_LT(r.max_slide, 1e-3f);
  EXPECT_GT(r.distance, 3.0f);
}

TEST(CreatureWalk, ThreeFiveTwelveAndSixteenLegs) {
  for (const int n : {3, 5, 12, 16}) {
    SpiderConfig c = ring_creature(n, 3);
    if (n >= 12) c.step.threshold = 0.16f;  // many short legs: smaller steps keep them in reach
    expect_good_walk(c, std::to_string(n) + " legs");
  }
}

TEST(CreatureWalk, AsymmetricLayoutListedOutOfOrder) {
  // Five legs at uneven angles, listed in a scrambled order: the ring comes from the angles.
  SpiderConfig c = ring_creature(5, 3, 10.0f, true);
  std::swap(c.legs[0], c.legs[3]);
  std::swap(c.legs[1], c.legs[4]);
  expect_good_walk(c, "asymmetric 5 legs");
}

TEST(CreatureWalk, LegsOfFourAndFiveBonesUseFabrik) {
  for (const int bones : {4, 5}) {
    expect_good_walk(ring_creature(6, bones), std::to_string(bones) + "-bone legs");
  }
}

TEST(CreatureWalk, TwoBoneLegsWithoutCoxa) {
  expect_good_walk(ring_creature(4, 2, 45.0f), "2-bone legs");
}

}  // namespace
}  // namespace skitter::anim
