// Runs `skitter-sim walk` as a user would and checks its report: the fields the spec names, the
// walk's quality bounds on every terrain and leg count, determinism, and bad arguments.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "sim_runner.hpp"

namespace {

using skitter::sim::testing::json_field;
using skitter::sim::testing::json_vec3;
using skitter::sim::testing::run_sim;
using skitter::sim::testing::RunResult;
using skitter::sim::testing::temp_path;

double json_number(const std::string& json, const std::string& key) {
  const std::string text = json_field(json, key);
  EXPECT_FALSE(text.empty()) << "missing " << key << " in " << json;
  return std::strtod(text.c_str(), nullptr);
}

TEST(WalkCommand, ReportsEveryFieldTheSpecNames) {
  const RunResult r =
      run_sim("walk --legs 4 --terrain flat --path line --seconds 2 --hz 50 --seed 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key :
       {"steps", "max_planted_slide", "max_swing_fraction", "adjacent_swing_overlaps",
        "body_height_error_max", "foot_penetration_max", "path_error_max", "state_hash", "nan"}) {
    EXPECT_FALSE(json_field(r.out, key).empty()) << key;
  }
  EXPECT_EQ(json_number(r.out, "steps"), 100.0);
  EXPECT_EQ(json_field(r.out, "nan"), "false");
  EXPECT_TRUE(std::regex_match(json_field(r.out, "state_hash"), std::regex("\"[0-9a-f]{16}\"")));
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one JSON object on one line";
}

// Walking a straight line on flat ground, the body trails the target by the dynamics' steady ramp
// lag (k1 - k3) v = (zeta / (pi f) - r zeta / (2 pi f)) v: at the neutral set (0.5, 0.5, 1) and
// 0.8 m/s that is 0.8 / (2 pi) = 0.1273 m. After 10 s the target is at x = -12 + 8.
TEST(WalkCommand, StraightLineBodyTrailsTheTargetByTheRampLag) {
  const RunResult r =
      run_sim("walk --legs 4 --terrain flat --path line --seconds 10 --hz 60 --seed 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto body = json_vec3(r.out, "final_body");
  ASSERT_TRUE(body.has_value()) << r.out;
  EXPECT_NEAR((*body)[0], -4.0 - 0.8 / (2 * 3.14159265358979), 2e-3);
  EXPECT_NEAR((*body)[1], 0.26, 1e-5);  // rest height over the plane y = 0
  EXPECT_NEAR((*body)[2], 0.0, 1e-5);
  EXPECT_LT(json_number(r.out, "path_error_max"), 1e-4);
}

struct WalkCase {
  int legs;
  const char* terrain;
  const char* path;
  int hz;
};

// Readable test names in ctest instead of a byte dump.
void PrintTo(const WalkCase& c, std::ostream* os) {
  *os << c.legs << " legs, " << c.terrain << ", " << c.path << ", " << c.hz << " Hz";
}

class WalkQuality : public ::testing::TestWithParam<WalkCase> {};

TEST_P(WalkQuality, FeetHoldNeighboursAlternateBodyKeepsItsHeight) {
  const WalkCase c = GetParam();
  const std::string args = "walk --legs " + std::to_string(c.legs) + " --terrain " + c.terrain +
                           " --path " + c.path + " --seconds 15 --hz " + std::to_string(c.hz) +
                           " --seed 4 --json";
  const RunResult r = run_sim(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_field(r.out, "nan"), "false");
  EXPECT_LT(json_number(r.out, "max_planted_slide"), 1e-3) << r.out;
  EXPECT_LE(json_number(r.out, "max_swing_fraction"), 0.5) << r.out;
  EXPECT_GT(json_number(r.out, "max_swing_fraction"), 0.0) << "the legs did step";
  EXPECT_EQ(json_number(r.out, "adjacent_swing_overlaps"), 0.0) << r.out;
  EXPECT_LT(json_number(r.out, "foot_penetration_max"), 1e-3) << r.out;
  EXPECT_LT(json_number(r.out, "body_height_error_max"), 0.06) << r.out;
  EXPECT_GT(json_number(r.out, "body_height_samples"), 100.0) << r.out;
  EXPECT_LT(json_number(r.out, "path_error_max"), 0.15) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    TerrainsLegsRates, WalkQuality,
    ::testing::Values(WalkCase{4, "flat", "square", 50}, WalkCase{4, "hills", "circle", 30},
                      WalkCase{4, "steps", "line", 240}, WalkCase{6, "hills", "square", 60},
                      WalkCase{6, "steps", "circle", 144}, WalkCase{8, "steps", "square", 50},
                      WalkCase{8, "hills", "line", 30}),
    [](const ::testing::TestParamInfo<WalkCase>& info) {
      return std::to_string(info.param.legs) + "legs_" + info.param.terrain + "_" +
             info.param.path + "_" + std::to_string(info.param.hz) + "hz";
    });

TEST(WalkCommand, SameArgumentsSameStateDifferentSeedDifferentHills) {
  const std::string args =
      "walk --legs 6 --terrain hills --path circle --seconds 5 --hz 50 --json --seed ";
  const RunResult a = run_sim(args + "7");
  const RunResult b = run_sim(args + "7");
  const RunResult c = run_sim(args + "8");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(json_field(a.out, "state_hash"), json_field(c.out, "state_hash"));
}

TEST(WalkCommand, TraceHasOneRowPerStepAndEndsAtTheReportedBody) {
  const std::string trace = temp_path("trace.csv");
  const RunResult r = run_sim(
      "walk --legs 4 --terrain hills --path square --seconds 1 --hz 50 --seed 2 --json --trace '" +
      trace + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(trace);
  std::string header, line, last;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,target_x,target_z,body_x,body_y,body_z,airborne,foot0_x", 0), 0u)
      << header;
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 51);  // t = 0 plus 50 steps
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("\"final_body\": \\[([^,]+), ")));
  std::vector<std::string> fields;
  std::istringstream row(last);
  for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
  ASSERT_GT(fields.size(), 3u);
  EXPECT_NEAR(std::stod(fields[3]), std::stod(m[1]), 1e-5);  // body_x
  std::filesystem::remove(trace);
}

// Every shipped creature file walks the hills and the steps within the built-in spiders' bars.
class CreatureFileWalk
    : public ::testing::TestWithParam<std::tuple<const char*, const char*, const char*>> {};

TEST_P(CreatureFileWalk, WithinTheSpidersBars) {
  const auto [creature, terrain, path] = GetParam();
  const std::string file = std::string(SKITTER_CREATURES_DIR) + "/" + creature + ".json";
  const RunResult r = run_sim("walk --creature " + file + " --terrain " + terrain + " --path " +
                              path + " --seconds 15 --hz 50 --seed 4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_field(r.out, "nan"), "false");
  EXPECT_LT(json_number(r.out, "max_planted_slide"), 1e-3) << r.out;
  EXPECT_LE(json_number(r.out, "max_swing_fraction"), 0.5) << r.out;
  EXPECT_GT(json_number(r.out, "leg_steps"), 20.0) << r.out;
  EXPECT_EQ(json_number(r.out, "adjacent_swing_overlaps"), 0.0) << r.out;
  EXPECT_LT(json_number(r.out, "foot_penetration_max"), 1e-3) << r.out;
  EXPECT_LT(json_number(r.out, "body_height_error_max"), 0.06) << r.out;
  EXPECT_LT(json_number(r.out, "path_error_max"), 0.15) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    ShippedCreatures, CreatureFileWalk,
    ::testing::Combine(::testing::Values("spider4", "spider6", "spider8", "starfish5",
                                         "harvestman8", "fiddler6"),
                       ::testing::Values("hills", "steps"), ::testing::Values("square")),
    [](const auto& info) {
      return std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param);
    });

TEST(WalkCommand, ReportsTheCreaturesLegCount) {
  const RunResult r = run_sim("walk --creature " + std::string(SKITTER_CREATURES_DIR) +
                              "/starfish5.json --terrain flat --path line --seconds 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_number(r.out, "legs"), 5.0);
}

TEST(WalkCommand, UnusableCreatureFileExitsThreeNamingFileAndKey) {
  const std::string bad = temp_path("bad_creature.json");
  std::ofstream(bad) << R"({"format": "skitter-creature", "version": 1, "legs": [
    {"hip": [0.1, 0, 0], "home": [0.4, -0.26, 0], "bones": [{"length": 0.3}, {"length": -0.2}]},
    {"hip": [-0.1, 0, 0], "home": [-0.4, -0.26, 0], "bones": [{"length": 0.3}, {"length": 0.4}]}]})";
  for (const std::string& file : {bad, temp_path("no_such_creature.json"), temp_path("")}) {
    const RunResult r = run_sim("walk --creature " + file + " --seconds 1 --json");
    EXPECT_EQ(r.exit_code, 3) << file << ": " << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const RunResult r = run_sim("walk --creature " + bad + " --seconds 1 --json");
  EXPECT_NE(r.err.find("bad_creature.json: /legs/0/bones/1/length: must be > 0 (got -0.2)"),
            std::string::npos)
      << r.err;
  const RunResult both = run_sim("walk --legs 4 --creature " + bad + " --seconds 1 --json");
  EXPECT_EQ(both.exit_code, 2) << both.err;
}

TEST(WalkCommand, BadArgumentsFailWithOneClearLine) {
  const std::string ok = " --seconds 1 --hz 50 --seed 1 --json";
  for (const std::string& args :
       {"walk --legs 5 --terrain flat --path line" + ok,
        "walk --legs 4 --terrain lava --path line" + ok,
        "walk --legs 4 --terrain flat --path zigzag" + ok,
        std::string("walk --legs 4 --terrain flat --path line --seconds 0 --hz 50 --json"),
        std::string("walk --legs 4 --terrain flat --path line --seconds nan --hz 50 --json"),
        std::string("walk --legs 4 --terrain flat --path line --seconds 1 --hz 0 --json"),
        std::string(
            "walk --legs 4 --terrain flat --path line --seconds 1 --hz 50 --seed -3 --json"),
        std::string("walk --legs four --json"), std::string("walk --legs 4 --bogus 1"),
        std::string("walk --legs"),
        std::string("walk --legs 4 --seconds 1 --trace /nonexistent-dir/trace.csv --json")}) {
    const RunResult r = run_sim(args);
    EXPECT_GT(r.exit_code, 0) << args;
    EXPECT_LT(r.exit_code, 128) << args;
    EXPECT_TRUE(r.out.empty()) << args << " printed " << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace

namespace {

// The game's demo course over the game's world (hills, the staircase, the ramp, the boxes), steered
// by the game's autopilot: the simulation-level checks of issue 4.
class DemoCourse : public ::testing::TestWithParam<int> {};

TEST_P(DemoCourse, FinishesWithoutSlidingOrNeighboursSwingingTogether) {
  const RunResult r = run_sim("walk --legs " + std::to_string(GetParam()) +
                              " --terrain world --path demo --seconds 90 --hz 50 --seed 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_field(r.out, "course_finished"), "true") << r.out;
  EXPECT_LT(json_number(r.out, "max_planted_slide"), 1e-3) << r.out;
  EXPECT_EQ(json_number(r.out, "adjacent_swing_overlaps"), 0.0) << r.out;
  EXPECT_LE(json_number(r.out, "max_swing_fraction"), 0.5) << r.out;
  EXPECT_LT(json_number(r.out, "foot_penetration_max"), 1e-3) << r.out;
  // Over the steps, boxes and hills the body keeps within 10 cm of its rest height above the
  // planted feet (it lags a little behind each new foothold, through the height dynamics).
  EXPECT_LT(json_number(r.out, "body_height_error_max"), 0.1) << r.out;
  EXPECT_EQ(json_field(r.out, "nan"), "false");
}

INSTANTIATE_TEST_SUITE_P(LegCounts, DemoCourse, ::testing::Values(4, 6, 8));

}  // namespace
