// The game's frames and contact sheet when they cannot be written, and the command-line
// conventions it shares with the other tools (--help, option-like values, exact sizes).

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "process_runner.hpp"

namespace {

namespace fs = std::filesystem;
using skitter::testing::ProcessResult;
using skitter::testing::run_tool;
using skitter::testing::run_with_file_size_limit;
using skitter::testing::temp_path;

std::string game_path() {
  return "'" + std::string(SKITTER_BIN_DIR) + "/skitter'";
}

std::uintmax_t largest_frame(const fs::path& dir) {
  std::uintmax_t largest = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind("frame_", 0) == 0) {
      largest = std::max(largest, e.file_size());
    }
  }
  return largest;
}

bool has_temporary_files(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind(".", 0) == 0) return true;
  }
  return false;
}

TEST(SkitterGameOutputs, FramePastTheFileSizeLimitIsExitOneAndNoPartialFile) {
  const fs::path dir = temp_path("game_limit_frames");
  fs::create_directories(dir);
  const ProcessResult r = run_with_file_size_limit(
      2, game_path() + " --headless --frames 2 --size 256x144 --out-dir '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const fs::path first = dir / "frame_0000.png";
  EXPECT_NE(r.err.find("skitter: cannot write " + first.string() + ": File too large"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(first));
  EXPECT_FALSE(has_temporary_files(dir));
  fs::remove_all(dir);
}

TEST(SkitterGameOutputs, ContactSheetPastTheFileSizeLimitIsExitOneAndNoPartialFile) {
  // The frames of a small run fit under a limit the contact sheet of 16 of them exceeds; the
  // limit is set from an unlimited run of the same (deterministic) frames.
  const std::string args = " --headless --frames 16 --size 32x32 --out-dir ";
  const fs::path free_dir = temp_path("game_sheet_free");
  ASSERT_EQ(run_tool("skitter", args + "'" + free_dir.string() + "'").exit_code, 0);
  const std::uintmax_t frame_bytes = largest_frame(free_dir);
  const std::uintmax_t sheet_bytes = fs::file_size(free_dir / "contact_sheet.png");
  fs::remove_all(free_dir);
  const int blocks = static_cast<int>((frame_bytes + 511) / 512);
  ASSERT_LT(static_cast<std::uintmax_t>(blocks) * 512, sheet_bytes);

  const fs::path dir = temp_path("game_sheet_limit");
  const ProcessResult r =
      run_with_file_size_limit(blocks, game_path() + args + "'" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + (dir / "contact_sheet.png").string() + ": File too large"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "frame_0015.png"));
  EXPECT_FALSE(fs::exists(dir / "contact_sheet.png"));
  EXPECT_FALSE(has_temporary_files(dir));
  fs::remove_all(dir);
}

TEST(SkitterGameConventions, HelpExitsZeroWithUsageOnStdout) {
  for (const char* args : {"--help", "-h", "--headless --help"}) {
    const ProcessResult r = run_tool("skitter", args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    EXPECT_EQ(r.out.rfind("usage: skitter", 0), 0u) << args << ": " << r.out;
  }
}

TEST(SkitterGameConventions, BadValuesAreNamedAndNothingIsWritten) {
  const fs::path dir = temp_path("game_values");
  fs::create_directories(dir);
  struct Case {
    const char* args;
    const char* says;
  };
  const Case cases[] = {
      {" --headless --frames 1 --size 4294967456x4294967386", "'4294967456x4294967386'"},
      {" --headless --frames 1 --out-dir --help", "--out-dir needs a value"},
      {" --headless --frames 4294967297", "'4294967297'"},
      {" --headless --frames 1 --script --demo", "--script needs a value"},
  };
  for (const Case& c : cases) {
    const ProcessResult r =
        skitter::testing::run_command("cd '" + dir.string() + "' && " + game_path() + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "no folder named --help, no frames";
  fs::remove_all(dir);
}

}  // namespace
