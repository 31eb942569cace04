// The climbing demo course (autopilot.hpp) over the game's world, walked as the game walks it: a
// climbing spider steered by Autopilot::steer_climber from its body, on world_collider. Checked
// against the climbing yard's geometry (world_geometry.hpp): where the wall's face, the
// overhang's underside, the arch's legs and lintel and the pillar are, not against a recorded run.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "autopilot.hpp"
#include "skitter/anim/spider.hpp"
#include "world_geometry.hpp"

namespace skitter::game {
namespace {

// How far p is inside the block (negative: outside by at least that much along one axis).
float depth_inside(const WorldBlock& b, const glm::vec3& p) {
  return std::min(
      {p.x - b.lo.x, b.hi.x - p.x, p.y - b.lo.y, b.hi.y - p.y, p.z - b.lo.z, b.hi.z - p.z});
}

TEST(ClimbingYard, StandsWhereTheConstantsSayAndTheCastsFindIt) {
  const WorldGeometry world = build_world_geometry(1);
  const physics::MeshCollider ground = world_collider(world);
  const ClimbingYard& yard = world.yard;
  ASSERT_EQ(yard.blocks.size(), 7u);
  // Along the course line: a ray in +X at knee height meets the wall's face.
  const float knee = yard.floor + 0.5f;
  const auto face =
      ground.closest_hit(physics::Ray{{kWallFaceX - 2.0f, knee, kYardZ}, {1, 0, 0}, 5});
  ASSERT_TRUE(face);
  EXPECT_NEAR(face->distance, 2.0f, 1e-4f);
  EXPECT_NEAR(face->normal.x, -1.0f, 1e-4f);
  // Straight up from under the overhang: its underside, kWallHeight above the base.
  const float under_x = kWallFaceX - 0.5f * kOverhangDepth;
  const auto roof = ground.closest_hit(physics::Ray{{under_x, knee, kYardZ}, {0, 1, 0}, 5});
  ASSERT_TRUE(roof);
  EXPECT_NEAR(knee + roof->distance, yard.floor + kWallHeight, 1e-4f);
  EXPECT_NEAR(roof->normal.y, -1.0f, 1e-4f);
  // Across the arch at knee height from its middle: the legs' inner faces.
  for (const float s : {1.0f, -1.0f}) {
    const auto leg =
        ground.closest_hit(physics::Ray{{kArchX, yard.floor + 0.5f, kYardZ}, {0, 0, s}, 5});
    ASSERT_TRUE(leg);
    EXPECT_NEAR(leg->distance, kArchInnerHalfWidth, 1e-4f);
  }
  // Down onto the pillar's top.
  const auto top = ground.closest_hit(physics::Ray{{kPillarX, 10.0f, kYardZ}, {0, -1, 0}, 20});
  ASSERT_TRUE(top);
  EXPECT_NEAR(10.0f - top->distance, yard.floor + kPillarHeight, 1e-4f);
  // The plinth is level, above all the ground under it: a ray down anywhere on it meets its top.
  for (const float x : {kYardWestX + 0.1f, kWallFaceX - 1.5f, kYardEastX - 0.1f}) {
    for (const float dz : {-kYardHalfWidth + 0.1f, kYardHalfWidth - 0.1f}) {
      const auto floor = ground.closest_hit(physics::Ray{{x, 5.0f, kYardZ + dz}, {0, -1, 0}, 10});
      ASSERT_TRUE(floor);
      EXPECT_NEAR(5.0f - floor->distance, yard.floor, 1e-4f);
      EXPECT_GT(yard.floor, world.heightfield.height_at(x, kYardZ + dz));
    }
  }
}

// No face of the yard lies inside one of its solids (a slab's underside over the wall or a leg
// it rests on, say): just in front of every point of every face is outside every block, so a
// cast that starts inside a solid meets a back face first and finds no foothold there.
TEST(ClimbingYard, NoFaceLiesInsideASolid) {
  const WorldGeometry world = build_world_geometry(1);
  const physics::TriangleMesh& props = world.props;
  int checked = 0;
  for (std::size_t t = 0; t < props.triangle_count(); ++t) {
    const glm::vec3 a = props.positions[props.indices[3 * t]];
    const glm::vec3 b = props.positions[props.indices[3 * t + 1]];
    const glm::vec3 c = props.positions[props.indices[3 * t + 2]];
    const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
    // A grid of points inside the triangle, off its edges, in barycentric steps of an eighth.
    for (int i = 0; i < 8; ++i) {
      for (int j = 0; i + j < 8; ++j) {
        const float u = (static_cast<float>(i) + 0.3f) / 8.0f;
        const float v = (static_cast<float>(j) + 0.3f) / 8.0f;
        const glm::vec3 front = a + u * (b - a) + v * (c - a) + 0.002f * normal;
        for (const WorldBlock& block : world.yard.blocks) {
          EXPECT_LT(depth_inside(block, front), 0.001f)
              << "triangle " << t << " at (" << front.x << ", " << front.y << ", " << front.z
              << ") faces into a block";
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

// The ground course stays far from the yard, so creatures that do not climb walk it as before.
TEST(ClimbingYard, LiesBeyondTheReachOfTheGroundCourse) {
  const WorldGeometry world = build_world_geometry(1);
  float yard_east = -1e9f;
  for (const WorldBlock& b : world.yard.blocks) yard_east = std::max(yard_east, b.hi.x);
  float course_west = demo_start().x;
  for (const Waypoint& w : demo_course()) course_west = std::min(course_west, w.position.x);
  // The spider's legs reach about 1 m, its casts a little farther: 4 m is far beyond them.
  EXPECT_GT(course_west - yard_east, 4.0f);
}

struct ClimbRecord {
  double seconds = 0.0;
  bool finished = false;
  std::uint32_t detachments = 0;
  double on_wall_face = 0.0;     // up within 30 degrees of -X, before the wall's face
  double under_overhang = 0.0;   // up within 45 degrees of down, under the overhang
  double on_arch_legs = 0.0;     // up within 30 degrees of +-Z, on a leg's inner face
  double under_lintel = 0.0;     // up within 45 degrees of down, under the lintel
  float pillar_height = -1e9f;   // the highest body centre next to the pillar, above its base
  float body_inside = -1e9f;     // the deepest the body centre came into a block
  float planted_inside = -1e9f;  // the same for planted feet
  float tip_inside = -1e9f;      // and for every solved foot tip, swinging ones too
  glm::vec3 final_body{0.0f};
};

ClimbRecord walk_climbing_demo(int legs) {
  const WorldGeometry world = build_world_geometry(1);
  const physics::MeshCollider ground = world_collider(world);
  const ClimbingYard& yard = world.yard;
  anim::SpiderConfig config = anim::default_spider_config(legs);
  config.climbing = true;
  anim::Spider spider(config, ground, climbing_demo_start(world), demo_start_yaw());
  Autopilot pilot(climbing_demo_course(world));
  ClimbRecord r;
  const float dt = 0.02f;
  const float reach = 2.0f * config.rest_height;  // the body centre's distance from a surface
  for (int i = 0; i < 50 * 300 && !pilot.finished(); ++i) {
    const anim::SpiderBody& b = spider.body();
    spider.set_input(
        pilot.steer_climber(b.position(), b.orientation() * glm::vec3(0, 0, 1), b.up()));
    spider.step(dt);
    r.seconds += dt;
    const glm::vec3 p = spider.body().position(), up = spider.body().up();
    const bool z_in_wall = std::abs(p.z - kYardZ) < kWallHalfWidth;
    if (up.x < -0.866f && z_in_wall && p.x < kWallFaceX && p.x > kWallFaceX - reach) {
      r.on_wall_face += dt;
    }
    const float underside = yard.floor + kWallHeight;
    if (up.y < -0.7071f && z_in_wall && p.x > kWallFaceX - kOverhangDepth && p.x < kWallFaceX &&
        p.y < underside && p.y > underside - reach) {
      r.under_overhang += dt;
    }
    const bool x_in_arch = std::abs(p.x - kArchX) < kArchHalfDepth;
    const float inner = std::abs(p.z - kYardZ);
    if (x_in_arch && std::abs(up.z) > 0.866f && inner < kArchInnerHalfWidth &&
        inner > kArchInnerHalfWidth - reach) {
      r.on_arch_legs += dt;
    }
    const float lintel = yard.floor + kArchHeight;
    if (x_in_arch && up.y < -0.7071f && p.y < lintel && p.y > lintel - reach) {
      r.under_lintel += dt;
    }
    const glm::vec2 off(std::abs(p.x - kPillarX) - kPillarHalf,
                        std::abs(p.z - kYardZ) - kPillarHalf);
    if (glm::length(glm::max(off, glm::vec2(0.0f))) < reach) {
      r.pillar_height = std::max(r.pillar_height, p.y - yard.floor);
    }
    for (const WorldBlock& block : yard.blocks) {
      r.body_inside = std::max(r.body_inside, depth_inside(block, p));
      for (const anim::LegFix& leg : spider.legs()) {
        if (!leg.airborne())
          r.planted_inside = std::max(r.planted_inside, depth_inside(block, leg.planted_at));
      }
      for (int k = 0; k < legs; ++k) {
        const glm::vec3 tip = spider.pose().legs[static_cast<std::size_t>(k)].foot();
        r.tip_inside = std::max(r.tip_inside, depth_inside(block, tip));
      }
    }
  }
  r.finished = pilot.finished();
  r.detachments = spider.climb().detachments;
  r.final_body = spider.body().position();
  return r;
}

std::string describe(const ClimbRecord& r) {
  return "after " + std::to_string(r.seconds) + " s: wall " + std::to_string(r.on_wall_face) +
         " s, overhang " + std::to_string(r.under_overhang) + " s, arch legs " +
         std::to_string(r.on_arch_legs) + " s, lintel " + std::to_string(r.under_lintel) +
         " s, pillar " + std::to_string(r.pillar_height) + " m, body inside " +
         std::to_string(r.body_inside) + " m, planted inside " + std::to_string(r.planted_inside) +
         " m, detachments " + std::to_string(r.detachments);
}

class ClimbingDemo : public ::testing::TestWithParam<int> {};

TEST_P(ClimbingDemo, ClimbsTheWallTheOverhangTheArchAndThePillarAndFinishes) {
  const ClimbRecord r = walk_climbing_demo(GetParam());
  const std::string what = describe(r);
  EXPECT_TRUE(r.finished) << what;
  const glm::vec2 last = demo_course().back().position;
  EXPECT_LT(glm::length(glm::vec2(r.final_body.x, r.final_body.z) - last),
            Autopilot::kReachedDistance + 0.1f)
      << what;
  EXPECT_EQ(r.detachments, 0u) << what;
  // Up the 2.5 m face at 0.8 m/s, at least 2 s; under the 1.2 m overhang out to its edge; up
  // and down the arch's legs; across the 4 m lintel.
  EXPECT_GE(r.on_wall_face, 2.0) << what;
  EXPECT_GE(r.under_overhang, 0.5) << what;
  EXPECT_GE(r.on_arch_legs, 3.0) << what;
  EXPECT_GE(r.under_lintel, 2.0) << what;
  // Up the pillar to the course's 1.8 m, not over its 2.4 m top.
  EXPECT_GE(r.pillar_height, 1.8f) << what;
  EXPECT_LT(r.pillar_height, kPillarHeight) << what;
  // Never through a solid: the body centre stays out of every block, planted feet and every foot
  // tip, swinging or not, within 1 cm (the climbing courses' penetration bar).
  EXPECT_LT(r.body_inside, 0.0f) << what;
  EXPECT_LT(r.planted_inside, 0.01f) << what;
  EXPECT_LT(r.tip_inside, 0.01f) << what;
}

INSTANTIATE_TEST_SUITE_P(LegCounts, ClimbingDemo, ::testing::Values(4, 6, 8));

}  // namespace
}  // namespace skitter::game
