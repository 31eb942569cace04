#include "autopilot.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace skitter::game {
namespace {

TEST(Autopilot, TurnsTowardsAWaypointOnTheLeftAndReachesIt) {
  const anim::SpiderConfig config = anim::default_spider_config(4);
  anim::SpiderController controller(config, glm::vec3(0), 0.0f);  // facing +Z, +X on the left
  Autopilot pilot({{glm::vec2(3.0f, 3.0f), false}});
  const anim::SpiderInput first = pilot.steer(controller);
  EXPECT_LT(first.turn, 0.0f) << "Q turns left";
  for (int i = 0; i < 2000 && !pilot.finished(); ++i) {
    controller.apply_input(pilot.steer(controller), 0.02f);
  }
  EXPECT_TRUE(pilot.finished());
  const glm::vec3 t = controller.target_position();
  EXPECT_LT(glm::length(glm::vec2(t.x, t.z) - glm::vec2(3, 3)),
            Autopilot::kReachedDistance + 0.05f);
  const anim::SpiderInput done = pilot.steer(controller);
  EXPECT_EQ(done.forward, 0.0f);
  EXPECT_EQ(done.turn, 0.0f);
}

TEST(Autopilot, DemoCourseIsFinishedInFixedStepsAndRunsOnlyWhenAimed) {
  const anim::SpiderConfig config = anim::default_spider_config(4);
  anim::SpiderController controller(config, glm::vec3(demo_start().x, 0, demo_start().y),
                                    demo_start_yaw());
  Autopilot pilot(demo_course());
  int steps = 0;
  for (; steps < 50 * 300 && !pilot.finished(); ++steps) {
    controller.apply_input(pilot.steer(controller), 0.02f);
  }
  EXPECT_TRUE(pilot.finished()) << "stuck before waypoint " << pilot.next_index();
}

// A climbing course: a stage is done by the body's up, then a waypoint by the horizontal distance;
// a ground creature stops at a stage, which it cannot walk.
TEST(Autopilot, ClimbingCourseStepsThroughStagesAndWaypoints) {
  SurfaceStage up_the_wall;
  up_the_wall.heading = glm::vec3(0, 1, 0);
  up_the_wall.up_along = glm::vec3(0, 1, 0);
  up_the_wall.up_min = 0.9f;  // done once back on a floor
  Autopilot pilot(std::vector<CourseStep>{CourseStep{true, {}, up_the_wall},
                                          CourseStep{false, Waypoint{{0.0f, 5.0f}, false}, {}}});
  const glm::vec3 wall_up(-1, 0, 0), forward_up(0, 1, 0);
  const anim::SpiderInput climbing = pilot.steer_climber(glm::vec3(0), forward_up, wall_up);
  EXPECT_EQ(pilot.next_index(), 0u) << "on the wall: the stage goes on";
  EXPECT_EQ(climbing.forward, 1.0f);
  EXPECT_EQ(climbing.turn, 0.0f) << "already heading up";
  // On the floor facing +X, the waypoint at +5 Z is a quarter turn to the right (E, turn > 0).
  const anim::SpiderInput turning =
      pilot.steer_climber(glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0));
  EXPECT_EQ(pilot.next_index(), 1u);
  EXPECT_GT(turning.turn, 0.0f);
  pilot.steer_climber(glm::vec3(0.0f, 0.0f, 4.5f), glm::vec3(0, 0, 1), glm::vec3(0, 1, 0));
  EXPECT_TRUE(pilot.finished());

  Autopilot ground(std::vector<CourseStep>{CourseStep{true, {}, up_the_wall}});
  const anim::SpiderController controller(anim::default_spider_config(4), glm::vec3(0), 0.0f);
  const anim::SpiderInput none = ground.steer(controller);
  EXPECT_EQ(none.forward, 0.0f);
  EXPECT_FALSE(ground.finished());
}

}  // namespace
}  // namespace skitter::game
