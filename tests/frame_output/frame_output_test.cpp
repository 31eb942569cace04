// FrameOutput: what goes in comes out, in order, as PNGs that decode to the submitted pixels and as
// a video of the same frames; a failed write on the writer thread reaches the caller.

#include "frame_output.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "process_runner.hpp"
#include "skitter/core/atomic_file.hpp"

namespace skitter::frames {
namespace {

namespace fs = std::filesystem;

// Frame k: every pixel differs from frame k - 1, so a swapped or repeated frame shows.
void fill(render::RgbaImage& image, int k) {
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = std::uint8_t((i * 13 + std::size_t(k) * 71) % 251);
  }
}

TEST(FrameOutput, PngsAndVideoGetEveryFrameInOrder) {
  const fs::path dir = skitter::testing::temp_path("frame_output");
  fs::create_directories(dir);
  constexpr int kFrames = 12;
  {
    // Two buffers for twelve frames: the caller waits for the writer, which must not lose any.
    FrameOutput output({.width = 64,
                        .height = 48,
                        .png_dir = dir,
                        .video = dir / "frames.mp4",
                        .fps = 30.0,
                        .buffers = 2});
    EXPECT_FALSE(output.discards());
    for (int k = 0; k < kFrames; ++k) {
      render::RgbaImage& image = output.next_buffer();
      ASSERT_EQ(image.width, 64u);
      ASSERT_EQ(image.pixels.size(), 64u * 48u * 4u);
      fill(image, k);
      output.submit();
    }
    output.finish();
    EXPECT_EQ(output.frames_written(), kFrames);
    EXPECT_FALSE(output.video_encoder().empty());
  }
  render::RgbaImage expected{64, 48, std::vector<std::uint8_t>(64 * 48 * 4)};
  for (int k = 0; k < kFrames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    fill(expected, k);
    EXPECT_EQ(render::read_png((dir / name).string()).pixels, expected.pixels) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "frame_0012.png"));
  EXPECT_GT(fs::file_size(dir / "frames.mp4"), 0u);
  fs::remove_all(dir);
}

TEST(FrameOutput, DiscardWritesNothing) {
  const fs::path dir = skitter::testing::temp_path("frame_output_discard");
  fs::create_directories(dir);
  FrameOutput output({.width = 16, .height = 16});
  EXPECT_TRUE(output.discards());
  for (int k = 0; k < 5; ++k) {
    fill(output.next_buffer(), k);
    output.submit();
  }
  output.finish();
  EXPECT_EQ(output.frames_written(), 0);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(FrameOutput, AFailedWriteOnTheWriterThreadReachesTheCaller) {
  FrameOutput output({.width = 16, .height = 16, .png_dir = fs::path("/nonexistent-dir")});
  std::string message;
  try {
    for (int k = 0; k < 20; ++k) {
      fill(output.next_buffer(), k);
      output.submit();
    }
    output.finish();
  } catch (const core::WriteError& e) {
    message = e.what();
  }
  EXPECT_EQ(message, "cannot write /nonexistent-dir/frame_0000.png: No such file or directory");
}

TEST(FrameOutput, AVideoThatCannotBeCreatedFailsAtOnce) {
  EXPECT_THROW(
      FrameOutput({.width = 16, .height = 16, .video = fs::path("/nonexistent-dir/v.mp4")}),
      core::WriteError);
}

}  // namespace
}  // namespace skitter::frames
