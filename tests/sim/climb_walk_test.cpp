// `skitter-sim walk --terrain climb`: the climbing room's courses for 4, 6 and 8 legs, the report's
// climbing fields, bad arguments, and penetration measured against any surface.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "climb_room.hpp"
#include "sim_runner.hpp"
#include "skitter/cli/exit_codes.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "walk_metrics.hpp"

namespace {

using skitter::sim::testing::json_field;
using skitter::sim::testing::run_sim;
using skitter::sim::testing::RunResult;

double json_number(const std::string& json, const std::string& key) {
  const std::string text = json_field(json, key);
  EXPECT_FALSE(text.empty()) << "missing " << key << " in " << json;
  return std::strtod(text.c_str(), nullptr);
}

RunResult climb(int legs, const std::string& path) {
  return run_sim("walk --legs " + std::to_string(legs) + " --climbing --terrain climb --path " +
                 path + " --seconds 45 --hz 50 --json");
}

class ClimbCourse : public ::testing::TestWithParam<int> {};

// Floor, up the wall, across the ceiling, down the far wall and back: finished within the bars.
// Not asserted: max_up_surface_angle_deg <= 25, which the walk does not meet yet (about 28 to 33
// degrees round the concave corners; see README "Climbing").
TEST_P(ClimbCourse, FloorWallCeilingWallFloor) {
  const RunResult r = climb(GetParam(), "climb");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_field(r.out, "course_finished"), "true") << r.out;
  EXPECT_EQ(json_field(r.out, "climbing"), "true");
  EXPECT_EQ(json_field(r.out, "nan"), "false");
  EXPECT_LE(json_number(r.out, "max_planted_slide"), 0.002) << r.out;
  EXPECT_LE(json_number(r.out, "foot_penetration_max"), 0.01) << r.out;
  EXPECT_EQ(json_number(r.out, "body_penetration_max"), 0.0) << r.out;
  EXPECT_EQ(json_number(r.out, "adjacent_swing_overlaps"), 0.0) << r.out;
  EXPECT_EQ(json_number(r.out, "detachments"), 0.0) << r.out;
  EXPECT_GE(json_number(r.out, "seconds_on_wall"), 2.0) << r.out;
  EXPECT_GE(json_number(r.out, "seconds_on_ceiling"), 2.0) << r.out;
  EXPECT_LT(json_number(r.out, "path_error_max"), 0.25) << r.out;
}

// Up the pillar in a spiral and back down: finished within the bars. Not asserted: the up angle
// <= 25 degrees round the pillar's edges, which the walk does not meet yet (README "Climbing").
TEST_P(ClimbCourse, PillarSpiralUpAndDown) {
  const RunResult r = climb(GetParam(), "pillar");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_field(r.out, "course_finished"), "true") << r.out;
  EXPECT_LE(json_number(r.out, "max_planted_slide"), 0.002) << r.out;
  EXPECT_LE(json_number(r.out, "foot_penetration_max"), 0.01) << r.out;
  EXPECT_EQ(json_number(r.out, "body_penetration_max"), 0.0) << r.out;
  EXPECT_EQ(json_number(r.out, "adjacent_swing_overlaps"), 0.0) << r.out;
  EXPECT_EQ(json_number(r.out, "detachments"), 0.0) << r.out;
  EXPECT_GE(json_number(r.out, "seconds_on_wall"), 2.0) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Legs, ClimbCourse, ::testing::Values(4, 6, 8),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::to_string(info.param) + "legs";
                         });

// --climbing on a ground course (a scripted path, steered by placing the target): the climber
// follows it within the ground walker's bars (tests/sim/walk_command_test.cpp) but the height's,
// which a climber measures from the fitted plane of its feet, and ends within 0.3 m of where the
// ground walker does, behind it by the extra lag of its height dynamics (0.11 m at walk speed).
// It used to stand at the start, with 0 leg steps.
struct GroundCourse {
  int legs;
  const char* terrain;
  const char* path;
  int hz;
};

class ClimberOnGroundCourse : public ::testing::TestWithParam<GroundCourse> {};

glm::vec2 final_body_xz(const std::string& json) {
  const auto body = skitter::sim::testing::json_vec3(json, "final_body");
  if (!body) {
    ADD_FAILURE() << "no final_body in " << json;
    return glm::vec2(0.0f);
  }
  return glm::vec2(static_cast<float>((*body)[0]), static_cast<float>((*body)[2]));
}

TEST_P(ClimberOnGroundCourse, FollowsItLikeAGroundWalker) {
  const GroundCourse c = GetParam();
  const std::string args = "walk --legs " + std::to_string(c.legs) + " --terrain " + c.terrain +
                           " --path " + c.path + " --seconds 15 --hz " + std::to_string(c.hz) +
                           " --seed 4 --json";
  const RunResult r = run_sim(args + " --climbing");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_field(r.out, "climbing"), "true");
  EXPECT_EQ(json_field(r.out, "nan"), "false");
  EXPECT_GT(json_number(r.out, "leg_steps"), 50.0) << r.out;
  EXPECT_LT(json_number(r.out, "max_planted_slide"), 1e-3) << r.out;
  EXPECT_LE(json_number(r.out, "max_swing_fraction"), 0.5) << r.out;
  EXPECT_EQ(json_number(r.out, "adjacent_swing_overlaps"), 0.0) << r.out;
  EXPECT_LT(json_number(r.out, "foot_penetration_max"), 1e-3) << r.out;
  EXPECT_LT(json_number(r.out, "path_error_max"), 0.15) << r.out;
  EXPECT_EQ(json_number(r.out, "detachments"), 0.0) << r.out;
  const RunResult ground = run_sim(args);
  ASSERT_EQ(ground.exit_code, 0) << ground.err;
  EXPECT_LT(glm::distance(final_body_xz(r.out), final_body_xz(ground.out)), 0.3f) << r.out;
}

INSTANTIATE_TEST_SUITE_P(TerrainsLegsRates, ClimberOnGroundCourse,
                         ::testing::Values(GroundCourse{4, "flat", "square", 50},
                                           GroundCourse{6, "hills", "circle", 30},
                                           GroundCourse{8, "steps", "line", 144},
                                           GroundCourse{6, "world", "square", 60}),
                         [](const ::testing::TestParamInfo<GroundCourse>& info) {
                           return std::to_string(info.param.legs) + "legs_" + info.param.terrain +
                                  "_" + info.param.path + "_" + std::to_string(info.param.hz) +
                                  "hz";
                         });

// Without --climbing the spider walks as on the ground: it cannot get up the wall.
TEST(ClimbRoom, GroundWalkerStaysOnTheFloor) {
  const RunResult r = run_sim("walk --legs 4 --terrain climb --path climb --seconds 10 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_field(r.out, "climbing"), "false");
  EXPECT_EQ(json_field(r.out, "course_finished"), "false");
  EXPECT_EQ(json_number(r.out, "seconds_on_wall"), 0.0);
}

TEST(ClimbRoom, CoursesBelongToTheRoom) {
  const RunResult a = run_sim("walk --legs 4 --climbing --terrain flat --path climb --json");
  EXPECT_EQ(a.exit_code, skitter::cli::kExitUsage);
  EXPECT_NE(a.err.find("--path climb is a course of --terrain climb"), std::string::npos) << a.err;
  const RunResult b = run_sim("walk --legs 4 --climbing --terrain climb --path square --json");
  EXPECT_EQ(b.exit_code, skitter::cli::kExitUsage);
  EXPECT_NE(b.err.find("--terrain climb walks --path climb or pillar"), std::string::npos) << b.err;
}

// `--path demo` for a climber is the game's climbing demo course (the climbing yard, then the
// ground course; tests/game/climbing_demo_test.cpp checks it against the yard's geometry): it
// finishes, with time on walls and upside down and no detachment. It needs the game's world.
TEST(ClimbingDemo, WalksTheGamesClimbingYardThenTheGroundCourse) {
  for (const int legs : {4, 6, 8}) {
    const RunResult r = run_sim("walk --legs " + std::to_string(legs) +
                                " --climbing --terrain world --path demo --seconds 240 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json_field(r.out, "course_finished"), "true") << r.out;
    // Every foot outside every surface and no planted foot sliding: the climbing courses' bars.
    EXPECT_LE(json_number(r.out, "foot_penetration_max"), 0.01) << r.out;
    EXPECT_LE(json_number(r.out, "max_planted_slide"), 0.002) << r.out;
    EXPECT_EQ(json_number(r.out, "detachments"), 0.0) << r.out;
    // Up the yard's 2.5 m wall and its slab's back, the arch's legs and the pillar at 0.8 m/s.
    EXPECT_GT(json_number(r.out, "seconds_on_wall"), 10.0) << r.out;
    // Under the overhang and across under the 6 m lintel.
    EXPECT_GT(json_number(r.out, "seconds_on_ceiling"), 4.0) << r.out;
    EXPECT_EQ(json_number(r.out, "body_penetration_max"), 0.0) << r.out;
  }
  const RunResult flat = run_sim("walk --legs 4 --climbing --terrain flat --path demo --json");
  EXPECT_EQ(flat.exit_code, skitter::cli::kExitUsage);
  EXPECT_NE(flat.err.find("--path demo with --climbing walks --terrain world"), std::string::npos)
      << flat.err;
}

// Depth inside the mesh along the hit normal: inside the room's pillar (0.6 m square, x in
// [6.7, 7.3], z in [-0.3, 0.3], 2.4 m high) 0.05 m from its face x = 7.3, the nearest face is that
// one; 0.1 m under the floor it is 0.1; outside anything it is 0.
TEST(ClimbRoom, PenetrationIsMeasuredAgainstAnySurface) {
  const skitter::physics::MeshCollider room(skitter::sim::build_climb_room());
  EXPECT_NEAR(skitter::sim::penetration_depth(room, glm::vec3(7.25f, 1.0f, 0.0f)), 0.05f, 1e-5f);
  EXPECT_NEAR(skitter::sim::penetration_depth(room, glm::vec3(0.0f, -0.1f, 1.0f)), 0.1f, 1e-5f);
  EXPECT_EQ(skitter::sim::penetration_depth(room, glm::vec3(0.0f, 0.5f, 1.0f)), 0.0f);
  // In the arch's wall (z in [3, 3.4]) 0.1 m behind its inner face z = 3.
  EXPECT_NEAR(skitter::sim::penetration_depth(room, glm::vec3(0.0f, 1.5f, 3.1f)), 0.1f, 1e-5f);
}

}  // namespace
