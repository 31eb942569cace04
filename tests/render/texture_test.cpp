// Base-colour textures: mip chain and filtering. A 256x256 texture of 1-texel black/white checks,
// repeated 1.0625 times across a quad covering 32x32 pixels, is minified 8.5x: nearest filtering
// picks the single texel under each pixel centre (pure black or white, aliasing); trilinear reads
// mip levels 3 and 4, where every texel is the mean of an 8x8 or 16x16 block: grey 127.5 (box
// filtered, rounded either way).

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "image_compare.hpp"
#include "render_fixture.hpp"
#include "test_hooks.hpp"  // engine/render/src
#include "test_meshes.hpp"

namespace skitter::render {
namespace {

class TextureTest : public testing::RenderTest {
 protected:
  static constexpr float kRepeat = 1.0625f;
  void SetUp() override { make(32, 32); }

  RgbaImage render_checkerboard(TextureFilter filter) {
    const TextureHandle texture = renderer->create_texture(testing::make_checkerboard(256, 256, 1));
    MaterialDesc desc;
    desc.base_color_texture = texture;
    desc.filter = filter;
    desc.specular_color = glm::vec3(0.0f);
    Scene scene;
    // Ambient 1 and no lights: the pixel is the texture sample itself (K = D*A).
    scene.ambient = glm::vec3(1.0f);
    scene.camera = Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 1.0f, 1.0f, 0.1f, 20.0f);
    scene.add_instance(renderer->create_mesh(testing::make_quad(2.0f, kRepeat)),
                       renderer->create_material(desc), glm::mat4(1.0f));
    return render(scene);
  }
};

TEST_F(TextureTest, TrilinearMinificationAveragesToGrey) {
  const RgbaImage image = render_checkerboard(TextureFilter::kTrilinear);
  for (std::uint32_t y = 0; y < 32; ++y) {
    for (std::uint32_t x = 0; x < 32; ++x) {
      ASSERT_NEAR(int(image.at(x, y).r), 127.5, 3.0) << "pixel " << x << ", " << y;
    }
  }
}

TEST_F(TextureTest, CpuMipChainAlsoAveragesToGrey) {
  // The fallback for formats without linear blits: box-filtered levels uploaded one by one.
  make(32, 32);
  detail::test_options(*device).force_cpu_mip_generation = true;
  const RgbaImage image = render_checkerboard(TextureFilter::kTrilinear);
  for (std::uint32_t y = 0; y < 32; ++y) {
    for (std::uint32_t x = 0; x < 32; ++x) {
      ASSERT_NEAR(int(image.at(x, y).r), 127.5, 3.0) << "pixel " << x << ", " << y;
    }
  }
}

TEST_F(TextureTest, BilinearMinificationReadsTheBaseLevelOnly) {
  // Bilinear, no mips: the pixel centre is at texel coordinate u = 8.5x + 4.25, i.e. 8.5x + 3.75
  // from the texel centres, so it blends 2x2 neighbouring texels with weights 0.25 / 0.75 in
  // each direction: 0.375 or 0.625 white (95.6 or 159.4), never the mip average 127.5.
  const RgbaImage image = render_checkerboard(TextureFilter::kBilinear);
  auto texel = [](int tx, int ty) { return ((tx + ty) % 2) ? 1.0 : 0.0; };
  for (std::uint32_t y = 0; y < 32; ++y) {
    for (std::uint32_t x = 0; x < 32; ++x) {
      const double u = (x + 0.5) / 32 * 256 * kRepeat - 0.5,
                   v = (y + 0.5) / 32 * 256 * kRepeat - 0.5;
      const int k = int(std::floor(u)), l = int(std::floor(v));
      const double fx = u - k, fy = v - l;
      const double expected = (1 - fx) * (1 - fy) * texel(k, l) + fx * (1 - fy) * texel(k + 1, l) +
                              (1 - fx) * fy * texel(k, l + 1) + fx * fy * texel(k + 1, l + 1);
      ASSERT_NEAR(image.at(x, y).r, expected * 255, 3.0) << "pixel " << x << ", " << y;
    }
  }
}

TEST_F(TextureTest, NearestMinificationPicksSingleTexels) {
  const RgbaImage image = render_checkerboard(TextureFilter::kNearest);
  // Pixel centre (x + 0.5)/32 across the quad is texel (x + 0.5)/32 * 256 * 1.0625 = 8.5x + 4.25:
  // a quarter texel from any texel edge, so the texel is certain.
  int black = 0, white = 0;
  for (std::uint32_t y = 0; y < 32; ++y) {
    for (std::uint32_t x = 0; x < 32; ++x) {
      const int tx = int((x + 0.5) / 32 * 256 * kRepeat) % 256;
      const int ty = int((y + 0.5) / 32 * 256 * kRepeat) % 256;
      const int expected = (tx + ty) % 2 ? 255 : 0;
      const int v = image.at(x, y).r;
      ASSERT_EQ(v, expected) << "pixel " << x << ", " << y;
      (v == 0 ? black : white)++;
    }
  }
  EXPECT_GT(black, 0);
  EXPECT_GT(white, 0);
}

TEST_F(TextureTest, MagnifiedTextureShowsItsTexels) {
  // 2x2 checks of 4 texels on 32 pixels: each check covers 16x16 pixels; with nearest the pixel
  // centres of the top-left check are black, the next one white.
  make(32, 32);
  MaterialDesc desc;
  desc.base_color_texture = renderer->create_texture(testing::make_checkerboard(2, 2, 1));
  desc.filter = TextureFilter::kNearest;
  desc.specular_color = glm::vec3(0.0f);
  Scene scene;
  scene.ambient = glm::vec3(1.0f);
  scene.camera = Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 1.0f, 1.0f, 0.1f, 20.0f);
  scene.add_instance(renderer->create_mesh(testing::make_quad(2.0f)),
                     renderer->create_material(desc), glm::mat4(1.0f));
  const RgbaImage image = render(scene);
  // uv (0,0) is the quad corner (-1, -1) = top left; texel (0,0) is black.
  EXPECT_EQ(image.at(4, 4).r, 0);
  EXPECT_EQ(image.at(20, 4).r, 255);
  EXPECT_EQ(image.at(4, 20).r, 255);
  EXPECT_EQ(image.at(20, 20).r, 0);
}

// Golden: a checkerboard plane running to the horizon, nearest (moire) beside trilinear (grey).
class TextureGoldenTest : public testing::RenderTest {
 protected:
  RgbaImage render_plane(TextureFilter filter) {
    MaterialDesc desc;
    desc.base_color_texture = renderer->create_texture(testing::make_checkerboard(256, 256, 8));
    desc.filter = filter;
    desc.specular_color = glm::vec3(0.0f);
    Scene scene;
    scene.ambient = glm::vec3(1.0f);
    scene.clear_color = {0.3f, 0.5f, 0.8f, 1.0f};
    scene.camera =
        Camera::perspective({0, 0.6f, 3}, {0, 0.2f, -2}, {0, 1, 0}, 1.0f, 1.0f, 0.1f, 100.0f);
    scene.add_instance(renderer->create_mesh(testing::make_quad(60.0f, 16.0f)),
                       renderer->create_material(desc), glm::mat4(1.0f));
    return render(scene);
  }
};

TEST_F(TextureGoldenTest, Nearest) {
  EXPECT_TRUE(
      testing::matches_golden(render_plane(TextureFilter::kNearest), driver(), "texture_nearest"));
}

TEST_F(TextureGoldenTest, Trilinear) {
  EXPECT_TRUE(testing::matches_golden(render_plane(TextureFilter::kTrilinear), driver(),
                                      "texture_trilinear"));
}

}  // namespace
}  // namespace skitter::render
