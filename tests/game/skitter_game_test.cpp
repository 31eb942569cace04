// The game run as a user would: headless demo frames (visible spider that moves, identical across
// runs, validation clean, a few frames against goldens, the climb seen from the side), the contact
// sheet, a scripted windowed run under Xvfb, and bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "image_compare.hpp"
#include "process_runner.hpp"
#include "skitter/render/device.hpp"
#include "skitter/render/image.hpp"

namespace {

using skitter::render::read_png;
using skitter::render::RgbaImage;
using skitter::testing::ProcessResult;
using skitter::testing::run_command;
using skitter::testing::run_tool;
using skitter::testing::temp_path;

constexpr int kFrames = 24;

std::string frame(const std::string& dir, int i) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", i);
  return (std::filesystem::path(dir) / name).string();
}

// Pixels that are neither sky blue nor grass green: the spider's dark metal and grey legs have
// low saturation, which neither the sky nor the ground has.
int spider_like_pixels(const RgbaImage& image) {
  int n = 0;
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const auto p = image.at(x, y);
      const int hi = std::max({p.r, p.g, p.b}), lo = std::min({p.r, p.g, p.b});
      if (hi < 140 && hi - lo < 24) ++n;
    }
  }
  return n;
}

class HeadlessDemo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_a_ = new std::string(temp_path("demo_a"));
    dir_b_ = new std::string(temp_path("demo_b"));
    const std::string args =
        " --headless --frames " + std::to_string(kFrames) + " --size 192x108 --validate --out-dir ";
    *run_a_ = run_tool("skitter", args + "'" + *dir_a_ + "'");
    *run_b_ = run_tool("skitter", args + "'" + *dir_b_ + "'");
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_a_);
    std::filesystem::remove_all(*dir_b_);
  }
  static inline std::string* dir_a_ = nullptr;
  static inline std::string* dir_b_ = nullptr;
  static inline ProcessResult* run_a_ = new ProcessResult;
  static inline ProcessResult* run_b_ = new ProcessResult;
};

TEST_F(HeadlessDemo, RunsCleanUnderValidation) {
  ASSERT_EQ(run_a_->exit_code, 0) << run_a_->err;
  EXPECT_NE(run_a_->out.find("validation: 0 errors, 0 warnings\n"), std::string::npos)
      << run_a_->out;
  EXPECT_NE(run_a_->out.find("wrote 24 frames"), std::string::npos) << run_a_->out;
}

TEST_F(HeadlessDemo, SpiderIsVisibleAndMoves) {
  ASSERT_EQ(run_a_->exit_code, 0) << run_a_->err;
  const RgbaImage first = read_png(frame(*dir_a_, 0));
  const RgbaImage last = read_png(frame(*dir_a_, kFrames - 1));
  EXPECT_GT(spider_like_pixels(first), 150) << "the spider covers a visible patch of the frame";
  EXPECT_GT(spider_like_pixels(last), 150);
  // The spider walks: frames differ, most of all in the middle where the spider is.
  int changed_middle = 0, changed_total = 0;
  for (std::uint32_t y = 0; y < first.height; ++y) {
    for (std::uint32_t x = 0; x < first.width; ++x) {
      if (first.at(x, y) == last.at(x, y)) continue;
      ++changed_total;
      if (x > first.width / 3 && x < 2 * first.width / 3 && y > first.height / 4 &&
          y < 3 * first.height / 4) {
        ++changed_middle;
      }
    }
  }
  EXPECT_GT(changed_middle, 100);
  EXPECT_GT(changed_total, changed_middle);
}

TEST_F(HeadlessDemo, SameArgumentsGiveIdenticalFrames) {
  ASSERT_EQ(run_a_->exit_code, 0) << run_a_->err;
  ASSERT_EQ(run_b_->exit_code, 0) << run_b_->err;
  for (int i = 0; i < kFrames; ++i) {
    EXPECT_EQ(read_png(frame(*dir_a_, i)).pixels, read_png(frame(*dir_b_, i)).pixels)
        << "frame " << i;
  }
}

TEST_F(HeadlessDemo, FramesMatchTheirGoldens) {
  ASSERT_EQ(run_a_->exit_code, 0) << run_a_->err;
  // Goldens are per driver, as in the render suites: the game picks its device as a Device made
  // with the default description does, so that device's driver names the folder.
  const std::string driver = skitter::render::Device().info().driver_slug;
  for (const int i : {0, 12, 23}) {
    EXPECT_TRUE(skitter::render::testing::matches_golden(read_png(frame(*dir_a_, i)), driver,
                                                         "demo_frame_" + std::to_string(i)));
  }
}

// On the ground course, where the spider is the only caster in view (the built-in spider starts
// in the climbing yard, whose wall shades the ground before it): the creature file of the same
// spider, which does not climb.
TEST(SkitterGame, SunShadowDarkensTheGroundUnderTheSpider) {
  const std::string dir = temp_path("demo_no_shadows"), dir_on = temp_path("demo_shadows");
  const std::string args = " --headless --frames 13 --size 192x108 --validate --creature '" +
                           std::string(SKITTER_SOURCE_DIR) + "/assets/creatures/spider4.json'";
  const ProcessResult on = run_tool("skitter", args + " --out-dir '" + dir_on + "'");
  ASSERT_EQ(on.exit_code, 0) << on.err;
  const ProcessResult off = run_tool("skitter", args + " --shadows off --out-dir '" + dir + "'");
  ASSERT_EQ(off.exit_code, 0) << off.err;
  const RgbaImage with = read_png(frame(dir_on, 12));
  const RgbaImage without = read_png(frame(dir, 12));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(dir_on);
  // A shadow only takes light away: no pixel is brighter with it. The pixels it darkens lie under
  // the spider, which the follow camera keeps in the middle of the frame, and there are many.
  int darker = 0, darker_below_middle = 0, brighter = 0;
  for (std::uint32_t y = 0; y < with.height; ++y) {
    for (std::uint32_t x = 0; x < with.width; ++x) {
      const auto a = with.at(x, y), b = without.at(x, y);
      const int d = (a.r + a.g + a.b) - (b.r + b.g + b.b);
      if (d > 3) ++brighter;
      if (d >= -6) continue;
      ++darker;
      if (x > with.width / 4 && x < 3 * with.width / 4 && y > with.height / 2 &&
          y < 4 * with.height / 5) {
        ++darker_below_middle;
      }
    }
  }
  EXPECT_EQ(brighter, 0);
  EXPECT_GT(darker, 100) << "a visible shadow";
  EXPECT_GT(darker_below_middle, darker * 3 / 4) << "under the spider";
}

TEST_F(HeadlessDemo, WritesAContactSheetOfEveryKthFrame) {
  ASSERT_EQ(run_a_->exit_code, 0) << run_a_->err;
  const RgbaImage sheet = read_png((std::filesystem::path(*dir_a_) / "contact_sheet.png").string());
  // 24 frames, every 2nd: 12 thumbnails of 192x108, four to a row, 2 px gaps.
  EXPECT_EQ(sheet.width, 4 * 192 + 5 * 2u);
  EXPECT_EQ(sheet.height, 3 * 108 + 4 * 2u);
}

// The headless demo climbing, watched from the side with climb_view.script (the autopilot walks,
// the script only turns the camera): frames on the wall's face and under the overhang (where the
// climbing demo course is at 4.5 s and 7.7 s) against their goldens, validation clean. Small
// frames, as they are many.
TEST(SkitterGame, HeadlessDemoFramesShowTheClimb) {
  const std::string dir = temp_path("demo_climb");
  const ProcessResult r =
      run_tool("skitter", " --headless --demo --frames 232 --size 128x72 --validate --script '" +
                              std::string(SKITTER_SCRIPT_DIR) + "/climb_view.script' --out-dir '" +
                              dir + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("validation: 0 errors, 0 warnings\n"), std::string::npos) << r.out;
  const std::string driver = skitter::render::Device().info().driver_slug;
  for (const int i : {135, 231}) {
    EXPECT_TRUE(skitter::render::testing::matches_golden(read_png(frame(dir, i)), driver,
                                                         "demo_climb_frame_" + std::to_string(i)));
  }
  std::filesystem::remove_all(dir);
}

TEST(SkitterGame, ScriptedWindowRunUnderXvfbIsValidationClean) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed";
  const ProcessResult r =
      run_command("xvfb-run -a -s '-screen 0 1024x768x24' '" + std::string(SKITTER_BIN_DIR) +
                  "/skitter' --frames 120 --size 320x180 --validate --script '" +
                  std::string(SKITTER_SCRIPT_DIR) + "/tour.script'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("validation: 0 errors, 0 warnings"), std::string::npos) << r.out << r.err;
}

// The README's run command on a machine without a screen: no flags, no display.
TEST(SkitterGame, WithoutADisplayOrFlagsItRendersTheDemoHeadlessAndSaysWhere) {
  const std::string dir = temp_path("no_display");
  std::filesystem::create_directories(dir);
  const ProcessResult r = run_command("cd '" + dir + "' && env -u DISPLAY -u WAYLAND_DISPLAY '" +
                                      std::string(SKITTER_BIN_DIR) + "/skitter'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string frames = (std::filesystem::path(dir) / "skitter-frames").string();
  EXPECT_NE(r.out.find("no display"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(frames), std::string::npos) << "prints where the frames are: " << r.out;
  EXPECT_TRUE(std::filesystem::exists(frame(frames, 239)));
  EXPECT_FALSE(std::filesystem::exists(frame(frames, 240)));
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(frames) / "contact_sheet.png"));
  std::filesystem::remove_all(dir);
}

// --overlay: the F1 panel drawn into headless frames. The panel sits at the top left (ImGui
// window at (10, 10), 360 px wide, as tall as its widgets), so at 640x360 the columns right of
// x = 380 show only the scene and must match a run without the overlay exactly, while the panel's
// area differs in most pixels.
//
//   0          10        370 380                 640
//   +--------------------------------------------+ 0
//   |  +---------------+  |                      |
//   |  | sliders, plot |  |  identical to the    |
//   |  | and timings   |  |  run without overlay |
//   |  +---------------+  |                      |
//   +--------------------------------------------+ 360
class HeadlessOverlay : public ::testing::Test {
 protected:
  static constexpr int kOverlayFrames = 10;
  static void SetUpTestSuite() {
    dir_a_ = new std::string(temp_path("overlay_a"));
    dir_b_ = new std::string(temp_path("overlay_b"));
    dir_plain_ = new std::string(temp_path("overlay_plain"));
    const std::string args = " --headless --frames " + std::to_string(kOverlayFrames) +
                             " --size 640x360 --validate --out-dir ";
    *run_a_ = run_tool("skitter", args + "'" + *dir_a_ + "' --overlay");
    *run_b_ = run_tool("skitter", args + "'" + *dir_b_ + "' --overlay");
    *run_plain_ = run_tool("skitter", args + "'" + *dir_plain_ + "'");
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_a_);
    std::filesystem::remove_all(*dir_b_);
    std::filesystem::remove_all(*dir_plain_);
  }
  static inline std::string* dir_a_ = nullptr;
  static inline std::string* dir_b_ = nullptr;
  static inline std::string* dir_plain_ = nullptr;
  static inline ProcessResult* run_a_ = new ProcessResult;
  static inline ProcessResult* run_b_ = new ProcessResult;
  static inline ProcessResult* run_plain_ = new ProcessResult;
};

TEST_F(HeadlessOverlay, RunsCleanUnderValidation) {
  ASSERT_EQ(run_a_->exit_code, 0) << run_a_->err;
  EXPECT_NE(run_a_->out.find("validation: 0 errors, 0 warnings\n"), std::string::npos)
      << run_a_->out;
}

TEST_F(HeadlessOverlay, SameArgumentsGiveIdenticalFrames) {
  ASSERT_EQ(run_a_->exit_code, 0) << run_a_->err;
  ASSERT_EQ(run_b_->exit_code, 0) << run_b_->err;
  for (int i : {0, kOverlayFrames / 2, kOverlayFrames - 1}) {
    const RgbaImage a = read_png(frame(*dir_a_, i));
    const RgbaImage b = read_png(frame(*dir_b_, i));
    EXPECT_EQ(a.pixels, b.pixels) << "frame " << i;
  }
}

TEST_F(HeadlessOverlay, ChangesOnlyThePanelsArea) {
  ASSERT_EQ(run_a_->exit_code, 0) << run_a_->err;
  ASSERT_EQ(run_plain_->exit_code, 0) << run_plain_->err;
  for (int i : {0, kOverlayFrames - 1}) {
    const RgbaImage with = read_png(frame(*dir_a_, i));
    const RgbaImage without = read_png(frame(*dir_plain_, i));
    ASSERT_EQ(with.width, 640u);
    ASSERT_EQ(with.height, 360u);
    int outside_differs = 0, inside_differs = 0, inside = 0;
    for (std::uint32_t y = 0; y < with.height; ++y) {
      for (std::uint32_t x = 0; x < with.width; ++x) {
        const auto p = with.at(x, y), q = without.at(x, y);
        const bool differs = p.r != q.r || p.g != q.g || p.b != q.b;
        if (x >= 380) outside_differs += differs ? 1 : 0;
        if (x >= 20 && x < 360 && y >= 20 && y < 200) {
          ++inside;
          inside_differs += differs ? 1 : 0;
        }
      }
    }
    EXPECT_EQ(outside_differs, 0) << "frame " << i;
    // The panel's translucent background covers its whole area (widgets on top of it).
    EXPECT_GT(inside_differs, inside * 9 / 10) << "frame " << i;
  }
}

// F1 from a script, headless: the panel is in exactly the frames between the two taps. Compared
// with the same script without the taps, frames before 0.3 s and from 1.0 s on are identical
// (showing the panel changes nothing in the simulation), frames in between differ.
TEST(SkitterGame, ScriptedF1TogglesThePanelInHeadlessFrames) {
  const std::string with_f1 = temp_path("f1.script"), without_f1 = temp_path("no_f1.script");
  std::ofstream(with_f1) << "0.0 down W\n0.3 tap F1\n1.0 tap F1\n";
  std::ofstream(without_f1) << "0.0 down W\n";
  const std::string dir_f1 = temp_path("f1_frames"), dir_plain = temp_path("no_f1_frames");
  const std::string args = " --headless --frames 40 --size 640x360 --validate --script ";
  const ProcessResult a =
      run_tool("skitter", args + "'" + with_f1 + "' --out-dir '" + dir_f1 + "'");
  const ProcessResult b =
      run_tool("skitter", args + "'" + without_f1 + "' --out-dir '" + dir_plain + "'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(a.out.find("validation: 0 errors, 0 warnings"), std::string::npos) << a.out;
  // Frame i is at i / 30 s: the tap at 0.3 s shows the panel from frame 9, the one at 1.0 s
  // hides it from frame 30.
  for (int i : {0, 8, 9, 20, 29, 30, 39}) {
    const bool shown = i >= 9 && i < 30;
    const RgbaImage with = read_png(frame(dir_f1, i));
    const RgbaImage without = read_png(frame(dir_plain, i));
    if (shown) {
      EXPECT_NE(with.pixels, without.pixels) << "frame " << i << " should show the panel";
    } else {
      EXPECT_EQ(with.pixels, without.pixels) << "frame " << i << " should not show the panel";
    }
  }
  std::filesystem::remove_all(dir_f1);
  std::filesystem::remove_all(dir_plain);
}

TEST(SkitterGame, ScriptedWindowRunWithOverlayIsValidationClean) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed";
  const ProcessResult r =
      run_command("xvfb-run -a -s '-screen 0 1024x768x24' '" + std::string(SKITTER_BIN_DIR) +
                  "/skitter' --frames 60 --size 640x360 --validate --overlay --script '" +
                  std::string(SKITTER_SCRIPT_DIR) + "/tour.script'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("validation: 0 errors, 0 warnings"), std::string::npos) << r.out << r.err;
}

// --model: Fox.glb walks the demo course headless, skinned on the GPU from the retargeted rig.
class HeadlessModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(temp_path("model_frames"));
    *run_ = run_tool("skitter", " --headless --frames " + std::to_string(kFrames) +
                                    " --size 192x108 --validate --model '" + kFox +
                                    "' --out-dir '" + *dir_ + "'");
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(*dir_); }
  static inline const std::string kFox =
      std::string(SKITTER_SHARED_DIR) + "/testdata/models/Fox.glb";
  static inline std::string* dir_ = nullptr;
  static inline ProcessResult* run_ = new ProcessResult;
};

TEST_F(HeadlessModel, RunsCleanUnderValidation) {
  ASSERT_EQ(run_->exit_code, 0) << run_->err;
  EXPECT_NE(run_->out.find("validation: 0 errors, 0 warnings\n"), std::string::npos) << run_->out;
  EXPECT_NE(run_->out.find("wrote 24 frames"), std::string::npos) << run_->out;
  EXPECT_EQ(run_->err, "");
}

// Fox.glb is untextured: white and grey, which neither the sky, the grass nor the rocks are.
int fox_like_pixels(const RgbaImage& image, bool centre_only) {
  int n = 0;
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      if (centre_only && (x < image.width / 4 || x > 3 * image.width / 4 || y < image.height / 4 ||
                          y > 3 * image.height / 4)) {
        continue;
      }
      const auto p = image.at(x, y);
      const int hi = std::max({p.r, p.g, p.b}), lo = std::min({p.r, p.g, p.b});
      if (hi > 60 && hi - lo < 24) ++n;
    }
  }
  return n;
}

TEST_F(HeadlessModel, FoxIsFramedInTheCentreAndWalks) {
  ASSERT_EQ(run_->exit_code, 0) << run_->err;
  const RgbaImage first = read_png(frame(*dir_, 0));
  const RgbaImage last = read_png(frame(*dir_, kFrames - 1));
  // Framed for its size: a visible patch, nearly all of it in the middle half of the frame.
  for (const RgbaImage* image : {&first, &last}) {
    const int centre = fox_like_pixels(*image, true);
    const int all = fox_like_pixels(*image, false);
    EXPECT_GT(centre, 100) << "the fox covers a visible patch of the frame centre";
    EXPECT_GT(centre, all / 2) << centre << " of " << all << " in the middle";
  }
  int changed_middle = 0;
  for (std::uint32_t y = first.height / 4; y < 3 * first.height / 4; ++y) {
    for (std::uint32_t x = first.width / 4; x < 3 * first.width / 4; ++x) {
      if (first.at(x, y) != last.at(x, y)) ++changed_middle;
    }
  }
  EXPECT_GT(changed_middle, 100) << "the fox walks: its legs and the ground under it move";
}

TEST(SkitterGame, AModelThatCannotBeBoundIsOneLineAndExitCode3) {
  const std::string out = " --out-dir '" + temp_path("unbound_out") + "'";
  const std::string triangle =
      std::string(SKITTER_SOURCE_DIR) + "/tests/assets/fuzz/seeds/triangle.gltf";
  const ProcessResult r =
      run_tool("skitter", "--headless --frames 1 --model '" + triangle + "'" + out);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("skitter: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("triangle.gltf: cannot bind a creature: no skin"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const ProcessResult missing =
      run_tool("skitter", "--headless --frames 1 --model /nonexistent.glb" + out);
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
  EXPECT_NE(missing.err.find("/nonexistent.glb"), std::string::npos) << missing.err;
  const ProcessResult both = run_tool("skitter", "--legs 6 --model /nonexistent.glb" + out);
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("--model"), std::string::npos) << both.err;
}

TEST(SkitterGame, BadInputIsOneClearLineAndAnExitCodeBelow128) {
  const std::string bad_script = temp_path("bad.script");
  std::ofstream(bad_script) << "0 down W\n1 jump\n";
  const std::string out = " --out-dir '" + temp_path("bad_out") + "'";
  struct Case {
    std::string args;
    int code;
    const char* says;
  };
  const Case cases[] = {
      {"--legs 5", 2, "--legs"},
      {"--headless --frames 0", 2, "--frames"},
      {"--headless --frames 1 --script '" + bad_script + "'" + out, 3,
       "bad.script:2: unknown event 'jump'"},
      {"--headless --frames 1 --script /nonexistent.script" + out, 3, "/nonexistent.script"},
      {"--headless --frames 1 --assets /nonexistent" + out, 3, "/nonexistent/spider_4legs.glb"},
      {"--headless --frames 1 --creature /nonexistent.json" + out, 3, "/nonexistent.json"},
      {"--headless --frames 1 --creature '" + bad_script + "'" + out, 3, "bad.script"},
      {"--crowd 5000", 2, "--crowd"},
      {"--threads -1", 2, "--threads"},
      {"--shadows maybe", 2, "--shadows"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = run_tool("skitter", c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
  // Without a display, flags that ask for a window are refused with one line.
  const ProcessResult r = run_command("env -u DISPLAY -u WAYLAND_DISPLAY '" +
                                      std::string(SKITTER_BIN_DIR) + "/skitter' --frames 3");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  std::filesystem::remove(bad_script);
}

}  // namespace
