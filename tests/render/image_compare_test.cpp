// The renderdiff-style comparison used by the golden tests, and PNG round trips.

#include "image_compare.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "skitter/core/atomic_file.hpp"

namespace skitter::render::testing {
namespace {

RgbaImage grey(std::uint32_t size, std::uint8_t value) {
  return {size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4, value)};
}

TEST(ImageCompare, IdenticalImagesMatch) {
  const ImageDiff d = compare_images(grey(100, 7), grey(100, 7), 5);
  EXPECT_TRUE(images_match(d, 0.001));
  EXPECT_EQ(d.max_channel_diff, 0);
}

TEST(ImageCompare, ToleranceIsPerChannelAndPerPixelCount) {
  // 100x100 = 10000 pixels; 0.1% = 10 pixels may fail.
  RgbaImage a = grey(100, 100);
  const RgbaImage b = grey(100, 100);
  a.pixels[0] = 105;  // 5/255: within tolerance
  ImageDiff d = compare_images(a, b, 5);
  EXPECT_EQ(d.failing_pixels, 0u);
  for (int p = 0; p < 10; ++p) a.pixels[p * 4 + 1] = 106;  // 10 pixels off by 6
  d = compare_images(a, b, 5);
  EXPECT_EQ(d.failing_pixels, 10u);
  EXPECT_TRUE(images_match(d, 0.001));
  a.pixels[10 * 4 + 2] = 0;  // the 11th
  d = compare_images(a, b, 5);
  EXPECT_EQ(d.failing_pixels, 11u);
  EXPECT_EQ(d.max_channel_diff, 100);
  EXPECT_FALSE(images_match(d, 0.001));
}

TEST(ImageCompare, DifferentSizesNeverMatch) {
  EXPECT_FALSE(images_match(compare_images(grey(10, 0), grey(11, 0), 5), 1.0));
}

TEST(ImageCompare, DifferenceImageMarksFailingPixelsRed) {
  RgbaImage a = grey(2, 100);
  a.pixels[0] = 200;
  a.pixels[4] = 102;
  const RgbaImage diff = difference_image(a, grey(2, 100), 5);
  EXPECT_EQ(diff.at(0, 0), glm::u8vec4(255, 0, 0, 255));
  EXPECT_EQ(diff.at(1, 0), glm::u8vec4(16, 0, 0, 255));
}

TEST(Png, RoundTrips) {
  RgbaImage image = grey(3, 0);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::uint8_t(i * 7);
  const std::string path = (output_dir() / "roundtrip.png").string();
  write_png(path, image);
  const RgbaImage back = read_png(path);
  EXPECT_EQ(back.width, 3u);
  EXPECT_EQ(back.pixels, image.pixels);
  std::filesystem::remove(path);
}

TEST(Png, ReportsUnreadableAndUnwritableFiles) {
  EXPECT_THROW(read_png("/nonexistent/no.png"), render::Error);
  EXPECT_THROW(write_png("/nonexistent/dir/no.png", grey(2, 0)), core::WriteError);
  EXPECT_THROW(write_png(output_dir() / "empty.png", RgbaImage{}), render::Error);
}

}  // namespace
}  // namespace skitter::render::testing
