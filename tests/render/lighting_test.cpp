// Per-pixel lighting against the thesis's formulas, computed here independently of the shader,
// and golden images of each light type.
//
// Analytic set-up: an orthographic camera 5 m above a large quad on y = 0, looking straight down
// with screen-up = -Z, covering x, z in [-1, 1]. Pixel (i, j) of the 128x128 image (j from the top)
// sees the world point
//   x = -1 + (i + 0.5) * 2/128,  z = -1 + (j + 0.5) * 2/128,  y = 0,  normal N = +Y.
//
//          -Z (top row)
//     +-----------------+
//     |                 |
//  -X |       eye       | +X        eye at (0, 5, 0), looking down
//     |                 |
//     +-----------------+
//          +Z (bottom row)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "image_compare.hpp"
#include "render_fixture.hpp"
#include "test_meshes.hpp"

namespace skitter::render {
namespace {

using testing::kPi;
using testing::pixel_near;
using testing::RenderTest;

constexpr std::uint32_t kSize = 128;

glm::vec3 world_at_pixel(int i, int j) {
  return {-1.0f + (float(i) + 0.5f) * 2.0f / kSize, 0.0f, -1.0f + (float(j) + 0.5f) * 2.0f / kSize};
}

// The diffuse light C_i * max(N.L_i, 0) that reaches the plane point q (N = +Y), by the thesis's
// formulas.
glm::vec3 light_at(const DirectionalLight& light, glm::vec3 /*q*/) {
  return light.color * std::max(-glm::normalize(light.direction).y, 0.0f);
}

// The range window clamp(1 - (d/r)^4, 0, 1)^2; 1 for an unlimited light.
float range_window(float d, float range) {
  if (std::isinf(range)) return 1.0f;
  const float w = std::clamp(1.0f - std::pow(d / range, 4.0f), 0.0f, 1.0f);
  return w * w;
}

glm::vec3 light_at(const PointLight& light, glm::vec3 q) {
  const float d = glm::length(light.position - q);
  const float n_dot_l = std::max(light.position.y - q.y, 0.0f) / d;  // L = (P - Q)/d
  const Attenuation& k = light.attenuation;
  return light.color * n_dot_l * range_window(d, light.range) /
         (k.constant + k.linear * d + k.quadratic * d * d);
}

glm::vec3 light_at(const SpotLight& light, glm::vec3 q) {
  const float d = glm::length(light.position - q);
  const glm::vec3 l = (light.position - q) / d;
  const float spot =
      std::pow(std::max(glm::dot(-glm::normalize(light.direction), l), 0.0f), light.exponent);
  const Attenuation& k = light.attenuation;
  return spot * light.color * std::max(l.y, 0.0f) /
         (k.constant + k.linear * d + k.quadratic * d * d);
}

class LightingTest : public RenderTest {
 protected:
  static constexpr glm::vec3 kDiffuse{0.8f, 0.6f, 0.4f};
  static constexpr glm::vec3 kAmbient{0.1f, 0.2f, 0.3f};

  void SetUp() override {
    RenderTest::SetUp();
    quad = renderer->create_mesh(testing::make_quad(40.0f));
    MaterialDesc desc;
    desc.base_color_factor = glm::vec4(kDiffuse, 1.0f);
    desc.specular_color = glm::vec3(0.0f);  // diffuse only: the formulas below are exact
    matte = renderer->create_material(desc);
    scene.camera = Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 1.0f, 1.0f, 0.1f, 20.0f);
    scene.ambient = kAmbient;
    scene.add_instance(quad, matte, glm::mat4(1.0f));
  }

  MeshHandle quad;
  MaterialHandle matte;
  Scene scene;
};

TEST_F(LightingTest, AmbientOnlyIsDiffuseTimesAmbient) {
  const RgbaImage image = render(scene);
  for (int j = 0; j < int(kSize); j += 9) {
    for (int i = 0; i < int(kSize); i += 9)
      ASSERT_TRUE(pixel_near(image, i, j, kDiffuse * kAmbient));
  }
}

TEST_F(LightingTest, DirectionalLightFollowsLambert) {
  // Light arriving 60 degrees from the normal: N.L = cos 60 = 0.5 on every pixel.
  const float theta = 60.0f * kPi / 180.0f;
  const glm::vec3 color{0.9f, 0.7f, 0.5f};
  scene.add_light(DirectionalLight{{-std::sin(theta), -std::cos(theta), 0.0f}, color});
  const RgbaImage image = render(scene);
  const glm::vec3 expected = kDiffuse * kAmbient + kDiffuse * color * 0.5f;
  for (int j = 0; j < int(kSize); j += 7) {
    for (int i = 0; i < int(kSize); i += 7) ASSERT_TRUE(pixel_near(image, i, j, expected));
  }
}

TEST_F(LightingTest, DirectionalLightFromBelowAddsNothing) {
  scene.add_light(DirectionalLight{{0.3f, 1.0f, 0.0f}, glm::vec3(1.0f)});
  const RgbaImage image = render(scene);
  ASSERT_TRUE(pixel_near(image, 64, 64, kDiffuse * kAmbient));
}

TEST_F(LightingTest, PointLightAttenuatesWithDistance) {
  const PointLight light{{0.3f, 0.8f, -0.2f}, {1.0f, 0.9f, 0.8f}, {1.0f, 0.5f, 0.25f}};
  scene.add_light(light);
  const RgbaImage image = render(scene);
  for (auto [i, j] : {std::pair{0, 0}, {64, 64}, {83, 51}, {127, 127}, {10, 100}, {120, 5}}) {
    const glm::vec3 q = world_at_pixel(i, j);
    ASSERT_TRUE(pixel_near(image, i, j, kDiffuse * kAmbient + kDiffuse * light_at(light, q)));
  }
  // The brightest pixel is the one under the light: (0.3, -0.2) -> i = 83.2, j = 51.2.
  EXPECT_GT(image.at(83, 51).r, image.at(10, 100).r);
}

TEST_F(LightingTest, PointLightRangeFadesItsLightToNothing) {
  // 0.5 m above (0.2, 0, 0.1) with a 1 m range: the light reaches the plane within
  // sqrt(1 - 0.25) = 0.866 m of the point under it, fading by the window, and nothing beyond.
  const PointLight light{{0.2f, 0.5f, 0.1f}, {1.0f, 0.9f, 0.8f}, {1.0f, 0.2f, 0.1f}, 1.0f};
  scene.add_light(light);
  const RgbaImage image = render(scene);
  for (auto [i, j] : {std::pair{77, 70}, {60, 64}, {90, 40}, {40, 70}, {100, 100}}) {
    const glm::vec3 q = world_at_pixel(i, j);
    ASSERT_LT(glm::length(light.position - q), 1.0f) << i << ", " << j;
    ASSERT_TRUE(pixel_near(image, i, j, kDiffuse * kAmbient + kDiffuse * light_at(light, q)));
  }
  // Past the range: ambient alone, though the unwindowed attenuation would add about 0.45.
  for (auto [i, j] : {std::pair{0, 0}, {0, 127}, {127, 0}, {10, 64}}) {
    ASSERT_GT(glm::length(light.position - world_at_pixel(i, j)), 1.0f) << i << ", " << j;
    ASSERT_TRUE(pixel_near(image, i, j, kDiffuse * kAmbient));
  }
}

TEST_F(LightingTest, LightsThatCannotReachAnInstanceAreLeftOutOfItsDraw) {
  // A 2 m quad, filling the view.
  scene.clear();
  const MeshHandle small = renderer->create_mesh(testing::make_quad(2.0f));
  scene.add_instance(small, matte, glm::mat4(1.0f));
  const PointLight near_lamp{{0.3f, 0.8f, -0.2f}, {0.6f, 0.5f, 0.4f}, {1.0f, 0.5f, 0.25f}, 3.0f};
  scene.add_light(near_lamp);
  const RgbaImage lamp_only = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().lights_left_out, 0u);

  // A lamp whose 5 m range ends 24 m short of the quad, and a spot aimed up, away from the
  // quad below it: neither is evaluated for the quad, and the frame is the same to the bit.
  scene.add_light(PointLight{{30.0f, 1.0f, 0.0f}, glm::vec3(1.0f), {1.0f, 0.0f, 0.0f}, 5.0f});
  scene.add_light(SpotLight{{0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, glm::vec3(1.0f), 2.0f, {}});
  const RgbaImage all = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().lights_left_out, 2u);
  ASSERT_EQ(all.pixels, lamp_only.pixels);
  for (auto [i, j] : {std::pair{64, 64}, {83, 51}, {10, 100}}) {
    const glm::vec3 q = world_at_pixel(i, j);
    ASSERT_TRUE(pixel_near(all, i, j, kDiffuse * kAmbient + kDiffuse * light_at(near_lamp, q)));
  }

  // A Gouraud instance keeps every light: they add nothing there either.
  MaterialDesc gouraud;
  gouraud.base_color_factor = glm::vec4(kDiffuse, 1.0f);
  gouraud.specular_color = glm::vec3(0.0f);
  gouraud.shading = Shading::kGouraud;
  scene.clear();
  scene.add_instance(small, renderer->create_material(gouraud), glm::mat4(1.0f));
  scene.add_light(PointLight{{30.0f, 1.0f, 0.0f}, glm::vec3(1.0f), {1.0f, 0.0f, 0.0f}, 5.0f});
  const RgbaImage per_vertex = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().lights_left_out, 0u);
  ASSERT_TRUE(pixel_near(per_vertex, 64, 64, kDiffuse * kAmbient));

  // Brought within range, the far lamp is evaluated again and lights the quad.
  scene.clear();
  scene.add_instance(small, matte, glm::mat4(1.0f));
  const PointLight far_lamp{{3.0f, 1.0f, 0.0f}, glm::vec3(1.0f), {1.0f, 0.0f, 0.0f}, 5.0f};
  scene.add_light(far_lamp);
  const RgbaImage lit = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().lights_left_out, 0u);
  ASSERT_TRUE(pixel_near(
      lit, 64, 64, kDiffuse * kAmbient + kDiffuse * light_at(far_lamp, world_at_pixel(64, 64))));
}

TEST_F(LightingTest, SpotLightUsesExponentAndCutsOffPast90Degrees) {
  // A spot at (0, 0.5, 0) aimed along +X (tilted slightly down): everything with x < 0 is more
  // than 90 degrees off the axis and gets ambient only.
  const SpotLight light{
      {0.0f, 0.5f, 0.0f}, {1.0f, -0.5f, 0.0f}, glm::vec3(1.0f), 3.0f, {1.0f, 0.2f, 0.0f}};
  scene.add_light(light);
  const RgbaImage image = render(scene);
  for (auto [i, j] : {std::pair{70, 64}, {100, 64}, {127, 40}, {90, 110}}) {
    const glm::vec3 q = world_at_pixel(i, j);
    ASSERT_TRUE(pixel_near(image, i, j, kDiffuse * kAmbient + kDiffuse * light_at(light, q)));
  }
  for (auto [i, j] : {std::pair{0, 64}, {30, 10}, {60, 120}}) {
    ASSERT_TRUE(pixel_near(image, i, j, kDiffuse * kAmbient));
  }
}

TEST_F(LightingTest, MixedLightsAddUpAndEachConfigurationRendersRight) {
  // The renderer specialises the shader per light configuration (types and slots); frames with
  // different configurations from one renderer must each match the sum of their lights.
  const DirectionalLight sun{{-0.5f, -1.0f, 0.2f}, {0.3f, 0.25f, 0.2f}};
  const PointLight lamp{{-0.4f, 0.6f, 0.3f}, {0.6f, 0.5f, 0.4f}, {1.0f, 0.5f, 0.5f}};
  const SpotLight spot{
      {0.5f, 0.7f, -0.5f}, {0.0f, -1.0f, 0.2f}, {0.5f, 0.6f, 0.7f}, 4.0f, {1.0f, 0.1f, 0.0f}};
  const std::pair<int, int> pixels[] = {{10, 10}, {40, 90}, {64, 64}, {100, 30}, {120, 120}};

  scene.add_light(spot);
  scene.add_light(sun);
  scene.add_light(lamp);
  scene.add_light(spot);  // the same light twice counts twice
  const RgbaImage all = render(scene);
  for (auto [i, j] : pixels) {
    const glm::vec3 q = world_at_pixel(i, j);
    const glm::vec3 sum = light_at(sun, q) + light_at(lamp, q) + 2.0f * light_at(spot, q);
    ASSERT_TRUE(pixel_near(all, i, j, kDiffuse * kAmbient + kDiffuse * sum));
  }

  scene.clear();
  scene.add_instance(quad, matte, glm::mat4(1.0f));
  scene.add_light(lamp);
  const RgbaImage lamp_only = render(scene);
  for (auto [i, j] : pixels) {
    const glm::vec3 q = world_at_pixel(i, j);
    ASSERT_TRUE(pixel_near(lamp_only, i, j, kDiffuse * kAmbient + kDiffuse * light_at(lamp, q)));
  }
}

TEST_F(LightingTest, LinearFogAtKnownDistance) {
  // Eye 5 m above the plane; fog from 4.9 m to 5.3 m, so every pixel is partly fogged:
  // f = (end - d) / (end - start), colour = mix(fog, D*A, f).
  scene.fog = Fog{true, {0.9f, 0.9f, 1.0f}, 4.9f, 5.3f};
  const RgbaImage image = render(scene);
  for (auto [i, j] : {std::pair{64, 64}, {0, 0}, {127, 64}, {30, 90}}) {
    const glm::vec3 q = world_at_pixel(i, j);
    const float d = glm::length(glm::vec3(0, 5, 0) - q);
    const float f = glm::clamp((5.3f - d) / (5.3f - 4.9f), 0.0f, 1.0f);
    ASSERT_TRUE(pixel_near(image, i, j, glm::mix(scene.fog.color, kDiffuse * kAmbient, f)));
  }
}

TEST_F(LightingTest, FogReachesAnInstanceThatStartsNearerThanTheFog) {
  // A 2 m quad 5 m below the eye: its centre (5 m away) is nearer than the fog's start, its
  // corners (5.196 m) are past it. Only the fogged parts may change.
  scene.clear();
  scene.add_instance(renderer->create_mesh(testing::make_quad(2.0f)), matte, glm::mat4(1.0f));
  scene.fog = Fog{true, {0.9f, 0.9f, 1.0f}, 5.05f, 5.3f};
  const RgbaImage image = render(scene);
  for (auto [i, j] : {std::pair{64, 64}, {0, 0}, {127, 127}, {5, 120}, {100, 20}}) {
    const glm::vec3 q = world_at_pixel(i, j);
    const float d = glm::length(glm::vec3(0, 5, 0) - q);
    const float f = glm::clamp((5.3f - d) / (5.3f - 5.05f), 0.0f, 1.0f);
    ASSERT_TRUE(pixel_near(image, i, j, glm::mix(scene.fog.color, kDiffuse * kAmbient, f)));
  }
  EXPECT_NE(image.at(0, 0).r, image.at(64, 64).r);
}

TEST_F(LightingTest, SpecularAddsBlinnPhongHighlight) {
  // Directional light straight down, eye straight up (orthographic eye at (0,5,0)): at the pixel
  // under the eye H = N, so the highlight adds Ks * C exactly there.
  scene.clear();
  MaterialDesc shiny;
  shiny.base_color_factor = glm::vec4(kDiffuse, 1.0f);
  shiny.specular_color = glm::vec3(0.15f);
  shiny.shininess = 16.0f;
  scene.add_instance(quad, renderer->create_material(shiny), glm::mat4(1.0f));
  scene.add_light(DirectionalLight{{0, -1, 0}, glm::vec3(0.5f)});
  const RgbaImage image = render(scene);
  const glm::vec3 q = world_at_pixel(64, 64);
  const glm::vec3 v = glm::normalize(glm::vec3(0, 5, 0) - q);
  const glm::vec3 h = glm::normalize(glm::vec3(0, 1, 0) + v);
  const float spec = std::pow(h.y, 16.0f);
  ASSERT_TRUE(
      pixel_near(image, 64, 64, kDiffuse * kAmbient + kDiffuse * 0.5f + 0.15f * 0.5f * spec));
}

TEST_F(LightingTest, NormalsStayPerpendicularUnderNonUniformScale) {
  // The quad turned 45 degrees about X, then stretched 2x along Y. The true normal is the cross
  // product of the transformed tangents; transforming the normal with the model matrix itself
  // (the mistake) would give a different shade.
  scene.clear();
  const glm::mat4 model = glm::scale(glm::mat4(1.0f), {1.0f, 2.0f, 1.0f}) *
                          glm::rotate(glm::mat4(1.0f), kPi / 4, {1.0f, 0.0f, 0.0f});
  scene.add_instance(quad, matte, model);
  // True normal (0, 0.447, 0.894), naive (0, 0.894, 0.447): light from straight above tells
  // them apart (N.L = 0.447 vs 0.894).
  const glm::vec3 light_dir{0.0f, -1.0f, 0.0f};
  const glm::vec3 color{0.8f};
  scene.add_light(DirectionalLight{light_dir, color});
  const glm::vec3 tx = glm::vec3(model * glm::vec4(1, 0, 0, 0));
  const glm::vec3 tz = glm::vec3(model * glm::vec4(0, 0, 1, 0));
  const glm::vec3 n = glm::normalize(glm::cross(tz, tx));
  const glm::vec3 naive = glm::normalize(glm::vec3(model * glm::vec4(0, 1, 0, 0)));
  const glm::vec3 expected =
      kDiffuse * kAmbient + kDiffuse * color * std::max(glm::dot(n, -light_dir), 0.0f);
  const glm::vec3 wrong =
      kDiffuse * kAmbient + kDiffuse * color * std::max(glm::dot(naive, -light_dir), 0.0f);
  ASSERT_GT(std::abs(expected.r - wrong.r) * 255.0f, 10.0f) << "the case must tell them apart";
  const RgbaImage image = render(scene);
  ASSERT_TRUE(pixel_near(image, 64, 64, expected));
  ASSERT_TRUE(pixel_near(image, 20, 100, expected));
}

// Golden images: a sphere resting on a plane, seen from above at an angle, one light type each,
// without shadows (shadow_test.cpp has them).
class LightingGoldenTest : public RenderTest {
 protected:
  void SetUp() override {
    RenderTest::SetUp();
    plane = renderer->create_mesh(testing::make_quad(8.0f));
    sphere = renderer->create_mesh(testing::make_sphere(0.5f));
    MaterialDesc ground;
    ground.base_color_factor = {0.7f, 0.7f, 0.7f, 1.0f};
    ground.specular_color = glm::vec3(0.0f);
    MaterialDesc ball;
    ball.base_color_factor = {0.9f, 0.3f, 0.2f, 1.0f};
    ball.specular_color = glm::vec3(0.4f);
    ball.shininess = 24.0f;
    scene.camera = Camera::perspective({0, 3, 4}, {0, 0.3f, 0}, {0, 1, 0}, 0.9f, 1.0f, 0.1f, 30.0f);
    scene.ambient = glm::vec3(0.08f);
    scene.clear_color = {0.05f, 0.05f, 0.1f, 1.0f};
    scene.shadows.enabled = false;
    scene.add_instance(plane, renderer->create_material(ground), glm::mat4(1.0f));
    ball_material = renderer->create_material(ball);
    scene.add_instance(sphere, ball_material, glm::translate(glm::mat4(1.0f), {0, 0.5f, 0}));
  }
  MeshHandle plane, sphere;
  MaterialHandle ball_material;
  Scene scene;
};

TEST_F(LightingGoldenTest, Directional) {
  scene.add_light(DirectionalLight{{-0.5f, -1.0f, -0.3f}, {1.0f, 0.95f, 0.9f}});
  EXPECT_TRUE(testing::matches_golden(render(scene), driver(), "light_directional"));
}

TEST_F(LightingGoldenTest, Point) {
  scene.add_light(PointLight{{1.2f, 1.5f, 0.8f}, {1.0f, 1.0f, 1.0f}, {1.0f, 0.3f, 0.3f}});
  EXPECT_TRUE(testing::matches_golden(render(scene), driver(), "light_point"));
}

TEST_F(LightingGoldenTest, Spot) {
  scene.add_light(SpotLight{
      {-1.0f, 2.5f, 1.0f}, {0.35f, -1.0f, -0.3f}, {1.2f, 1.2f, 1.0f}, 12.0f, {1.0f, 0.0f, 0.05f}});
  EXPECT_TRUE(testing::matches_golden(render(scene), driver(), "light_spot"));
}

TEST_F(LightingGoldenTest, Fog) {
  // A row of spheres running away from the camera into fog.
  for (int k = 1; k <= 4; ++k) {
    scene.add_instance(sphere, ball_material,
                       glm::translate(glm::mat4(1.0f), {1.5f, 0.5f, -1.8f * float(k)}));
  }
  scene.add_light(DirectionalLight{{-0.5f, -1.0f, -0.3f}, glm::vec3(0.9f)});
  scene.fog = Fog{true, {0.6f, 0.65f, 0.7f}, 4.0f, 10.0f};
  scene.clear_color = {0.6f, 0.65f, 0.7f, 1.0f};
  EXPECT_TRUE(testing::matches_golden(render(scene), driver(), "fog"));
}

}  // namespace
}  // namespace skitter::render
