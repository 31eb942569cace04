// skitter-view --frames with --video and --discard, run as a user would; videos are read back by
// ffprobe.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "ffprobe.hpp"
#include "process_runner.hpp"
#include "view_test_models.hpp"

namespace {

namespace fs = std::filesystem;
using skitter::testing::model_argument;
using skitter::testing::ProcessResult;
using skitter::testing::run_tool;
using skitter::testing::temp_path;

TEST(SkitterViewVideo, SixtyFrameMp4IsSixtyH264FramesAtTheRequestedSize) {
  if (const std::string why = skitter::testing::ffprobe_missing(); !why.empty())
    GTEST_SKIP() << why;
  const fs::path dir = temp_path("view_video");
  fs::create_directories(dir);
  const fs::path file = dir / "fox.mp4";
  const ProcessResult r =
      run_tool("skitter-view", model_argument("Fox.glb") + " --frames 60 --size 160x120 --video '" +
                                   file.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const skitter::testing::ProbedVideo v = skitter::testing::ffprobe(file.string());
  ASSERT_EQ(v.error, "");
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.width, 160);
  EXPECT_EQ(v.height, 120);
  EXPECT_EQ(v.frames, 60);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), {}), 1) << "the video, nothing else";
  fs::remove_all(dir);
}

TEST(SkitterViewVideo, WebmIsVp9AndPngsComeAlongWithOutDir) {
  if (const std::string why = skitter::testing::ffprobe_missing(); !why.empty())
    GTEST_SKIP() << why;
  const fs::path dir = temp_path("view_webm");
  const fs::path file = temp_path("fox.webm");
  const ProcessResult r =
      run_tool("skitter-view", model_argument("Fox.glb") + " --frames 5 --size 64x64 --video '" +
                                   file.string() + "' --out-dir '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const skitter::testing::ProbedVideo v = skitter::testing::ffprobe(file.string());
  ASSERT_EQ(v.error, "");
  EXPECT_EQ(v.codec, "vp9");
  EXPECT_EQ(v.frames, 5);
  EXPECT_TRUE(fs::exists(dir / "frame_0004.png"));
  fs::remove_all(dir);
  fs::remove(file);
}

TEST(SkitterViewVideo, DiscardRendersAndWritesNothing) {
  const fs::path dir = temp_path("view_discard");
  fs::create_directories(dir);
  const ProcessResult r = skitter::testing::run_command(
      "cd '" + dir.string() + "' && '" + std::string(SKITTER_BIN_DIR) + "/skitter-view' " +
      model_argument("Fox.glb") + " --frames 3 --size 64x64 --discard");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(SkitterViewVideo, BadVideoArgumentsAreNamed) {
  struct Case {
    std::string args;
    int code;
    const char* says;
  };
  const Case cases[] = {
      {" --frames 2 --video x.avi", 2, "--video needs a .mp4 (H.264) or .webm (VP9) file name"},
      {" --frames 2 --size 63x64 --video x.mp4", 2, "--video needs an even --size"},
      {" --video x.mp4", 2, "--video needs --frames"},
      {" --discard", 2, "--discard needs --frames"},
      {" --frames 2 --discard --video x.mp4", 2, "--discard writes nothing"},
      {" --frames 2 --video /nonexistent-dir/x.mp4", 1,
       "skitter-view: cannot write /nonexistent-dir/x.mp4: No such file or directory"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = run_tool("skitter-view", model_argument("Fox.glb") + c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
}

}  // namespace
