// A warmed-up FrameOutput allocates nothing on the C++ heap per frame on either side, caller or
// writer thread, for --discard, for PNG frames (each a new file, written through one
// core::AtomicFileWriter) and for a video (FFmpeg's buffers are C, not counted; a warmed-up
// encoder reuses them). This executable replaces the global operator new to count allocations,
// so it is its own test binary.

#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <filesystem>
#include <iterator>
#include <thread>

#include "frame_output.hpp"
#include "process_runner.hpp"

namespace skitter::frames {
namespace {

void run_frames(FrameOutput& output, int first, int count) {
  for (int k = first; k < first + count; ++k) {
    render::RgbaImage& image = output.next_buffer();
    image.pixels[std::size_t(k) * 4] = std::uint8_t(k);
    output.submit();
  }
}

TEST(FrameOutputNoAllocation, DiscardAllocatesNothingPerFrame) {
  FrameOutput output({.width = 64, .height = 64});
  run_frames(output, 0, 3);
  const long before = skitter::testing::allocation_count();
  run_frames(output, 3, 30);
  EXPECT_EQ(skitter::testing::allocation_count() - before, 0);
  output.finish();
}

TEST(FrameOutputNoAllocation, WarmedUpPngFramesAllocateNothing) {
  const std::filesystem::path dir = skitter::testing::temp_path("no_allocation_png");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    FrameOutput output({.width = 64, .height = 64, .png_dir = dir});
    run_frames(output, 0, 3);
    // Wait until the writer has written the warm-up frames (encoder and name buffers sized).
    while (output.frames_written() < 3) std::this_thread::yield();
    const long before = skitter::testing::allocation_count();
    run_frames(output, 3, 30);
    while (output.frames_written() < 33) std::this_thread::yield();
    EXPECT_EQ(skitter::testing::allocation_count() - before, 0);
    output.finish();
  }
  // Every frame is a whole file, and nothing else (no temporary) is left.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 33);
  EXPECT_GT(std::filesystem::file_size(dir / "frame_0032.png"), 0u);
  std::filesystem::remove_all(dir);
}

TEST(FrameOutputNoAllocation, AWarmedUpVideoAllocatesNothingPerFrame) {
  const std::filesystem::path file = skitter::testing::temp_path("no_allocation.mp4");
  {
    FrameOutput output({.width = 64, .height = 64, .video = file});
    run_frames(output, 0, 10);
    const long before = skitter::testing::allocation_count();
    run_frames(output, 10, 30);
    EXPECT_EQ(skitter::testing::allocation_count() - before, 0);
    output.finish();
    EXPECT_EQ(output.frames_written(), 40);
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace skitter::frames
