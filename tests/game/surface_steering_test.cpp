// Steering in the body's surface frame: the turn towards a wanted direction worked out by hand on
// the floor and on a wall, and surface stages' end conditions and headings.

#include "surface_steering.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace skitter::game {
namespace {

TEST(SteerOnSurface, TurnsTowardsTheWantedDirectionInTheSurfacePlane) {
  const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  // On the floor facing +Z, +X is a quarter turn to the left: full left (turn < 0 is Q).
  EXPECT_EQ(steer_on_surface(z, y, x).turn, -1.0f);
  EXPECT_EQ(steer_on_surface(z, y, -x).turn, 1.0f);
  EXPECT_EQ(steer_on_surface(z, y, x).forward, 1.0f);
  // 0.1 rad to the left: turn -2 * 0.1 (the gain is 2 per radian).
  const glm::vec3 slightly_left(std::sin(0.1f), 0.0f, std::cos(0.1f));
  EXPECT_NEAR(steer_on_surface(z, y, slightly_left).turn, -0.2f, 1e-5f);
  // Straight ahead, or a direction along up (nothing in the plane): no turn.
  EXPECT_EQ(steer_on_surface(z, y, z).turn, 0.0f);
  EXPECT_EQ(steer_on_surface(z, y, y).turn, 0.0f);
  // On a wall whose face looks along -X (up = -X), heading up it (+Y): +Y is straight ahead.
  // Towards +Y + 0.2 Z: cross(forward, want) = cross(+Y, +Z) = +X, against up (-X) a negative
  // angle, which is a turn > 0 (clockwise about up).
  const glm::vec3 up_wall = -x;
  EXPECT_EQ(steer_on_surface(y, up_wall, y).turn, 0.0f);
  EXPECT_GT(steer_on_surface(y, up_wall, y + 0.2f * z).turn, 0.0f);
  // The part of the want along up is dropped: +Y + 5 (-X) steers as +Y alone.
  EXPECT_EQ(steer_on_surface(y, up_wall, y - 5.0f * x).turn, 0.0f);
}

TEST(SurfaceStage, EndsWhenEveryConditionHolds) {
  SurfaceStage s;
  s.heading = glm::vec3(0, 1, 0);
  s.up_along = glm::vec3(0, -1, 0);
  s.up_min = 0.7f;
  EXPECT_FALSE(s.done(glm::vec3(0), glm::vec3(-1, 0, 0)));  // on a wall: up . -Y = 0
  EXPECT_TRUE(s.done(glm::vec3(0), glm::vec3(0, -1, 0)));   // under a ceiling
  s.past_axis = glm::vec3(0, 0, 1);
  s.past = 2.0f;
  EXPECT_FALSE(s.done(glm::vec3(0, 0, 1.9f), glm::vec3(0, -1, 0)));
  EXPECT_TRUE(s.done(glm::vec3(0, 0, 2.0f), glm::vec3(0, -1, 0)));
  const SurfaceStage none;
  EXPECT_TRUE(none.done(glm::vec3(5), glm::vec3(0, 1, 0))) << "no condition: done at once";
}

TEST(SurfaceStage, WantAddsTheSpiralAndThePullBackToItsPlane) {
  SurfaceStage s;
  s.heading = glm::vec3(0, 0.5f, 0);
  s.around = 0.5f;
  // On a pillar's face with up +Z, cross(+Y, +Z) = +X: round the pillar anticlockwise from above.
  const glm::vec3 w = s.want(glm::vec3(0), glm::vec3(0, 0, 1));
  EXPECT_NEAR(w.x, 0.5f, 1e-6f);
  EXPECT_NEAR(w.y, 0.5f, 1e-6f);
  EXPECT_NEAR(w.z, 0.0f, 1e-6f);
  // Kept to x = 2 from x = 3: pulled back by 0.5 per metre off it.
  SurfaceStage k;
  k.heading = glm::vec3(0, 0, 1);
  k.keep_normal = glm::vec3(1, 0, 0);
  k.keep_offset = 2.0f;
  const glm::vec3 back = k.want(glm::vec3(3, 0, 0), glm::vec3(0, 1, 0));
  EXPECT_NEAR(back.x, -0.5f, 1e-6f);
  EXPECT_NEAR(back.z, 1.0f, 1e-6f);
}

}  // namespace
}  // namespace skitter::game
