// skitter-sim's outputs (stdout, --svg, --trace) when they cannot be written, and the command-line
// conventions it shares with the other tools (--help, option-like values, echoed input).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_runner.hpp"

namespace {

namespace fs = std::filesystem;
using skitter::sim::testing::run_sim;
using skitter::sim::testing::RunResult;
using skitter::sim::testing::temp_path;

const std::string kResponse = "response --f 1 --zeta 0.5 --r 1 --dt 0.01 --duration 4 --input step";
const std::string kWalk = "walk --legs 4 --seconds 2 --json";

std::string sim_path() {
  return std::string(SKITTER_BIN_DIR) + "/skitter-sim";
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SimOutputs, FullDiskIsExitOneNamingTheFile) {
  struct Case {
    std::string args;
    std::string says;
  };
  const Case cases[] = {
      {kWalk + " >/dev/full", "skitter-sim: cannot write stdout: "},
      {kResponse + " >/dev/full", "skitter-sim: cannot write stdout: "},
      {"crowd --count 2 --seconds 0.2 --json >/dev/full", "skitter-sim: cannot write stdout: "},
      {kWalk + " --trace /dev/full", "cannot write /dev/full: No space left on device"},
      {kResponse + " --svg /dev/full >/dev/null",
       "cannot write /dev/full: No space left on device"},
  };
  for (const Case& c : cases) {
    const RunResult r = run_sim(c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
}

TEST(SimOutputs, FileSizeLimitLeavesTheOldFileAndNoPartialOne) {
  const fs::path dir = temp_path("sim_limit");
  fs::create_directories(dir);
  for (const char* option : {"--trace", "--svg"}) {
    const fs::path file = dir / (std::string(option + 2) + ".out");
    std::ofstream(file) << "old";
    const std::string args = std::string(option) == "--trace" ? kWalk : kResponse;
    const RunResult r = skitter::testing::run_with_file_size_limit(
        2, "'" + sim_path() + "' " + args + " " + option + " '" + file.string() + "' >/dev/null");
    EXPECT_EQ(r.exit_code, 1) << option << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write " + file.string() + ": File too large"), std::string::npos)
        << r.err;
    EXPECT_EQ(read_all(file), "old") << option;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), {}), 2) << "no temporary files left";
  fs::remove_all(dir);
}

TEST(SimOutputs, UnwritableFolderIsExitOneBeforeAnyOutput) {
  for (const std::string& args :
       {kWalk + " --trace /nonexistent-dir/t.csv", kResponse + " --svg /nonexistent-dir/p.svg"}) {
    const RunResult r = run_sim(args);
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_NE(r.err.find("cannot write /nonexistent-dir/"), std::string::npos) << r.err;
  }
}

TEST(SimConventions, HelpExitsZeroWithUsageOnStdout) {
  for (const char* args :
       {"--help", "-h", "walk --help", "response --help", "crowd -h", "walk --legs 4 --help"}) {
    const RunResult r = run_sim(args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    EXPECT_EQ(r.out.rfind("usage: skitter-sim", 0), 0u) << args << ": " << r.out;
    EXPECT_TRUE(r.err.empty()) << args;
  }
}

TEST(SimConventions, DurationShorterThanOneStepIsRefused) {
  const RunResult r = run_sim("walk --legs 4 --seconds 1e-9 --json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("--seconds"), std::string::npos) << r.err;
}

TEST(SimConventions, OptionLikeValuesAreRefused) {
  const fs::path dir = temp_path("sim_optionlike");
  fs::create_directories(dir);
  const RunResult r = skitter::testing::run_command("cd '" + dir.string() + "' && '" + sim_path() +
                                                    "' " + kWalk + " --trace --help");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--trace needs a value"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir)) << "no file named --help";
  fs::remove_all(dir);
}

TEST(SimConventions, IntegersDoNotWrap) {
  const RunResult r = run_sim("crowd --count 4294967297 --seconds 0.2 --json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("'4294967297'"), std::string::npos) << r.err;
}

TEST(SimConventions, EchoedInputIsCutAndEscaped) {
  const RunResult r = run_sim("walk --terrain \"$(printf '\\033[2J%.0s' $(seq 1000))\" --json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "no raw escape byte";
  EXPECT_NE(r.err.find("\\x1b[2J"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 300u) << r.err;
}

}  // namespace
