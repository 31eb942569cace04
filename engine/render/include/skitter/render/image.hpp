#pragma once
// An RGBA8 image in memory (what an offscreen frame reads back into) and PNG files.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/type_precision.hpp>

#include "skitter/render/error.hpp"

namespace skitter::render {

struct RgbaImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> pixels;  // rows top to bottom, 4 bytes a pixel

  glm::u8vec4 at(std::uint32_t x, std::uint32_t y) const {
    const std::uint8_t* p = &pixels[(std::size_t(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
};

// Throws render::Error naming the path for an image that cannot be encoded or a file that cannot
// be read; a failed write is core's core::WriteError ("cannot write PATH: reason", the one type
// for every output file) and leaves no partial file.
void write_png(const std::string& path, const RgbaImage& image);
RgbaImage read_png(const std::string& path);

}  // namespace skitter::render
