// skitter-view's PNGs when they cannot be written, and the command-line conventions it shares
// with the other tools (--help, option-like values, exact sizes).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "process_runner.hpp"
#include "view_test_models.hpp"

namespace {

namespace fs = std::filesystem;
using skitter::testing::model_argument;
using skitter::testing::ProcessResult;
using skitter::testing::run_tool;
using skitter::testing::temp_path;

std::string view_path() {
  return "'" + std::string(SKITTER_BIN_DIR) + "/skitter-view'";
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SkitterViewOutputs, FullDiskIsExitOneNamingTheFile) {
  const ProcessResult r =
      run_tool("skitter-view", model_argument("Fox.glb") + " --size 64x64 --out /dev/full");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("skitter-view: cannot write /dev/full: No space left on device"),
            std::string::npos)
      << r.err;
}

TEST(SkitterViewOutputs, FileSizeLimitLeavesTheOldFileAndNoPartialOne) {
  const fs::path dir = temp_path("view_limit");
  fs::create_directories(dir);
  const fs::path out = dir / "fox.png";
  std::ofstream(out) << "old";
  const ProcessResult r = skitter::testing::run_with_file_size_limit(
      2, view_path() + " " + model_argument("Fox.glb") + " --size 256x256 --out '" + out.string() +
             "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + out.string() + ": File too large"), std::string::npos)
      << r.err;
  EXPECT_EQ(read_all(out), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), {}), 1) << "no temporary file left";
  fs::remove_all(dir);
}

TEST(SkitterViewConventions, HelpExitsZeroWithUsageOnStdout) {
  for (const char* args : {"--help", "-h", "model.glb --help"}) {
    const ProcessResult r = run_tool("skitter-view", args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    EXPECT_EQ(r.out.rfind("usage: skitter-view", 0), 0u) << args << ": " << r.out;
  }
}

TEST(SkitterViewConventions, BadValuesAreNamedAndNothingIsWritten) {
  const fs::path dir = temp_path("view_values");
  fs::create_directories(dir);
  struct Case {
    std::string args;
    const char* says;
  };
  const Case cases[] = {
      {" --size 4294967456x4294967386", "'4294967456x4294967386'"},
      {" --out --help", "--out needs a value"},
      {" --frames 4294967297 --out-dir d", "'4294967297'"},
      {" --frames 2.5 --out-dir d", "'2.5'"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = skitter::testing::run_command(
        "cd '" + dir.string() + "' && " + view_path() + " " + model_argument("Fox.glb") + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "no file named --help, no frames";
  fs::remove_all(dir);
}

}  // namespace
