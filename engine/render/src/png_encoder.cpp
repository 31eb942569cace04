#include "skitter/render/png_encoder.hpp"

#include <libdeflate.h>

#include <cstring>
#include <new>

namespace skitter::render {

namespace {

// libdeflate's level 1: the fastest; rendered frames still come out smaller than stb's.
constexpr int kCompressionLevel = 1;
constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void put_u32(std::uint8_t* p, std::uint32_t v) {
  p[0] = std::uint8_t(v >> 24);
  p[1] = std::uint8_t(v >> 16);
  p[2] = std::uint8_t(v >> 8);
  p[3] = std::uint8_t(v);
}

// A chunk of `length` data bytes already at png[at + 8...]: writes its length, type and CRC
// (of type and data); returns the offset past it.
std::size_t finish_chunk(std::vector<std::uint8_t>& png, std::size_t at, const char type[4],
                         std::size_t length) {
  put_u32(&png[at], std::uint32_t(length));
  std::memcpy(&png[at + 4], type, 4);
  const std::uint32_t crc = libdeflate_crc32(0, &png[at + 4], length + 4);
  put_u32(&png[at + 8 + length], crc);
  return at + 12 + length;
}

}  // namespace

PngEncoder::PngEncoder() : compressor_(libdeflate_alloc_compressor(kCompressionLevel)) {
  if (!compressor_) throw std::bad_alloc();
}

PngEncoder::~PngEncoder() {
  libdeflate_free_compressor(compressor_);
}

std::span<const std::uint8_t> PngEncoder::encode(const RgbaImage& image) {
  const std::size_t row = std::size_t(image.width) * 4;
  if (image.width == 0 || image.height == 0 || image.pixels.size() != row * image.height) {
    throw Error("PNG: image has no pixels or a wrong byte count");
  }
  // Filter type 0 (None) on every row: filtering would cost more time than it saves here.
  rows_.resize((row + 1) * image.height);
  for (std::uint32_t y = 0; y < image.height; ++y) {
    std::uint8_t* out = &rows_[y * (row + 1)];
    out[0] = 0;
    std::memcpy(out + 1, &image.pixels[y * row], row);
  }
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor_, rows_.size());
  // signature, IHDR (13 bytes), IDAT, IEND: each chunk adds 12 bytes around its data.
  png_.resize(8 + (12 + 13) + (12 + bound) + 12);
  std::memcpy(png_.data(), kSignature, 8);
  std::uint8_t* ihdr = &png_[16];
  put_u32(ihdr, image.width);
  put_u32(ihdr + 4, image.height);
  ihdr[8] = 8;   // bit depth
  ihdr[9] = 6;   // colour type: RGBA
  ihdr[10] = 0;  // deflate
  ihdr[11] = 0;  // filter method 0
  ihdr[12] = 0;  // not interlaced
  std::size_t at = finish_chunk(png_, 8, "IHDR", 13);
  const std::size_t compressed =
      libdeflate_zlib_compress(compressor_, rows_.data(), rows_.size(), &png_[at + 8], bound);
  if (compressed == 0) throw Error("PNG: libdeflate could not compress the image");
  at = finish_chunk(png_, at, "IDAT", compressed);
  at = finish_chunk(png_, at, "IEND", 0);
  return {png_.data(), at};
}

}  // namespace skitter::render
