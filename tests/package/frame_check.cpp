// skitter-frame-check FILE.png WIDTH HEIGHT: checks that the README's draw_model example drew a
// framed model: the PNG has the size asked for, its border is all background (the top-left pixel's
// colour: nothing is cut off), and the model covers a good part of the middle and of the frame.
// Prints what it measured; exit 0 when the frame passes, 1 with the reason when it does not.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "skitter/render/image.hpp"

namespace {

// More than 16/255 in some channel from the background: not the clear colour.
bool differs(const glm::u8vec4& a, const glm::u8vec4& b) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(int(a[c]) - int(b[c])) > 16) return true;
  }
  return false;
}

int fail(const std::string& why) {
  std::fprintf(stderr, "skitter-frame-check: %s\n", why.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) return fail("usage: skitter-frame-check FILE.png WIDTH HEIGHT");
  skitter::render::RgbaImage image;
  try {
    image = skitter::render::read_png(argv[1]);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  const auto width = std::strtoul(argv[2], nullptr, 10),
             height = std::strtoul(argv[3], nullptr, 10);
  if (image.width != width || image.height != height) {
    return fail("the image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                ", not " + argv[2] + "x" + argv[3]);
  }
  const glm::u8vec4 background = image.at(0, 0);
  std::size_t border_hits = 0, middle_hits = 0, all_hits = 0, middle = 0;
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const bool hit = differs(image.at(x, y), background);
      const bool border = x == 0 || y == 0 || x + 1 == image.width || y + 1 == image.height;
      const bool in_middle = 3 * x >= image.width && 3 * x < 2 * image.width &&
                             3 * y >= image.height && 3 * y < 2 * image.height;
      border_hits += hit && border;
      all_hits += hit;
      middle += in_middle;
      middle_hits += hit && in_middle;
    }
  }
  const double middle_share = double(middle_hits) / double(middle);
  const double share = double(all_hits) / double(image.width * image.height);
  std::printf(
      "background %d,%d,%d; model pixels: %.1f%% of the middle third, %.1f%% of the frame; "
      "%zu on the border\n",
      background.r, background.g, background.b, 100 * middle_share, 100 * share, border_hits);
  if (border_hits > 0) return fail("the model touches the border: it is not framed");
  // A framed model fills the middle of the frame; a blank or uniform image has nothing there.
  if (middle_share < 0.25) return fail("the middle third is mostly background");
  if (share < 0.05) return fail("the model covers under 5% of the frame");
  return 0;
}
