// Gouraud shading against the light sum worked out here: at the vertices it is the sum itself,
// between them the linear blend of the vertices' sums, where Phong is the sum at the pixel.
//
// Analytic set-up as in lighting_test.cpp: an orthographic camera 5 m above the plane y = 0 looking
// straight down (screen-up = -Z) over x, z in [-1, 1], 128 x 128 pixels. The plane is a grid whose
// vertices lie on the centres of pixels 16, 48, 80 and 112 (and 32 pixels beyond, off screen), so
// a pixel at a vertex sees exactly that vertex.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "image_compare.hpp"
#include "render_fixture.hpp"
#include "test_meshes.hpp"

namespace skitter::render {
namespace {

using testing::pixel_near;
using testing::RenderTest;

constexpr float kPixel = 2.0f / 128.0f;

glm::vec3 world_at_pixel(int i, int j) {
  return {-1.0f + (float(i) + 0.5f) * kPixel, 0.0f, -1.0f + (float(j) + 0.5f) * kPixel};
}

class ShadingTest : public RenderTest {
 protected:
  static constexpr glm::vec3 kDiffuse{0.8f, 0.6f, 0.5f};
  static constexpr glm::vec3 kAmbient{0.1f};
  static constexpr glm::vec3 kSpecular{0.3f};
  static constexpr float kShininess = 8.0f;
  static constexpr glm::vec3 kEye{0.0f, 5.0f, 0.0f};
  // A lamp close over the plane, so the light changes a lot from vertex to vertex.
  const PointLight lamp{{0.1f, 0.35f, -0.05f}, {0.9f, 0.8f, 0.7f}, {1.0f, 0.4f, 0.2f}};

  void SetUp() override {
    RenderTest::SetUp();
    // Vertices at pixels -16, 16, ..., 144: x = -1 + (i + 0.5) / 64.
    const glm::vec3 first = world_at_pixel(-16, -16);
    grid = renderer->create_mesh(testing::make_grid(first.x, first.z, 32 * kPixel, 5));
    scene.camera = Camera::orthographic(kEye, {0, 0, 0}, {0, 0, -1}, 1.0f, 1.0f, 0.1f, 20.0f);
    scene.ambient = kAmbient;
    scene.add_light(lamp);
  }

  MaterialHandle material(Shading shading) {
    MaterialDesc desc;
    desc.base_color_factor = glm::vec4(kDiffuse, 1.0f);
    desc.specular_color = kSpecular;
    desc.shininess = kShininess;
    desc.shading = shading;
    return renderer->create_material(desc);
  }

  // The thesis's sum at plane point q (N = +Y): D*A + D*C*N.L + Ks*C*(N.H)^s, C attenuated.
  glm::vec3 light_sum(glm::vec3 q) const {
    const float d = glm::length(lamp.position - q);
    const glm::vec3 l = (lamp.position - q) / d;
    const glm::vec3 v = glm::normalize(kEye - q);
    const glm::vec3 h = glm::normalize(l + v);
    const Attenuation& k = lamp.attenuation;
    const glm::vec3 c = lamp.color / (k.constant + k.linear * d + k.quadratic * d * d);
    return kDiffuse * kAmbient + kDiffuse * c * std::max(l.y, 0.0f) +
           kSpecular * c * std::pow(std::max(h.y, 0.0f), kShininess);
  }

  RgbaImage render_with(Shading shading) {
    scene.clear();
    scene.add_light(lamp);
    scene.add_instance(grid, material(shading), glm::mat4(1.0f));
    return render(scene);
  }

  MeshHandle grid;
  Scene scene;
};

TEST_F(ShadingTest, GouraudIsTheLightSumAtTheVertices) {
  const RgbaImage image = render_with(Shading::kGouraud);
  for (int j : {16, 48, 80, 112}) {
    for (int i : {16, 48, 80, 112}) {
      ASSERT_TRUE(pixel_near(image, i, j, light_sum(world_at_pixel(i, j))));
    }
  }
}

TEST_F(ShadingTest, GouraudBlendsTheVertexSumsLinearly) {
  const RgbaImage image = render_with(Shading::kGouraud);
  // Pixel 32 is halfway between the vertices at pixels 16 and 48 (along an edge, and along a
  // cell's diagonal); the orthographic camera interpolates linearly in the plane.
  auto mean = [&](int i0, int j0, int i1, int j1) {
    return 0.5f * (light_sum(world_at_pixel(i0, j0)) + light_sum(world_at_pixel(i1, j1)));
  };
  EXPECT_TRUE(pixel_near(image, 32, 48, mean(16, 48, 48, 48)));  // an edge along x
  EXPECT_TRUE(pixel_near(image, 48, 32, mean(48, 16, 48, 48)));  // an edge along z
  EXPECT_TRUE(pixel_near(image, 64, 64, mean(48, 48, 80, 80)));  // the cell diagonal
  // A quarter of the way along the edge from pixel 48 to 80.
  const glm::vec3 quarter =
      0.75f * light_sum(world_at_pixel(48, 80)) + 0.25f * light_sum(world_at_pixel(80, 80));
  EXPECT_TRUE(pixel_near(image, 56, 80, quarter));
}

TEST_F(ShadingTest, PhongIsTheLightSumAtEveryPixelAndDiffersFromGouraudBetweenVertices) {
  const RgbaImage phong = render_with(Shading::kPhong);
  for (auto [i, j] : {std::pair{16, 16}, {32, 48}, {64, 64}, {56, 80}, {100, 7}}) {
    ASSERT_TRUE(pixel_near(phong, i, j, light_sum(world_at_pixel(i, j))));
  }
  const RgbaImage gouraud = render_with(Shading::kGouraud);
  // Under the lamp (pixel 70, 60) the sum peaks between vertices: the blend falls well short.
  const glm::vec3 exact = light_sum(world_at_pixel(70, 60));
  EXPECT_GT(float(phong.at(70, 60).r) - float(gouraud.at(70, 60).r), 10.0f)
      << "the case must tell the modes apart; exact " << exact.r * 255.0f;
}

}  // namespace
}  // namespace skitter::render
