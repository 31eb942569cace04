// Climbing creatures (SpiderConfig::climbing): the ordered foothold casts and one walk per kind of
// transition, each over a few rectangles whose geometry is worked out here by hand.

#include "skitter/anim/surface_locomotion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "expect_math.hpp"
#include "rect_mesh.hpp"
#include "skitter/anim/creature_file.hpp"
#include "skitter/anim/spider.hpp"
#include "skitter/core/math.hpp"
#include "skitter/physics/mesh_collider.hpp"

namespace skitter::anim {
namespace {

using skitter::testing::add_rect;

CreatureHandle climber(int legs) {
  SpiderConfig c = default_spider_config(legs);
  c.climbing = true;
  return make_creature(c, "climber");
}

// Every leg planted at its home point under the body.
std::array<LegFix, kMaxLegs> planted_at_home(const SpiderConfig& c, const SpiderBody& body) {
  std::array<LegFix, kMaxLegs> legs{};
  for (int i = 0; i < c.leg_count; ++i) {
    LegFix& leg = legs[static_cast<std::size_t>(i)];
    leg.foot = leg.planted_at = body.to_world(c.legs[static_cast<std::size_t>(i)].home_local);
  }
  return legs;
}

// Walks forward (in the body's surface frame) for `seconds` at 50 Hz.
void walk_forward(Spider& spider, float seconds) {
  SpiderInput input;
  input.forward = 1.0f;
  spider.set_input(input);
  for (int i = 0; i < static_cast<int>(seconds * 50.0f); ++i) spider.step(0.02f);
}

float degrees_between(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)) *
         57.2957795f;
}

// Floor y = 0 for z < 3 and a wall z = 3 facing -z, 4 m high: a concave corner along x.
physics::MeshCollider floor_and_wall() {
  physics::TriangleMesh mesh;
  add_rect(mesh, {-4, 0, -4}, {8, 0, 0}, {0, 0, 7}, {0, 1, 0});
  add_rect(mesh, {-4, 0, 3}, {8, 0, 0}, {0, 4, 0}, {0, 0, -1});
  return physics::MeshCollider(mesh);
}

// The top of a slab y = 1 for z < 0, its front face z = 0 facing +z down to the floor y = -3: a
// convex edge along x at (y, z) = (1, 0).
physics::MeshCollider ledge() {
  physics::TriangleMesh mesh;
  add_rect(mesh, {-4, 1, -4}, {8, 0, 0}, {0, 0, 4}, {0, 1, 0});
  add_rect(mesh, {-4, -3, 0}, {8, 0, 0}, {0, 4, 0}, {0, 0, 1});
  return physics::MeshCollider(mesh);
}

// The floor y = 0 round a box 2 m wide (x), 0.8 m high, from z = 2 to z = 4: up its side face
// z = 2 (concave at its foot) and over its top edge (convex) onto its top.
physics::MeshCollider floor_and_box() {
  physics::TriangleMesh mesh;
  add_rect(mesh, {-4, 0, -4}, {8, 0, 0}, {0, 0, 6}, {0, 1, 0});     // floor before the box
  add_rect(mesh, {-1, 0.8f, 2}, {2, 0, 0}, {0, 0, 2}, {0, 1, 0});   // top
  add_rect(mesh, {-1, 0, 2}, {2, 0, 0}, {0, 0.8f, 0}, {0, 0, -1});  // side facing the spider
  add_rect(mesh, {-1, 0, 4}, {2, 0, 0}, {0, 0.8f, 0}, {0, 0, 1});   // far side
  add_rect(mesh, {-1, 0, 2}, {0, 0, 2}, {0, 0.8f, 0}, {-1, 0, 0});  // ends
  add_rect(mesh, {1, 0, 2}, {0, 0, 2}, {0, 0.8f, 0}, {1, 0, 0});
  return physics::MeshCollider(mesh);
}

// Open floor y = 0 for z < 2, then a corridor along +z: its floor |x| < half_width from z = 2 to
// 12 between walls x = +-half_width 1.5 m high, whose solid tops and entrance faces (z = 2)
// reach out to |x| = 3.
physics::MeshCollider corridor(float half_width) {
  const float w = half_width;
  physics::TriangleMesh mesh;
  add_rect(mesh, {-3, 0, -4}, {6, 0, 0}, {0, 0, 6}, {0, 1, 0});
  add_rect(mesh, {-w, 0, 2}, {2 * w, 0, 0}, {0, 0, 10}, {0, 1, 0});
  for (const float s : {1.0f, -1.0f}) {
    add_rect(mesh, {s * w, 0, 2}, {0, 0, 10}, {0, 1.5f, 0}, {-s, 0, 0});           // inner wall
    add_rect(mesh, {s * w, 0, 2}, {s * (3 - w), 0, 0}, {0, 1.5f, 0}, {0, 0, -1});  // entrance
    add_rect(mesh, {s * w, 1.5f, 2}, {s * (3 - w), 0, 0}, {0, 0, 10}, {0, 1, 0});  // top
  }
  return physics::MeshCollider(mesh);
}

// A thin wall across the floor: 0.1 m thick (z from 2 to 2.1), 1 m high, 6 m wide; the floor on
// either side of it. No face lies inside it.
constexpr glm::vec3 kFinLo{-3.0f, 0.0f, 2.0f}, kFinHi{3.0f, 1.0f, 2.1f};
physics::MeshCollider floor_and_fin() {
  physics::TriangleMesh mesh;
  add_rect(mesh, {-3, 0, -4}, {6, 0, 0}, {0, 0, 6}, {0, 1, 0});
  add_rect(mesh, {-3, 0, 2.1f}, {6, 0, 0}, {0, 0, 6}, {0, 1, 0});
  add_rect(mesh, {-3, 0, 2}, {6, 0, 0}, {0, 1, 0}, {0, 0, -1});
  add_rect(mesh, {-3, 0, 2.1f}, {6, 0, 0}, {0, 1, 0}, {0, 0, 1});
  add_rect(mesh, {-3, 1, 2}, {6, 0, 0}, {0, 0, 0.1f}, {0, 1, 0});
  return physics::MeshCollider(mesh);
}

// Floor y = 0 for x < 0.25 and a wall x = 0.25 facing -x beside it.
physics::MeshCollider floor_and_wall_beside() {
  physics::TriangleMesh mesh;
  add_rect(mesh, {-2, 0, -2}, {2.25f, 0, 0}, {0, 0, 4}, {0, 1, 0});
  add_rect(mesh, {0.25f, 0, -2}, {0, 0, 4}, {0, 2, 0}, {-1, 0, 0});
  return physics::MeshCollider(mesh);
}

TEST(SurfaceLocomotion, ClimbingKeyOfCreatureFilesReadsAndWritesBack) {
  SpiderConfig c = default_spider_config(6);
  const std::string ground_text = creature_to_json(*make_creature(c, "g"));
  EXPECT_EQ(ground_text.find("climbing"), std::string::npos) << "written only when set";
  EXPECT_FALSE(parse_creature_json(ground_text, "g.json")->config.climbing);
  c.climbing = true;
  const std::string text = creature_to_json(*make_creature(c, "c"));
  EXPECT_NE(text.find("\"climbing\": true"), std::string::npos);
  EXPECT_TRUE(parse_creature_json(text, "c.json")->config.climbing);
}

TEST(SurfaceLocomotion, FootholdCastsComeInTheirOrder) {
  const physics::MeshCollider ground = floor_and_wall();
  const SpiderConfig c = climber(4)->config;
  const glm::quat level(1, 0, 0, 0);
  // Level body 0.26 m over the floor at z = 0: the front-left leg's home point (0.354, -0.26,
  // 0.354) is on the floor, so the cast down from above it wins and lands at y = 0 under it.
  const glm::vec3 body(0.0f, c.rest_height, 0.0f);
  const auto down = find_foothold(ground, c, 0, body, level);
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->cast, FootholdCast::kDown);
  EXPECT_NEAR(down->point.y, 0.0f, 1e-5f);
  EXPECT_NEAR(down->point.x, c.legs[0].home_local.x, 1e-5f);
  EXPECT_NEAR(down->point.z, c.legs[0].home_local.z, 1e-5f);
  // A predicted home point comes first.
  const glm::vec3 predicted(0.2f, 0.0f, 0.6f);
  const auto first = find_foothold(ground, c, 0, body, level, &predicted);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->cast, FootholdCast::kPredicted);
  EXPECT_NEAR(first->point.x, 0.2f, 1e-5f);
  EXPECT_NEAR(first->point.z, 0.6f, 1e-5f);
  // Body centre 0.3 m from the wall (z = 2.7): the home point (z = 2.7 + 0.354 = 3.054) is
  // behind the wall's face, so the ray down from above it starts inside and finds nothing. The
  // hip (z = 2.7 + 0.22 cos 45 = 2.856) is 0.144 m from the wall: the level forward cast hits at
  // 0.144 m and the one tilted 0.6 rad up at 0.144 / cos 0.6 = 0.175 m, both nearer than the leg
  // folds (0.35 of its 0.76 m reach = 0.266 m); the one tilted 1.2 rad up hits at
  // 0.144 / cos 1.2 = 0.399 m, on the wall z = 3 at y = 0.26 + 0.144 tan 1.2 = 0.631.
  const auto near_wall = find_foothold(ground, c, 0, glm::vec3(0.0f, c.rest_height, 2.7f), level);
  ASSERT_TRUE(near_wall.has_value());
  EXPECT_EQ(near_wall->cast, FootholdCast::kForward);
  EXPECT_NEAR(near_wall->point.z, 3.0f, 1e-5f);
  EXPECT_NEAR(near_wall->normal.z, -1.0f, 1e-5f);
  const float hip_gap = 3.0f - (2.7f + c.legs[0].hip_local.z);
  EXPECT_NEAR(hip_gap, 0.1444f, 1e-3f);
  EXPECT_NEAR(near_wall->point.y, c.rest_height + hip_gap * std::tan(1.2f), 1e-4f);
  EXPECT_NEAR(near_wall->point.x, c.legs[0].hip_local.x, 1e-5f);
}

// A wall beside the hip nearer than the leg folds: only the stem cast finds it. Level body 0.26
// m over the floor at the origin, wall x = 0.25. The front-left leg's hip is at (0.156, 0.26,
// 0.156) (0.22 m out at 45 degrees) and its home point (0.354, 0, 0.354) is behind the wall,
// where no floor is: the ray down from above it finds nothing, nor do the forward casts (no wall
// ahead) or the inward one (under the floor). Outward at 45 degrees the wall is
// (0.25 - 0.156) / cos 45 = 0.134 m from the hip, nearer than the leg folds (0.35 of 0.76 =
// 0.266 m): the outward-down cast meets it 0.189 m away, too near. The stem cast rises along the
// wall to meet it halfway between folded and 0.96 of the reach, 0.5 (0.266 + 0.730) = 0.498 m
// from the hip: at sqrt(0.498^2 - 0.134^2) = 0.480 m above the hip, y = 0.740.
TEST(SurfaceLocomotion, StemCastMeetsAWallBesideTheHip) {
  const physics::MeshCollider ground = floor_and_wall_beside();
  const SpiderConfig c = climber(4)->config;
  const LegLayout& leg = c.legs[0];
  ASSERT_GT(leg.home_local.x, 0.25f) << "the home point is behind the wall";
  const glm::vec3 body(0.0f, c.rest_height, 0.0f);
  const auto hold = find_foothold(ground, c, 0, body, glm::quat(1, 0, 0, 0));
  ASSERT_TRUE(hold.has_value());
  EXPECT_EQ(hold->cast, FootholdCast::kStem);
  EXPECT_NEAR(hold->normal.x, -1.0f, 1e-5f);
  const float gap = (0.25f - leg.hip_local.x) * std::sqrt(2.0f);
  EXPECT_NEAR(gap, 0.1336f, 1e-3f);
  const float preferred = 0.5f * (0.35f + c.step.overreach_fraction) * leg.reach();
  EXPECT_NEAR(preferred, 0.4978f, 1e-3f);
  const float rise = std::sqrt(preferred * preferred - gap * gap);
  EXPECT_NEAR(hold->point.x, 0.25f, 1e-5f);
  EXPECT_NEAR(hold->point.z, leg.hip_local.z + (0.25f - leg.hip_local.x), 1e-5f);
  EXPECT_NEAR(hold->point.y, c.rest_height + rise, 1e-4f);
  EXPECT_NEAR(hold->point.y, 0.740f, 1e-3f);
  // The body 0.2 m towards -x: the home point (0.154, 0, 0.354) is on the floor in front of the
  // wall, so the cast down from above it wins as usual.
  const auto clear =
      find_foothold(ground, c, 0, body - glm::vec3(0.2f, 0, 0), glm::quat(1, 0, 0, 0));
  ASSERT_TRUE(clear.has_value());
  EXPECT_EQ(clear->cast, FootholdCast::kDown);
}

// No foothold through a thin wall. Level body 0.26 m over the floor at z = 1.75, before the fin
// (z from 2 to 2.1, 1 m high). The front-left home point (0.354, 0, 2.104) is just beyond the
// fin, and the cast down from 0.6 m above it meets the floor there; but the hip (0.156, 0.26,
// 1.906) sees that cast's start only through the fin, so it does not count. The casts from the
// hip meet the fin's near face 0.094 / cos 45 = 0.133 m away along outward, nearer than the leg
// folds: the stem cast meets it 0.498 m from the hip, sqrt(0.498^2 - 0.133^2) = 0.480 m above
// it, at (0.25, 0.740, 2).
TEST(SurfaceLocomotion, NoFootholdThroughAThinWall) {
  const physics::MeshCollider ground = floor_and_fin();
  const SpiderConfig c = climber(4)->config;
  const LegLayout& leg = c.legs[0];
  const glm::vec3 body(0.0f, c.rest_height, 1.75f);
  ASSERT_GT(body.z + leg.home_local.z, kFinHi.z) << "the home point is beyond the fin";
  const auto hold = find_foothold(ground, c, 0, body, glm::quat(1, 0, 0, 0));
  ASSERT_TRUE(hold.has_value());
  EXPECT_EQ(hold->cast, FootholdCast::kStem);
  EXPECT_NEAR(hold->point.z, 2.0f, 1e-5f);
  EXPECT_NEAR(hold->normal.z, -1.0f, 1e-5f);
  EXPECT_NEAR(hold->point.x, 0.25f, 1e-3f);
  EXPECT_NEAR(hold->point.y, 0.740f, 1e-3f);
  // The same body over open floor: the cast down wins, under the home point.
  physics::TriangleMesh open_floor;
  add_rect(open_floor, {-3, 0, -4}, {6, 0, 0}, {0, 0, 12}, {0, 1, 0});
  const auto down =
      find_foothold(physics::MeshCollider(open_floor), c, 0, body, glm::quat(1, 0, 0, 0));
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->cast, FootholdCast::kDown);
  EXPECT_NEAR(down->point.z, body.z + leg.home_local.z, 1e-5f);
}

// When every cast misses, the leg takes the surface point nearest its home point, if that is in
// reach, in the hip's sight and the home is in front of its face. Here the only surface is a plate
// 0.2 m behind the home point, facing it, which no cast meets: the foothold is the foot of the
// perpendicular from the home point. Turned to face away, it gives none.
TEST(SurfaceLocomotion, NearestSurfaceIsTheLastResort) {
  const SpiderConfig c = climber(4)->config;
  const glm::vec3 body(0.0f, c.rest_height, 0.0f);
  const glm::vec3 home = body + c.legs[0].home_local;
  for (const float facing : {1.0f, -1.0f}) {
    physics::TriangleMesh mesh;
    add_rect(mesh, home + glm::vec3(-0.1f, -0.05f, -0.2f), {0.2f, 0, 0}, {0, 0.2f, 0},
             {0, 0, facing});
    const physics::MeshCollider ground(mesh);
    const auto hold = find_foothold(ground, c, 0, body, glm::quat(1, 0, 0, 0));
    if (facing < 0.0f) {
      EXPECT_FALSE(hold.has_value()) << "the home point is behind the plate";
      continue;
    }
    ASSERT_TRUE(hold.has_value());
    EXPECT_EQ(hold->cast, FootholdCast::kNearest);
    EXPECT_VEC3_NEAR(hold->point, home - glm::vec3(0, 0, 0.2f), 1e-5f);
    EXPECT_VEC3_NEAR(hold->normal, glm::vec3(0, 0, 1), 1e-6f);
  }
}

TEST(SurfaceLocomotion, NoFootholdFromInsideGeometry) {
  const physics::MeshCollider ground = floor_and_wall();
  const SpiderConfig c = climber(4)->config;
  // A body 1 m behind the wall's face: every ray starts behind a face, so none finds a foothold.
  EXPECT_FALSE(
      find_foothold(ground, c, 0, glm::vec3(0.0f, 1.0f, 4.0f), glm::quat(1, 0, 0, 0)).has_value());
}

// No foothold on the floor under a box that stands on it (a crate with no bottom face, as level
// props are made): x in [-2, 2], y in [0, 1], z in [0, 2]. The body 0.4 m up at z = -0.2, pitched
// 20 degrees nose up towards the crate: up u = (0, cos 20, -sin 20), forward f = (0, sin 20,
// cos 20). The front-left home point 0.354 (x + f) - 0.26 u = (0.354, 0.277, 0.222) is inside the
// crate, the hip (0.156, 0.453, -0.053) outside it. The inward cast starts 0.26 m below the home
// point, at (0.354, 0.0325, 0.311), and runs along -(x + f) / sqrt 2 = (-0.707, -0.242, -0.664):
// it meets the floor's front face after 0.0325 / 0.242 = 0.134 m, at (0.259, 0, 0.221), 0.22 m
// under the crate, in reach (0.54 m from the hip). No foot can be there.
TEST(SurfaceLocomotion, NoFootholdUnderABoxStandingOnTheFloor) {
  physics::TriangleMesh mesh;
  add_rect(mesh, {-4, 0, -4}, {8, 0, 0}, {0, 0, 8}, {0, 1, 0});  // floor, under the crate too
  add_rect(mesh, {-2, 1, 0}, {4, 0, 0}, {0, 0, 2}, {0, 1, 0});   // crate: top
  add_rect(mesh, {-2, 0, 0}, {4, 0, 0}, {0, 1, 0}, {0, 0, -1});  // the side facing the body
  add_rect(mesh, {-2, 0, 2}, {4, 0, 0}, {0, 1, 0}, {0, 0, 1});
  add_rect(mesh, {-2, 0, 0}, {0, 0, 2}, {0, 1, 0}, {-1, 0, 0});
  add_rect(mesh, {2, 0, 0}, {0, 0, 2}, {0, 1, 0}, {1, 0, 0});
  const physics::MeshCollider ground(mesh);
  const SpiderConfig c = climber(4)->config;
  const glm::vec3 body(0.0f, 0.4f, -0.2f);
  const glm::quat pitched = glm::angleAxis(-20.0f * core::kPi / 180.0f, glm::vec3(1, 0, 0));
  const glm::vec3 up = pitched * glm::vec3(0, 1, 0);
  const glm::vec3 home = body + pitched * c.legs[0].home_local;
  EXPECT_VEC3_NEAR(home, glm::vec3(0.354f, 0.277f, 0.222f), 1e-3f);
  EXPECT_LT((body + pitched * c.legs[0].hip_local).z, 0.0f) << "the hip is outside the crate";
  // The inward cast by itself, by hand: it meets the floor under the crate.
  const glm::vec3 outward = glm::normalize(glm::vec3(1, 0, 0) + pitched * glm::vec3(0, 0, 1));
  const auto under = ground.closest_hit(physics::Ray{home - up * c.rest_height, -outward, 0.5f});
  ASSERT_TRUE(under.has_value());
  EXPECT_VEC3_NEAR(under->point, glm::vec3(0.259f, 0.0f, 0.221f), 1e-3f);
  EXPECT_NEAR(under->normal.y, 1.0f, 1e-6f);
  // The foothold search does not take it, nor any other point under the crate.
  const auto hold = find_foothold(ground, c, 0, body, pitched);
  if (hold) {
    EXPECT_FALSE(hold->point.y < 0.999f && hold->point.z > 1e-3f && hold->point.z < 1.999f)
        << "a foothold under the crate at " << hold->point.x << ", " << hold->point.y << ", "
        << hold->point.z;
  }
}

// Concave: floor to wall. Afterwards the body's up is the wall's normal (0, 0, -1), the body
// centre rest_height in front of the wall (z = 3 - 0.26 = 2.74), and every planted foot on the
// wall's plane z = 3.
TEST(SurfaceLocomotion, ConcaveFloorToWall) {
  const physics::MeshCollider ground = floor_and_wall();
  for (const int legs : {4, 6, 8}) {
    Spider spider(climber(legs), ground, glm::vec3(0.0f));
    walk_forward(spider, 6.0f);
    const SpiderBody& body = spider.body();
    EXPECT_LT(degrees_between(body.up(), {0, 0, -1}), 5.0f) << legs;
    EXPECT_NEAR(body.position().z, 3.0f - spider.config().rest_height, 0.03f) << legs;
    EXPECT_GT(body.position().y, 1.0f) << legs << " legs: it climbs";
    for (const LegFix& leg : spider.legs()) {
      if (!leg.airborne()) {
        EXPECT_NEAR(leg.planted_at.z, 3.0f, 1e-4f) << legs;
      }
    }
    EXPECT_EQ(spider.climb().detachments, 0u) << legs;
  }
}

// Convex: over a ledge's edge and down its face. Afterwards the body's up is the face's normal
// (0, 0, 1), the centre rest_height out from it (z = 0.26) and below the edge (y < 1), and every
// planted foot on the face's plane z = 0.
TEST(SurfaceLocomotion, ConvexLedgeEdge) {
  const physics::MeshCollider ground = ledge();
  for (const int legs : {4, 6, 8}) {
    Spider spider(climber(legs), ground, glm::vec3(0.0f, 1.0f, -2.0f));
    walk_forward(spider, 7.0f);
    const SpiderBody& body = spider.body();
    EXPECT_LT(degrees_between(body.up(), {0, 0, 1}), 5.0f) << legs;
    EXPECT_NEAR(body.position().z, spider.config().rest_height, 0.03f) << legs;
    EXPECT_LT(body.position().y, 0.5f) << legs << " legs: it went down the face";
    for (const LegFix& leg : spider.legs()) {
      if (!leg.airborne()) {
        EXPECT_NEAR(leg.planted_at.z, 0.0f, 1e-4f) << legs;
      }
    }
    EXPECT_EQ(spider.climb().detachments, 0u) << legs;
  }
}

// A box's corner: up the 0.8 m side of a box and over its top edge. Afterwards the body stands
// on the top: up (0, 1, 0), centre at y = 0.8 + 0.26 = 1.06, every planted foot at y = 0.8. On
// the way its ball (radius 0.22 m, under 0.9 rest heights) never cuts into the box's edge: the
// centre stays 0.22 m from every surface.
TEST(SurfaceLocomotion, UpABoxAndOverItsCorner) {
  const physics::MeshCollider ground = floor_and_box();
  for (const int legs : {4, 6, 8}) {
    Spider spider(climber(legs), ground, glm::vec3(0.0f));
    ASSERT_FLOAT_EQ(spider.config().body_radius, 0.22f);
    float nearest = 1.0f;
    for (int tenth = 0; tenth < 70; ++tenth) {
      walk_forward(spider, 0.1f);
      if (const auto surface = ground.closest_point(spider.body().position(), 1.0f)) {
        nearest = std::min(nearest, surface->distance);
      }
    }
    EXPECT_GT(nearest, 0.22f - 1e-4f) << legs;
    const SpiderBody& body = spider.body();
    EXPECT_LT(degrees_between(body.up(), {0, 1, 0}), 5.0f) << legs;
    EXPECT_NEAR(body.position().y, 0.8f + spider.config().rest_height, 0.03f) << legs;
    EXPECT_GT(body.position().z, 2.0f) << legs << " legs: it is over the box";
    for (const LegFix& leg : spider.legs()) {
      if (!leg.airborne()) {
        EXPECT_NEAR(leg.planted_at.y, 0.8f, 1e-4f) << legs;
      }
    }
    EXPECT_EQ(spider.climb().detachments, 0u) << legs;
  }
}

// Round every transition kind, each planted foot's solved tip stays where it was planted (within
// 2 mm, the climbing courses' slide bar): the body neither moves nor turns a hip out of reach.
TEST(SurfaceLocomotion, PlantedFeetStayInReachRoundEveryTransition) {
  struct Course {
    const char* name;
    physics::MeshCollider ground;
    glm::vec3 start;
    float seconds;
  };
  const Course courses[] = {{"floor to wall", floor_and_wall(), glm::vec3(0.0f), 6.0f},
                            {"ledge edge", ledge(), glm::vec3(0.0f, 1.0f, -2.0f), 7.0f},
                            {"box corner", floor_and_box(), glm::vec3(0.0f), 6.0f},
                            {"corridor", corridor(0.3f), glm::vec3(0.0f), 12.0f},
                            {"thin wall", floor_and_fin(), glm::vec3(0.0f), 14.0f}};
  for (const Course& course : courses) {
    for (const int legs : {4, 6, 8}) {
      Spider spider(climber(legs), course.ground, course.start);
      SpiderInput input;
      input.forward = 1.0f;
      spider.set_input(input);
      float worst = 0.0f;
      for (int i = 0; i < static_cast<int>(course.seconds * 50.0f); ++i) {
        spider.step(0.02f);
        for (int k = 0; k < legs; ++k) {
          const auto leg = static_cast<std::size_t>(k);
          if (spider.legs()[leg].airborne()) continue;
          const glm::vec3 tip = spider.pose().legs[leg].foot();
          worst = std::max(worst, glm::length(tip - spider.legs()[leg].planted_at));
        }
      }
      EXPECT_LE(worst, 0.002f) << course.name << ", " << legs << " legs";
    }
  }
}

// Into a corridor narrower than the legs' span (0.6 and 0.8 m wide; the 6- and 8-legged home
// points are 1 m apart across, the 4-legged 0.71 m): the legs stem against the walls and the
// body walks on along the floor, level, in the middle, without stalling, every planted foot on a
// surface. Free walking covers 9.4 m in the 12 s.
TEST(SurfaceLocomotion, DownACorridorNarrowerThanItsLegs) {
  for (const float half_width : {0.3f, 0.4f}) {
    const physics::MeshCollider ground = corridor(half_width);
    for (const int legs : {4, 6, 8}) {
      const std::string what =
          std::to_string(legs) + " legs, " + std::to_string(2.0f * half_width) + " m wide";
      Spider spider(climber(legs), ground, glm::vec3(0.0f));
      float tilt = 0.0f, off_centre = 0.0f, off_surface = 0.0f, slowest = 1e9f;
      float last_z = 0.0f;
      for (int interval = 0; interval < 6; ++interval) {
        for (int tenth = 0; tenth < 20; ++tenth) {
          walk_forward(spider, 0.1f);
          const SpiderBody& body = spider.body();
          tilt = std::max(tilt, degrees_between(body.up(), {0, 1, 0}));
          if (body.position().z > 2.0f)
            off_centre = std::max(off_centre, std::abs(body.position().x));
          for (const LegFix& leg : spider.legs()) {
            if (leg.airborne()) continue;
            const auto surface = ground.closest_point(leg.planted_at, 1.0f);
            off_surface = std::max(off_surface, surface ? surface->distance : 1.0f);
          }
        }
        const float z = spider.body().position().z;
        if (interval > 0) slowest = std::min(slowest, z - last_z);  // the first 2 s are outside
        last_z = z;
      }
      EXPECT_GT(last_z, half_width > 0.35f ? 8.0f : 3.0f) << what;
      EXPECT_GT(slowest, 0.3f) << what << ": it keeps going (metres per 2 s)";
      EXPECT_LT(tilt, 10.0f) << what;
      EXPECT_LT(off_centre, 0.05f) << what;
      EXPECT_LT(off_surface, 1e-4f) << what;
      EXPECT_EQ(spider.climb().detachments, 0u) << what;
    }
  }
}

// A swing between facing surfaces: a creature hanging from the ceiling of a 0.9 m crawlspace
// swings its front-left foot from the floor up to the ceiling. The two surface normals cancel, so
// no mean of them says which way to lift; the foot lifts across the step towards the body, by
// the step's own lift height (the bump for turning round an edge is for convex turns, and would
// here be the chord's length). It stays between floor and ceiling all the way and passes nearer
// the body than the straight line does.
TEST(SurfaceLocomotion, SwingBetweenFacingSurfacesStaysBetweenThem) {
  physics::TriangleMesh mesh;
  add_rect(mesh, {-3, 0, -3}, {6, 0, 0}, {0, 0, 6}, {0, 1, 0});      // floor
  add_rect(mesh, {-3, 0.9f, -3}, {6, 0, 0}, {0, 0, 6}, {0, -1, 0});  // ceiling
  const physics::MeshCollider ground(mesh);
  const CreatureHandle creature = climber(4);
  const SpiderConfig& c = creature->config;
  const glm::quat hanging = glm::angleAxis(core::kPi, glm::vec3(0, 0, 1));  // up is -y
  const SpiderBody body(c, glm::vec3(0.0f, 0.9f - c.rest_height, 0.0f), hanging);
  ClimbState state;
  climb_reset(state, c, body.position(), 0.0f);
  std::array<LegFix, kMaxLegs> legs = planted_at_home(c, body);
  for (LegFix& leg : legs) leg.planted_normal = leg.target_normal = glm::vec3(0, -1, 0);
  LegFix& swinging = legs[0];
  const glm::vec3 start = glm::vec3(swinging.planted_at.x, 0.0f, swinging.planted_at.z + 0.2f);
  swinging.phase = LegPhase::kSwinging;
  swinging.foot = swinging.arc.start = start;
  swinging.arc.end = swinging.planted_at;
  swinging.arc.lift_height = c.step.height;
  swinging.planted_normal = glm::vec3(0, 1, 0);
  swinging.swing_duration = 0.3f;
  GaitState gait;
  float lowest = 1e9f, highest = -1e9f;
  bool towards_body = false;
  for (int i = 0; i < 15 && swinging.airborne(); ++i) {
    climb_legs(state, *creature, ground, body, legs, gait, 0.02f);
    if (!swinging.airborne()) break;
    lowest = std::min(lowest, swinging.foot.y);
    highest = std::max(highest, swinging.foot.y);
    const float t = swinging.swing_phase();
    const glm::vec3 chord = swinging.arc.start + (swinging.arc.end - swinging.arc.start) * t;
    if (t > 0.3f && t < 0.7f) {
      towards_body = towards_body || glm::length(swinging.foot - body.position()) <
                                         glm::length(chord - body.position()) - 0.02f;
    }
  }
  EXPECT_GE(lowest, 0.0f) << "above the floor";
  EXPECT_LE(highest, 0.9f) << "under the ceiling";
  EXPECT_TRUE(towards_body);
}

// A swinging foot does not pass through a surface: swung from the floor up onto a wall under a
// slab that overhangs both (underside 0.5 m, top 0.6 m), its 90-degree turn lifts the arc along
// (0, 1, -1) / sqrt 2 by 0.1 + |chord . lift| / 2 + |chord| / 2 = 0.70 m, which would carry it
// through the underside to 0.65 m and into the slab (0.67 m before this rule). It stops 1 mm
// (kSightLift) under the underside instead and rides it, never inside the slab.
TEST(SurfaceLocomotion, SwingDoesNotPassThroughASlab) {
  constexpr float kUnderside = 0.5f, kTop = 0.6f;
  physics::TriangleMesh mesh;
  add_rect(mesh, {-3, 0, -3}, {6, 0, 0}, {0, 0, 3.5f}, {0, 1, 0});           // floor
  add_rect(mesh, {-3, 0, 0.5f}, {6, 0, 0}, {0, kUnderside, 0}, {0, 0, -1});  // wall
  add_rect(mesh, {-3, kUnderside, -3}, {6, 0, 0}, {0, 0, 6}, {0, -1, 0});    // slab underside
  add_rect(mesh, {-3, kTop, -3}, {6, 0, 0}, {0, 0, 6}, {0, 1, 0});           // slab top
  const physics::MeshCollider ground(mesh);
  const CreatureHandle creature = climber(4);
  const SpiderConfig& c = creature->config;
  const SpiderBody body(c, glm::vec3(0.0f, c.rest_height, 0.0f), glm::quat(1, 0, 0, 0));
  ClimbState state;
  climb_reset(state, c, body.position(), 0.0f);
  std::array<LegFix, kMaxLegs> legs = planted_at_home(c, body);
  LegFix& swinging = legs[0];
  const glm::vec3 start(swinging.planted_at.x, 0.0f, -0.3f);
  const glm::vec3 end(start.x, 0.3f, 0.5f);
  swinging.phase = LegPhase::kSwinging;
  swinging.foot = swinging.arc.start = start;
  swinging.arc.end = end;
  swinging.arc.lift_height = c.step.height;
  swinging.target_normal = glm::vec3(0, 0, -1);
  swinging.swing_duration = 0.3f;
  const glm::vec3 chord = end - start;
  const float bump =
      0.1f + 0.5f * std::abs(chord.y - chord.z) / std::sqrt(2.0f) + 0.5f * glm::length(chord);
  ASSERT_NEAR(bump, 0.70f, 0.01f);
  ASSERT_GT(start.y + 0.5f * chord.y + bump / std::sqrt(2.0f), kUnderside + 0.1f);
  GaitState gait;
  float highest = -1e9f;
  int swung = 0;
  for (int i = 0; i < 15 && swinging.airborne(); ++i) {
    climb_legs(state, *creature, ground, body, legs, gait, 0.02f);
    if (!swinging.airborne()) break;
    highest = std::max(highest, swinging.foot.y);
    ++swung;
  }
  EXPECT_GT(swung, 10);
  EXPECT_LT(highest, kUnderside);
  EXPECT_GT(highest, kUnderside - 2e-3f) << "it rides the underside";
}

// A leg folded against its hip with nowhere to step lifts anyway, where it used to hold the body
// for good (its fold limit stops every move of the body that would fold it further). Here the
// only surface is a 7 cm square (x, z in [0.12, 0.19], y = 0) under the front-left hip (0.156,
// 0.26, 0.156) of a level body at (0, 0.26, 0); the foot is planted on it at (0.17, 0, 0.17),
// 0.2604 m from the hip, under the 0.45 x 0.76 = 0.342 m at which a leg counts as folded. No cast
// meets the square in reach and unfolded: the nearest point to the home point (0.354, 0, 0.354) is
// its corner (0.19, 0, 0.19), 0.2644 m from the hip, nearer than the leg folds (0.35 x 0.76 =
// 0.266 m). The leg lifts, to land back on the spot if nothing better is found by then.
TEST(SurfaceLocomotion, FoldedLegWithNowhereToStepLiftsAnyway) {
  physics::TriangleMesh mesh;
  add_rect(mesh, {0.12f, 0, 0.12f}, {0.07f, 0, 0}, {0, 0, 0.07f}, {0, 1, 0});
  const physics::MeshCollider ground(mesh);
  const CreatureHandle creature = climber(4);
  const SpiderConfig& c = creature->config;
  const SpiderBody body(c, glm::vec3(0.0f, c.rest_height, 0.0f), glm::quat(1, 0, 0, 0));
  ASSERT_FALSE(find_foothold(ground, c, 0, body.position(), body.orientation()).has_value());
  ClimbState state;
  climb_reset(state, c, body.position(), 0.0f);
  std::array<LegFix, kMaxLegs> legs = planted_at_home(c, body);
  const glm::vec3 spot(0.17f, 0.0f, 0.17f);
  legs[0].foot = legs[0].planted_at = spot;
  EXPECT_NEAR(glm::length(spot - body.to_world(c.legs[0].hip_local)), 0.2604f, 1e-3f);
  GaitState gait;
  climb_legs(state, *creature, ground, body, legs, gait, 0.02f);
  EXPECT_TRUE(legs[0].airborne()) << "the folded leg lifts";
  EXPECT_VEC3_NEAR(legs[0].arc.end, spot, 1e-6f);
}

// Over a thin wall: up its near face, over its 0.1 m top (two convex edges, 180 degrees in all)
// and down its far face to the floor beyond. Past the top edge the probe along body down finds
// nothing (the far face is behind the near one's plane); the body turns towards the edge and
// rolls over it. Afterwards it stands on the floor beyond, level at rest height, and no foot tip
// ever went into the wall.
TEST(SurfaceLocomotion, OverAThinWall) {
  const physics::MeshCollider ground = floor_and_fin();
  for (const int legs : {4, 6, 8}) {
    Spider spider(climber(legs), ground, glm::vec3(0.0f));
    SpiderInput input;
    input.forward = 1.0f;
    spider.set_input(input);
    float deepest = -1e9f, highest = 0.0f;
    for (int i = 0; i < 14 * 50; ++i) {
      spider.step(0.02f);
      highest = std::max(highest, spider.body().position().y);
      for (int k = 0; k < legs; ++k) {
        const glm::vec3 tip = spider.pose().legs[static_cast<std::size_t>(k)].foot();
        deepest =
            std::max(deepest, std::min({tip.x - kFinLo.x, kFinHi.x - tip.x, tip.y - kFinLo.y,
                                        kFinHi.y - tip.y, tip.z - kFinLo.z, kFinHi.z - tip.z}));
      }
    }
    const SpiderBody& body = spider.body();
    EXPECT_GT(highest, 1.0f) << legs << " legs: it went over the top";
    EXPECT_GT(body.position().z, 4.0f) << legs << " legs: and on beyond";
    EXPECT_NEAR(body.position().y, spider.config().rest_height, 0.05f) << legs;
    EXPECT_LT(degrees_between(body.up(), {0, 1, 0}), 5.0f) << legs;
    EXPECT_LT(deepest, 0.01f) << legs;
    EXPECT_EQ(spider.climb().detachments, 0u) << legs;
  }
}

// Walked off the end of a one-sided floor (y = 0 for z < 3, nothing beyond or below), a climber
// stays standing on it: the floor's border is no edge of a solid to roll over, and its underside
// is no surface.
TEST(SurfaceLocomotion, StopsAtTheBorderOfAnOpenFloor) {
  physics::TriangleMesh mesh;
  add_rect(mesh, {-4, 0, -4}, {8, 0, 0}, {0, 0, 7}, {0, 1, 0});
  const physics::MeshCollider ground(mesh);
  for (const int legs : {4, 6, 8}) {
    Spider spider(climber(legs), ground, glm::vec3(0.0f));
    SpiderInput input;
    input.forward = 1.0f;
    spider.set_input(input);
    float tilt = 0.0f, lowest = 1e9f, farthest = 0.0f;
    for (int i = 0; i < 12 * 50; ++i) {
      spider.step(0.02f);
      tilt = std::max(tilt, degrees_between(spider.body().up(), {0, 1, 0}));
      lowest = std::min(lowest, spider.body().position().y);
      farthest = std::max(farthest, spider.body().position().z);
      for (int k = 0; k < legs; ++k) {
        const LegFix& leg = spider.legs()[static_cast<std::size_t>(k)];
        if (leg.airborne()) continue;
        EXPECT_NEAR(leg.planted_at.y, 0.0f, 1e-4f) << legs << " legs, leg " << k;
        EXPECT_LE(leg.planted_at.z, 3.0f) << legs << " legs, leg " << k;
      }
    }
    // It stops within a step of the centre passing the border, level, at its rest height.
    EXPECT_GT(farthest, 3.0f) << legs << " legs: it reached the border";
    EXPECT_LT(farthest, 3.1f) << legs << " legs";
    EXPECT_LT(tilt, 10.0f) << legs << " legs";
    EXPECT_GT(lowest, spider.config().rest_height - 0.02f) << legs << " legs";
    EXPECT_EQ(spider.climb().detachments, 0u) << legs;
  }
}

// A climber takes a target placed on its controller (a scripted path) as a ground walker does: a
// target gliding along +x at walk speed, facing it, is followed at the lag of the two dynamics in
// series for a ramp, (k1 - k3) v each: the followed point's (position dynamics) and the body
// centre's (height dynamics), 0.24 m here. It used to stand still: only input steered a climber.
TEST(SurfaceLocomotion, ClimberFollowsATargetPlacedOnItsController) {
  physics::TriangleMesh mesh;
  add_rect(mesh, {-4, 0, -4}, {16, 0, 0}, {0, 0, 8}, {0, 1, 0});
  const physics::MeshCollider ground(mesh);
  for (const int legs : {4, 6, 8}) {
    Spider spider(climber(legs), ground, glm::vec3(0.0f), core::kPi / 2.0f);
    const SpiderConfig& c = spider.config();
    const float v = c.walk_speed;
    const double lag = (c.position_dynamics.k1() - c.position_dynamics.k3() +
                        c.height_dynamics.k1() - c.height_dynamics.k3()) *
                       v;
    float t = 0.0f;
    double mean_behind = 0.0;
    for (int i = 0; i < 8 * 50; ++i) {
      t += 0.02f;
      spider.controller().set_target(glm::vec3(v * t, 0.0f, 0.0f), core::kPi / 2.0f);
      spider.step(0.02f);
      if (i >= 6 * 50) {  // settled
        const glm::vec3 p = spider.body().position();
        // Never ahead of the free follow; behind it for a moment while a foot at full reach
        // holds the body until it steps (up to 6 cm seen).
        const double behind = (v * t - lag) - p.x;
        EXPECT_GE(behind, -0.005) << legs << " legs at " << t << " s";
        EXPECT_LE(behind, 0.08) << legs << " legs at " << t << " s";
        mean_behind += behind / (2.0 * 50.0);
        EXPECT_NEAR(p.z, 0.0f, 0.01f) << legs << " legs at " << t << " s";
      }
    }
    EXPECT_LT(mean_behind, 0.02) << legs << " legs";
    const glm::vec3 forward = spider.body().orientation() * glm::vec3(0, 0, 1);
    EXPECT_LT(degrees_between(forward, {1, 0, 0}), 2.0f) << legs << " legs";
    EXPECT_LT(degrees_between(spider.body().up(), {0, 1, 0}), 5.0f) << legs << " legs";
    EXPECT_EQ(spider.climb().detachments, 0u) << legs;
  }
}

// The same climbing walk twice gives the same state.
TEST(SurfaceLocomotion, ClimbingWalkIsDeterministic) {
  const physics::MeshCollider ground = floor_and_wall();
  std::string hashes[2];
  for (std::string& h : hashes) {
    Spider spider(climber(6), ground, glm::vec3(0.0f));
    walk_forward(spider, 4.0f);
    core::StateHash hash;
    spider.hash_state(hash);
    h = hash.hex();
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

}  // namespace
}  // namespace skitter::anim
