// PngEncoder: the files decode (with stb, an independent decoder) to exactly the pixels encoded,
// the same pixels give the same bytes, and every chunk's CRC-32 matches one computed here bit by
// bit from the PNG specification (stb does not check CRCs).

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <stb_image.h>

#include "image_compare.hpp"
#include "render_fixture.hpp"
#include "skitter/render/image.hpp"
#include "skitter/render/png_encoder.hpp"
#include "test_meshes.hpp"

namespace skitter::render::testing {
namespace {

// Every channel varies, alpha included, with no pattern deflate could reduce to nothing.
RgbaImage noise_image(std::uint32_t width, std::uint32_t height) {
  RgbaImage image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
  std::uint32_t state = 12345;
  for (std::uint8_t& b : image.pixels) {
    state = state * 1664525u + 1013904223u;
    b = std::uint8_t(state >> 24);
  }
  return image;
}

RgbaImage decode_with_stb(std::span<const std::uint8_t> png) {
  int width = 0, height = 0, channels = 0;
  unsigned char* data =
      stbi_load_from_memory(png.data(), int(png.size()), &width, &height, &channels, 4);
  EXPECT_NE(data, nullptr) << stbi_failure_reason();
  if (!data) return {};
  EXPECT_EQ(channels, 4);
  RgbaImage image{std::uint32_t(width), std::uint32_t(height), {}};
  image.pixels.assign(data, data + std::size_t(width) * height * 4);
  stbi_image_free(data);
  return image;
}

std::uint32_t crc32_bitwise(const std::uint8_t* p, std::size_t n) {
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::uint32_t get_u32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

TEST(PngEncoder, DecodesToExactlyThePixelsEncoded) {
  PngEncoder encoder;
  for (const auto& [w, h] : {std::pair{1u, 1u}, {3u, 2u}, {127u, 61u}}) {
    const RgbaImage image = noise_image(w, h);
    const RgbaImage back = decode_with_stb(encoder.encode(image));
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_EQ(back.pixels, image.pixels) << w << "x" << h;
  }
}

TEST(PngEncoder, SamePixelsGiveTheSameBytes) {
  const RgbaImage image = noise_image(64, 32);
  PngEncoder a, b;
  const std::span<const std::uint8_t> first = a.encode(image);
  const std::vector<std::uint8_t> copy(first.begin(), first.end());
  (void)a.encode(noise_image(8, 8));  // an encoder's earlier work does not leak into the next file
  const std::span<const std::uint8_t> again = a.encode(image);
  EXPECT_EQ(std::vector<std::uint8_t>(again.begin(), again.end()), copy);
  const std::span<const std::uint8_t> other = b.encode(image);
  EXPECT_EQ(std::vector<std::uint8_t>(other.begin(), other.end()), copy);
}

TEST(PngEncoder, ChunksAreIhdrIdatIendWithCorrectCrcs) {
  PngEncoder encoder;
  const std::span<const std::uint8_t> png = encoder.encode(noise_image(5, 4));
  const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(std::memcmp(png.data(), signature, 8), 0);
  std::vector<std::string> types;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = get_u32(&png[at]);
    ASSERT_LE(at + 12 + length, png.size());
    types.emplace_back(reinterpret_cast<const char*>(&png[at + 4]), 4);
    EXPECT_EQ(get_u32(&png[at + 8 + length]), crc32_bitwise(&png[at + 4], length + 4))
        << types.back();
    if (types.back() == "IHDR") {
      EXPECT_EQ(get_u32(&png[at + 8]), 5u);
      EXPECT_EQ(get_u32(&png[at + 12]), 4u);
      EXPECT_EQ(png[at + 16], 8);  // bit depth
      EXPECT_EQ(png[at + 17], 6);  // RGBA
    }
    at += 12 + length;
  }
  EXPECT_EQ(at, png.size());
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
}

TEST(PngEncoder, RefusesAnImageWithoutPixelsOrWithTheWrongByteCount) {
  PngEncoder encoder;
  EXPECT_THROW(encoder.encode(RgbaImage{}), render::Error);
  RgbaImage short_image = noise_image(4, 4);
  short_image.pixels.pop_back();
  EXPECT_THROW(encoder.encode(short_image), render::Error);
}

class PngOfARenderedFrame : public RenderTest {};

// What the game and skitter-view write: a frame read back, through write_png, read back by stb.
TEST_F(PngOfARenderedFrame, FileDecodesToTheRenderedPixels) {
  const MeshHandle sphere = renderer->create_mesh(make_sphere(0.8f, 16, 32));
  const MaterialHandle material = renderer->create_material({});
  Scene scene;
  scene.camera = Camera::perspective({0, 1, 3}, {0, 0, 0}, {0, 1, 0}, 0.9f, 1.0f, 0.1f, 20.0f);
  scene.add_light(DirectionalLight{{-1, -1, -1}, glm::vec3(0.9f)});
  scene.add_instance(sphere, material, glm::mat4(1.0f));
  const RgbaImage frame = render(scene);
  const std::filesystem::path path = output_dir() / "png_of_a_rendered_frame.png";
  write_png(path.string(), frame);
  const RgbaImage back = read_png(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.width, frame.width);
  EXPECT_EQ(back.height, frame.height);
  EXPECT_EQ(back.pixels, frame.pixels);
}

}  // namespace
}  // namespace skitter::render::testing
