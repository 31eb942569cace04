#include "skitter/render/image.hpp"

#include <cstring>
#include <stdexcept>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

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
