#include "skitter/render/image.hpp"

#include <cstring>
#include <stdexcept>
#include <string_view>

#include "skitter/core/atomic_file.hpp"
#include "skitter/render/error.hpp"
#include "skitter/render/png_encoder.hpp"

// Debian's libstb.so holds the implementation (shared with skitter::assets): no
// STB_IMAGE_IMPLEMENTATION here, or a second, differently configured copy would shadow it.
#include <stb_image.h>

namespace skitter::render {

void write_png(const std::string& path, const RgbaImage& image) {
  if (image.width == 0 || image.height == 0 ||
      image.pixels.size() != std::size_t(image.width) * image.height * 4) {
    throw Error("write_png: " + path + ": image has no pixels or a wrong byte count");
  }
  // Encoded in memory, then written whole or not at all.
  PngEncoder encoder;
  core::write_file_atomically(path, encoder.encode(image));
}

RgbaImage read_png(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (!data) {
    throw Error("read_png: cannot read " + path + ": " + stbi_failure_reason());
  }
  RgbaImage image;
  image.width = std::uint32_t(width);
  image.height = std::uint32_t(height);
  image.pixels.assign(data, data + std::size_t(width) * height * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace skitter::render
