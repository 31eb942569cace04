// Runs `skitter-sim crowd` as a user would: the report's fields, equal state hashes for any
// thread count, the seed's effect, creature files, and bad arguments.

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "sim_runner.hpp"

namespace {

using skitter::sim::testing::json_field;
using skitter::sim::testing::run_sim;
using skitter::sim::testing::RunResult;

TEST(CrowdCommand, ReportsEveryFieldTheSpecNames) {
  const RunResult r = run_sim("crowd --count 20 --legs 8 --seconds 1 --hz 50 --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"creatures", "steps", "threads", "step_ms_median", "step_ms_p99",
                          "us_per_creature_step", "state_hash", "nan"}) {
    EXPECT_FALSE(json_field(r.out, key).empty()) << key << " in " << r.out;
  }
  EXPECT_EQ(json_field(r.out, "creatures"), "20");
  EXPECT_EQ(json_field(r.out, "steps"), "50");
  EXPECT_EQ(json_field(r.out, "threads"), "2");
  EXPECT_EQ(json_field(r.out, "nan"), "false");
  EXPECT_GT(std::stod(json_field(r.out, "step_ms_p99")), 0.0);
}

// Suite name holds "Threads": runs under ThreadSanitizer's label too (through the binary).
TEST(CrowdCommandThreads, StateHashDoesNotDependOnTheThreadCount) {
  std::string hash;
  for (const int threads : {1, 2, 8}) {
    const RunResult r = run_sim("crowd --count 33 --legs 6 --seconds 2 --hz 50 --threads " +
                                std::to_string(threads) + " --seed 9 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    if (hash.empty()) hash = json_field(r.out, "state_hash");
    EXPECT_EQ(json_field(r.out, "state_hash"), hash) << threads << " threads";
  }
  const RunResult other = run_sim("crowd --count 33 --legs 6 --seconds 2 --hz 50 --seed 10 --json");
  EXPECT_NE(json_field(other.out, "state_hash"), hash) << "the seed shapes the crowd";
}

TEST(CrowdCommand, CreatureFileOnTheWorldTerrain) {
  const RunResult r = run_sim("crowd --count 9 --creature " + std::string(SKITTER_CREATURES_DIR) +
                              "/starfish5.json --terrain world --seconds 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_field(r.out, "legs"), "5");
  EXPECT_EQ(json_field(r.out, "nan"), "false");
}

TEST(CrowdCommand, BadArgumentsFailWithOneClearLine) {
  for (const std::string& args :
       {std::string("crowd --count 0 --json"), std::string("crowd --count -5 --json"),
        std::string("crowd --count 10 --threads -1 --json"),
        std::string("crowd --count 10 --threads 100000 --json"),
        std::string("crowd --count 10 --terrain steps --json"),
        std::string("crowd --count 10 --seconds 1e-9 --json"),
        std::string("crowd --count 10 --legs 5 --json"), std::string("crowd --count x --json")}) {
    const RunResult r = run_sim(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
