#pragma once
// Image comparison in the manner of Filament's renderdiff: a pixel fails when any channel differs
// by more than `channel_tolerance`; the images match when at most `max_failing_fraction` of the
// pixels fail. Golden images are per driver (golden/<driver>/<name>.png); SKITTER_APPROVE_GOLDENS=1
// (cmake/approve-goldens.sh) writes the actual images as the new goldens.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <glm/vec3.hpp>

#include "skitter/render/image.hpp"

namespace skitter::render::testing {

struct ImageDiff {
  bool same_size = false;
  int max_channel_diff = 0;
  std::size_t failing_pixels = 0;
  std::size_t pixel_count = 0;
};

inline ImageDiff compare_images(const RgbaImage& actual, const RgbaImage& expected,
                                int channel_tolerance) {
  ImageDiff diff;
  diff.same_size = actual.width == expected.width && actual.height == expected.height &&
                   actual.pixels.size() == expected.pixels.size();
  if (!diff.same_size) return diff;
  diff.pixel_count = std::size_t(actual.width) * actual.height;
  for (std::size_t p = 0; p < diff.pixel_count; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      worst = std::max(worst,
                       std::abs(int(actual.pixels[p * 4 + c]) - int(expected.pixels[p * 4 + c])));
    }
    diff.max_channel_diff = std::max(diff.max_channel_diff, worst);
    if (worst > channel_tolerance) ++diff.failing_pixels;
  }
  return diff;
}

inline bool images_match(const ImageDiff& diff, double max_failing_fraction) {
  return diff.same_size &&
         double(diff.failing_pixels) <= max_failing_fraction * double(diff.pixel_count);
}

// Per pixel: the absolute difference scaled by 8 (so small errors show), failing pixels in red.
inline RgbaImage difference_image(const RgbaImage& actual, const RgbaImage& expected,
                                  int channel_tolerance) {
  RgbaImage out{actual.width, actual.height, std::vector<std::uint8_t>(actual.pixels.size(), 255)};
  for (std::size_t p = 0; p < out.pixels.size() / 4; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(actual.pixels[p * 4 + c]) - int(expected.pixels[p * 4 + c]));
      worst = std::max(worst, d);
      out.pixels[p * 4 + c] = std::uint8_t(std::min(255, d * 8));
    }
    if (worst > channel_tolerance) {
      out.pixels[p * 4 + 0] = 255;
      out.pixels[p * 4 + 1] = 0;
      out.pixels[p * 4 + 2] = 0;
    }
  }
  return out;
}

// Pixel (i, j)'s colour channels against `expected` (linear 0..1, clamped), within `tolerance`
// of 255.
inline ::testing::AssertionResult pixel_near(const RgbaImage& image, int i, int j,
                                             const glm::vec3& expected, float tolerance = 2.0f) {
  const glm::u8vec4 p = image.at(i, j);
  for (int c = 0; c < 3; ++c) {
    const float want = std::clamp(expected[c], 0.0f, 1.0f) * 255.0f;
    if (std::abs(float(p[c]) - want) > tolerance) {
      return ::testing::AssertionFailure()
             << "pixel (" << i << ", " << j << ") channel " << c << " = " << int(p[c])
             << ", expected " << want << " (+-" << tolerance << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

struct GoldenTolerance {
  int channel = 5;                  // 5/255 per channel
  double failing_fraction = 0.001;  // 0.1% of the pixels
};

inline std::filesystem::path output_dir() {
  std::filesystem::path dir = SKITTER_RENDER_OUT_DIR;
  std::filesystem::create_directories(dir);
  return dir;
}

// Compares against golden/<driver>/<name>.png. On failure (or a missing golden) writes
// <name>.actual.png and <name>.diff.png under the build's image_out folder.
inline ::testing::AssertionResult matches_golden(const RgbaImage& actual, const std::string& driver,
                                                 const std::string& name,
                                                 GoldenTolerance tolerance = {}) {
  const std::filesystem::path golden =
      std::filesystem::path(SKITTER_GOLDEN_DIR) / driver / (name + ".png");
  const char* approve = std::getenv("SKITTER_APPROVE_GOLDENS");
  if (approve && std::string(approve) == "1") {
    std::filesystem::create_directories(golden.parent_path());
    write_png(golden.string(), actual);
    return ::testing::AssertionSuccess() << "approved " << golden;
  }
  const std::filesystem::path actual_path = output_dir() / (name + ".actual.png");
  if (!std::filesystem::exists(golden)) {
    write_png(actual_path.string(), actual);
    return ::testing::AssertionFailure()
           << "no golden " << golden << " for driver " << driver << "; the actual image is "
           << actual_path << "; look at it, then approve with cmake/approve-goldens.sh";
  }
  const RgbaImage expected = read_png(golden.string());
  const ImageDiff diff = compare_images(actual, expected, tolerance.channel);
  if (images_match(diff, tolerance.failing_fraction)) return ::testing::AssertionSuccess();
  write_png(actual_path.string(), actual);
  const std::filesystem::path diff_path = output_dir() / (name + ".diff.png");
  if (diff.same_size)
    write_png(diff_path.string(), difference_image(actual, expected, tolerance.channel));
  return ::testing::AssertionFailure()
         << name << " differs from " << golden << ": " << diff.failing_pixels << " of "
         << diff.pixel_count << " pixels off by more than " << tolerance.channel << "/255 (max "
         << diff.max_channel_diff << "/255" << (diff.same_size ? "" : ", size differs")
         << "); actual " << actual_path << ", diff " << diff_path;
}

}  // namespace skitter::render::testing
