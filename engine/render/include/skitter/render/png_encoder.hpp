#pragma once
// RGBA8 images to PNG bytes, fast: unfiltered rows compressed by libdeflate at its fastest level
// (9 to 15 ms for a 1280x720 frame where stb took 110 to 120 ms, and a smaller file). The output
// is a function of the pixels alone, so the same frame gives the same bytes.

#include <cstdint>
#include <span>
#include <vector>

#include "skitter/render/image.hpp"

struct libdeflate_compressor;

namespace skitter::render {

// Keeps the compressor and its buffers: encoding another image of a size it has encoded before
// allocates nothing. One encoder per thread.
class PngEncoder {
 public:
  PngEncoder();
  ~PngEncoder();
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;

  // The whole PNG file; valid until the next encode. Throws render::Error for an image with no
  // pixels or a byte count that does not match its size.
  std::span<const std::uint8_t> encode(const RgbaImage& image);

 private:
  libdeflate_compressor* compressor_ = nullptr;
  std::vector<std::uint8_t> rows_;  // the image data stream: a filter byte, then each row
  std::vector<std::uint8_t> png_;
};

}  // namespace skitter::render
