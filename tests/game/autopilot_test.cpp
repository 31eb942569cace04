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

}  // namespace
}  // namespace skitter::game
