// Climbing creatures in cluttered worlds: a floor with boxes standing on it (no bottom faces, as
// level props are made), pillars, walls and floating slabs, none touching another, generated from
// a seed. Every creature file walks each world, steered forward with turns. Its body is a ball of
// min(body_radius, 0.9 rest_height): the centre keeps that ball out of every box, which is worked
// out here from the boxes themselves, not from the collider the creature uses. The worlds come from
// core::SplitMix64, so they are the same on every standard library.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "rect_mesh.hpp"
#include "skitter/anim/creature_file.hpp"
#include "skitter/anim/spider.hpp"
#include "skitter/core/split_mix64.hpp"
#include "skitter/physics/mesh_collider.hpp"

namespace skitter::anim {
namespace {

using skitter::testing::add_rect;

struct Box {
  glm::vec3 lo{0.0f}, hi{0.0f};
};

void add_box(physics::TriangleMesh& mesh, const Box& b) {
  const glm::vec3 d = b.hi - b.lo;
  add_rect(mesh, {b.lo.x, b.hi.y, b.lo.z}, {d.x, 0, 0}, {0, 0, d.z}, {0, 1, 0});
  if (b.lo.y > 0.0f) add_rect(mesh, b.lo, {d.x, 0, 0}, {0, 0, d.z}, {0, -1, 0});
  add_rect(mesh, b.lo, {d.x, 0, 0}, {0, d.y, 0}, {0, 0, -1});
  add_rect(mesh, {b.lo.x, b.lo.y, b.hi.z}, {d.x, 0, 0}, {0, d.y, 0}, {0, 0, 1});
  add_rect(mesh, b.lo, {0, 0, d.z}, {0, d.y, 0}, {-1, 0, 0});
  add_rect(mesh, {b.hi.x, b.lo.y, b.lo.z}, {0, 0, d.z}, {0, d.y, 0}, {1, 0, 0});
}

struct Clutter {
  std::vector<Box> boxes;
  physics::TriangleMesh mesh;
};

// A 24 x 24 m floor and up to 14 boxes 5 cm or more apart, none within 2 m of the origin.
Clutter make_clutter(std::uint64_t seed) {
  core::SplitMix64 random{seed};
  Clutter world;
  add_rect(world.mesh, {-12, 0, -12}, {24, 0, 0}, {0, 0, 24}, {0, 1, 0});
  for (int tries = 0; tries < 400 && world.boxes.size() < 14; ++tries) {
    const float kind = random.uniform(0.0f, 1.0f);
    glm::vec3 size(0.0f);
    float bottom = 0.0f;
    if (kind < 0.3f) {  // a low box
      size = {random.uniform(0.3f, 1.8f), random.uniform(0.2f, 1.0f), random.uniform(0.3f, 1.8f)};
    } else if (kind < 0.5f) {  // a pillar
      size = {random.uniform(0.3f, 0.8f), random.uniform(1.0f, 3.0f), random.uniform(0.3f, 0.8f)};
    } else if (kind < 0.75f) {  // a wall
      size = {random.uniform(0.2f, 0.5f), random.uniform(0.5f, 2.5f), random.uniform(2.0f, 6.0f)};
    } else {  // a slab in the air
      size = {random.uniform(1.0f, 3.0f), random.uniform(0.1f, 0.4f), random.uniform(1.0f, 3.0f)};
      bottom = random.uniform(0.6f, 2.1f);
    }
    // Braces: their elements are drawn in order on every compiler, a call's arguments are not.
    const glm::vec2 centre{random.uniform(-9.0f, 9.0f), random.uniform(-9.0f, 9.0f)};
    if (glm::length(centre) < 2.0f) continue;
    const Box b{{centre.x - size.x / 2, bottom, centre.y - size.z / 2},
                {centre.x + size.x / 2, bottom + size.y, centre.y + size.z / 2}};
    const bool clash = std::any_of(world.boxes.begin(), world.boxes.end(), [&](const Box& o) {
      return glm::all(glm::lessThan(b.lo, o.hi + 0.05f)) &&
             glm::all(glm::lessThan(o.lo, b.hi + 0.05f));
    });
    if (clash) continue;
    world.boxes.push_back(b);
    add_box(world.mesh, b);
  }
  return world;
}

// Distance from p to the nearest box, or minus its depth inside one.
float distance_to_boxes(const std::vector<Box>& boxes, const glm::vec3& p) {
  float nearest = 1e9f;
  for (const Box& b : boxes) {
    const glm::vec3 out = glm::max(glm::max(b.lo - p, p - b.hi), glm::vec3(0.0f));
    const float inside = std::min(
        {p.x - b.lo.x, b.hi.x - p.x, p.y - b.lo.y, b.hi.y - p.y, p.z - b.lo.z, b.hi.z - p.z});
    nearest = std::min(nearest, inside > 0.0f ? -inside : glm::length(out));
  }
  return nearest;
}

TEST(SurfaceLocomotionClutter, BodyKeepsOutOfEveryBox) {
  const char* const creatures[] = {"fiddler6", "harvestman8", "spider4",
                                   "spider6",  "spider8",     "starfish5"};
  constexpr float kHz = 50.0f;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Clutter world = make_clutter(seed);
    ASSERT_GE(world.boxes.size(), 10u) << seed;
    const physics::MeshCollider ground(world.mesh);
    for (const char* name : creatures) {
      SpiderConfig config =
          load_creature_file(std::string(SKITTER_CREATURES_DIR) + "/" + name + ".json")->config;
      config.climbing = true;
      const float ball = std::min(config.body_radius, 0.9f * config.rest_height);
      Spider spider(make_creature(config, name), ground, glm::vec3(0.0f));
      float nearest = 1e9f;
      for (int step = 0; step < static_cast<int>(30.0f * kHz); ++step) {
        SpiderInput input;
        input.forward = 1.0f;
        const int phase = step / static_cast<int>(3.0f * kHz);  // 3 s straight, 3 s turning...
        if (phase % 3 == 1) input.turn = (phase + static_cast<int>(seed)) % 2 ? 0.6f : -0.6f;
        spider.set_input(input);
        spider.step(1.0f / kHz);
        nearest = std::min(nearest, distance_to_boxes(world.boxes, spider.body().position()));
      }
      const std::string what = std::string(name) + ", world " + std::to_string(seed);
      EXPECT_TRUE(spider.finite()) << what;
      EXPECT_EQ(spider.climb().detachments, 0u) << what;
      // The ball keeps out; it may be pressed a little into a corner where two pushes disagree.
      EXPECT_GT(nearest, 0.75f * ball) << what;
    }
  }
}

}  // namespace
}  // namespace skitter::anim
