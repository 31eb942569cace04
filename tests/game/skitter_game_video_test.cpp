// The game's --video and --discard run as a user would; videos are read back by ffprobe.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "ffprobe.hpp"
#include "process_runner.hpp"

namespace {

namespace fs = std::filesystem;
using skitter::testing::ProcessResult;
using skitter::testing::temp_path;

std::string game_path() {
  return "'" + std::string(SKITTER_BIN_DIR) + "/skitter'";
}

// Runs the game in `dir` (created), so anything it writes by default lands there.
ProcessResult run_game_in(const fs::path& dir, const std::string& args) {
  fs::create_directories(dir);
  return skitter::testing::run_command("cd '" + dir.string() + "' && " + game_path() + args);
}

TEST(SkitterGameVideo, SixtyFrameMp4IsSixtyH264FramesAtTheRequestedSize) {
  if (const std::string why = skitter::testing::ffprobe_missing(); !why.empty())
    GTEST_SKIP() << why;
  const fs::path dir = temp_path("game_video");
  const ProcessResult r = run_game_in(dir, " --frames 60 --size 320x180 --video demo.mp4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("wrote 60 frames to demo.mp4"), std::string::npos) << r.out;
  const skitter::testing::ProbedVideo v = skitter::testing::ffprobe((dir / "demo.mp4").string());
  ASSERT_EQ(v.error, "");
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.width, 320);
  EXPECT_EQ(v.height, 180);
  EXPECT_EQ(v.frames, 60);
  EXPECT_FALSE(fs::exists(dir / "skitter-frames")) << "--video alone writes no PNGs";
  fs::remove_all(dir);
}

TEST(SkitterGameVideo, DiscardRendersAndWritesNothing) {
  const fs::path dir = temp_path("game_discard");
  const ProcessResult r = run_game_in(dir, " --frames 3 --size 64x64 --discard");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rendered 3 frames and wrote nothing"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(SkitterGameVideo, AVideoThatCannotBeWrittenIsOneLineAndExitOne) {
  ProcessResult r = skitter::testing::run_tool(
      "skitter", "--frames 2 --size 64x64 --video /nonexistent-dir/x.mp4");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "skitter: cannot write /nonexistent-dir/x.mp4: No such file or directory\n");
  // Past a file-size limit of 2 KiB part-way: no video and no temporary file left.
  const fs::path dir = temp_path("game_video_limit");
  fs::create_directories(dir);
  r = skitter::testing::run_with_file_size_limit(
      4, game_path() + " --frames 30 --size 320x180 --video '" + (dir / "x.mp4").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "skitter: cannot write " + (dir / "x.mp4").string() + ": File too large\n");
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(SkitterGameVideo, BadVideoArgumentsAreUsageErrors) {
  const fs::path dir = temp_path("game_video_usage");
  struct Case {
    const char* args;
    const char* says;
  };
  const Case cases[] = {
      {" --frames 1 --video x.avi", "--video needs a .mp4 (H.264) or .webm (VP9) file name"},
      {" --frames 1 --size 65x64 --video x.mp4", "--video needs an even --size"},
      {" --frames 1 --discard --out-dir d", "--discard writes nothing"},
      {" --frames 1 --discard --video x.mp4", "--discard writes nothing"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = run_game_in(dir, c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
