#include "skitter/render/image.hpp"

#include <cstring>
#include <stdexcept>

// Debian's libstb.so holds the implementations (shared with skitter::assets): no
// STB_*_IMPLEMENTATION here, or a second, differently configured copy would shadow it.
#include <stb_image.h>
#include <stb_image_write.h>

namespace skitter::render {

void write_png(const std::string& path, const RgbaImage& image) {
  if (image.width == 0 || image.height == 0 ||
      image.pixels.size() != std::size_t(image.width) * image.height * 4) {
    throw std::runtime_error("write_png: " + path + ": image has no pixels or a wrong byte count");
  }
  if (!stbi_write_png(path.c_str(), int(image.width), int(image.height), 4, image.pixels.data(),
                      int(image.width * 4))) {
    throw std::runtime_error("write_png: cannot write " + path);
  }
}

RgbaImage read_png(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (!data) {
    throw std::runtime_error("read_png: cannot read " + path + ": " + stbi_failure_reason());
  }
  RgbaImage image;
  image.width = std::uint32_t(width);
  image.height = std::uint32_t(height);
  image.pixels.assign(data, data + std::size_t(width) * height * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace skitter::render
