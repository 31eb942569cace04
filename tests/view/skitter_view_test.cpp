// skitter-view run as a user would: frames a real model, writes PNGs, reports validation, and
// turns bad input into one line and an exit code below 128.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "process_runner.hpp"
#include "skitter/render/image.hpp"
#include "view_test_models.hpp"

namespace {

using skitter::testing::model_argument;
using skitter::testing::ProcessResult;
using skitter::testing::run_tool;
using skitter::testing::temp_path;

int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(SkitterView, RendersAFramedModelAndReportsCleanValidation) {
  const std::string out = temp_path("cesium.png");
  const ProcessResult r =
      run_tool("skitter-view", model_argument("CesiumMan.gltf") +
                                   " --time 0.5 --size 96x64 --out '" + out + "' --validate");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "validation: 0 errors, 0 warnings\n");
  const skitter::render::RgbaImage image = skitter::render::read_png(out);
  EXPECT_EQ(image.width, 96u);
  EXPECT_EQ(image.height, 64u);
  // Framed: the model covers a good part of the frame, and it is not cut off at the borders
  // (the border rows and columns are background).
  const auto background = image.at(0, 0);
  int covered = 0;
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const bool bg = image.at(x, y) == background;
      covered += bg ? 0 : 1;
      if (x == 0 || y == 0 || x + 1 == image.width || y + 1 == image.height) {
        EXPECT_TRUE(bg) << x << "," << y;
      }
    }
  }
  EXPECT_GT(covered, static_cast<int>(image.width * image.height) / 20);
  std::filesystem::remove(out);
}

TEST(SkitterView, WritesNumberedFramesOfTheAnimation) {
  const std::string dir = temp_path("frames");
  const ProcessResult r =
      run_tool("skitter-view", model_argument("Fox.glb") +
                                   " --frames 3 --fps 4 --size 64x64 --out-dir '" + dir + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"frame_0000.png", "frame_0001.png", "frame_0002.png"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / f)) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(dir) / "frame_0003.png"));
  // The fox moves between frames a quarter second apart.
  const auto a =
      skitter::render::read_png((std::filesystem::path(dir) / "frame_0000.png").string());
  const auto b =
      skitter::render::read_png((std::filesystem::path(dir) / "frame_0002.png").string());
  EXPECT_NE(a.pixels, b.pixels);
  std::filesystem::remove_all(dir);
}

TEST(SkitterView, BadInputGivesOneLineAndAnExitCodeBelow128) {
  const std::string bad_file = temp_path("broken.gltf");
  {
    // Accessor 0 names bufferView 3 of a file with one.
    std::ofstream(bad_file) << R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="}],
      "bufferViews": [{"buffer": 0, "byteLength": 4}],
      "accessors": [{"bufferView": 3, "componentType": 5126, "count": 1, "type": "SCALAR"}]})";
  }
  struct Case {
    std::string args;
    int code;
    const char* says;
  };
  const Case cases[] = {
      {"", 2, "no MODEL"},
      {model_argument("Fox.glb") + " --size 0x10", 2, "--size"},
      {model_argument("Fox.glb") + " --time nan", 2, "--time"},
      {model_argument("Fox.glb") + " --frames 2", 2, "--out-dir"},
      {model_argument("Fox.glb") + " --bogus", 2, "--bogus"},
      {model_argument("Fox.glb") + " --shadows 1", 2, "--shadows"},
      {model_argument("Fox.glb") + " --shading flat", 2, "--shading"},
      // With --out in the temp folder, so a wrongly accepted file leaves nothing in the cwd.
      {"/nonexistent/model.glb --out '" + temp_path("none.png") + "'", 3, "model.glb"},
      {"'" + bad_file + "' --out '" + temp_path("broken.png") + "'", 3, "/accessors/0"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = run_tool("skitter-view", c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
    // One line saying what was wrong (usage errors add the usage text after it).
    if (c.code != 2) {
      EXPECT_EQ(count_lines(r.err), 1) << r.err;
    }
  }
  std::filesystem::remove(bad_file);
}

TEST(SkitterView, NoVulkanDriverIsOneClearError) {
  const ProcessResult r = skitter::testing::run_command(
      "VK_DRIVER_FILES=/nonexistent/icd.json VK_ICD_FILENAMES=/nonexistent/icd.json '" +
      std::string(SKITTER_BIN_DIR) + "/skitter-view' " + model_argument("Fox.glb") + " --out '" +
      temp_path("none.png") + "'");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
}

// skitter-view names each fallback once and renders cleanly; a model the bridge refuses is bad
// input (exit 3, one line), not a crash or exit 1.
TEST(SkitterView, FallbacksAreNamedOnceAndRefusalsExit3) {
  const std::string seeds = std::string(SKITTER_FUZZ_SEEDS_DIR) + "/";
  for (const char* file : {"texcoord1.gltf", "texture_no_source.gltf"}) {
    const auto r = run_tool("skitter-view", "'" + seeds + file + "' --size 32x32 --out '" +
                                                temp_path("fallback.png") + "' --validate");
    EXPECT_EQ(r.exit_code, 0) << file << ": " << r.err;
    EXPECT_EQ(r.out, "validation: 0 errors, 0 warnings\n") << file;
    EXPECT_EQ(r.err.rfind("skitter-view: skipped material 0: base colour texture", 0), 0u)
        << file << ": " << r.err;
  }
  // The old seed's primitive has one index: not a whole triangle.
  const auto r = run_tool("skitter-view",
                          "'" + seeds + "skin_anim.gltf' --out '" + temp_path("none.png") + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("not a multiple of 3"), std::string::npos) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
}

}  // namespace
