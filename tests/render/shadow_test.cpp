// The sun's shadow map against geometry worked out here: which plane points see the sun past the
// boxes, by a ray-box test independent of the renderer; edges that stay put as the camera moves;
// shadows off; golden images of casters shadowing the ground and each other.
//
// Analytic set-up as in lighting_test.cpp: an orthographic camera 5 m above the plane y = 0,
// looking straight down with screen-up = -Z, covering x, z in [-1, 1]; pixel (i, j) sees
//   x = -1 + (i + 0.5) * 2/128,  z = -1 + (j + 0.5) * 2/128.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "image_compare.hpp"
#include "render_fixture.hpp"
#include "test_meshes.hpp"

namespace skitter::render {
namespace {

using testing::pixel_near;
using testing::RenderTest;

constexpr int kPixels = 128;
constexpr float kPixel = 2.0f / kPixels;  // metres per pixel on the plane

struct Box {
  glm::vec3 center;
  glm::vec3 half;
};

// Slab test: does the ray q + t * dir (t > 0) pass through the box?
bool ray_hits(const Box& box, glm::vec3 q, glm::vec3 dir) {
  float t_near = 0.0f, t_far = 1e30f;
  for (int a = 0; a < 3; ++a) {
    const float lo = box.center[a] - box.half[a], hi = box.center[a] + box.half[a];
    if (std::abs(dir[a]) < 1e-9f) {
      if (q[a] < lo || q[a] > hi) return false;
      continue;
    }
    float t0 = (lo - q[a]) / dir[a], t1 = (hi - q[a]) / dir[a];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return t_near <= t_far;
}

class ShadowTest : public RenderTest {
 protected:
  static constexpr glm::vec3 kDiffuse{0.8f, 0.7f, 0.6f};
  static constexpr glm::vec3 kAmbient{0.15f};
  static constexpr glm::vec3 kSunColor{0.9f};
  // One box floating 0.35 m above the plane, one resting on it (the shadow must meet its base).
  const Box boxes[2] = {{{0.35f, 0.5f, -0.3f}, glm::vec3(0.15f)},
                        {{-0.4f, 0.2f, 0.35f}, {0.2f, 0.2f, 0.15f}}};
  const glm::vec3 sun = glm::normalize(glm::vec3(-0.6f, -1.0f, 0.3f));

  void SetUp() override {
    RenderTest::SetUp();
    MaterialDesc matte;
    matte.base_color_factor = glm::vec4(kDiffuse, 1.0f);
    matte.specular_color = glm::vec3(0.0f);
    // The ground casts too: it then lies in its own shadow map, which shows any acne, and the
    // map is fitted to the view rather than to the boxes.
    material = renderer->create_material(matte);
    plane = renderer->create_mesh(testing::make_quad(40.0f));
    for (int b = 0; b < 2; ++b)
      box_meshes[b] = renderer->create_mesh(testing::make_box(boxes[b].half));
  }

  void fill(Scene& scene, glm::vec3 eye) const {
    scene.clear();
    scene.camera =
        Camera::orthographic(eye, eye - glm::vec3(0, 5, 0), {0, 0, -1}, 1.0f, 1.0f, 0.1f, 20.0f);
    scene.ambient = kAmbient;
    scene.add_light(DirectionalLight{sun, kSunColor});
    scene.add_instance(plane, plane_material.valid() ? plane_material : material, glm::mat4(1.0f));
    for (int b = 0; b < 2; ++b) {
      scene.add_instance(box_meshes[b], material, glm::translate(glm::mat4(1.0f), boxes[b].center));
    }
  }

  // Whether the plane point (x, 0, z) is in the boxes' shadow.
  bool shadowed(float x, float z) const {
    const glm::vec3 q(x, 0.0f, z);
    return ray_hits(boxes[0], q, -sun) || ray_hits(boxes[1], q, -sun);
  }
  // Whether (x, z) lies under a box seen from above (the camera sees the box's top there).
  bool under_box(float x, float z) const {
    for (const Box& b : boxes) {
      if (std::abs(x - b.center.x) <= b.half.x && std::abs(z - b.center.z) <= b.half.z) return true;
    }
    return false;
  }

  // Every plane pixel clear of the outline and of the boxes is lit or dark as the ray test says.
  void check_outline(const RgbaImage& image) const {
    const glm::vec3 lit = kDiffuse * kAmbient + kDiffuse * kSunColor * -sun.y;  // N.L = -sun.y
    const glm::vec3 dark = kDiffuse * kAmbient;
    int checked_lit = 0, checked_dark = 0;
    for (int j = 0; j < kPixels; ++j) {
      for (int i = 0; i < kPixels; ++i) {
        const float x = -1.0f + (float(i) + 0.5f) * kPixel, z = -1.0f + (float(j) + 0.5f) * kPixel;
        // Only points whose whole one-pixel neighbourhood is on one side of the outline, and clear
        // of the boxes' footprints, are checked.
        const bool in_shadow = shadowed(x, z);
        bool clear = true;
        for (int dj = -1; dj <= 1 && clear; ++dj) {
          for (int di = -1; di <= 1 && clear; ++di) {
            const float nx = x + float(di) * kPixel, nz = z + float(dj) * kPixel;
            clear = shadowed(nx, nz) == in_shadow && !under_box(nx, nz);
          }
        }
        if (!clear) continue;
        ASSERT_TRUE(pixel_near(image, i, j, in_shadow ? dark : lit))
            << (in_shadow ? "dark" : "lit");
        ++(in_shadow ? checked_dark : checked_lit);
      }
    }
    // Both shadows are large (hundreds of pixels each) and most of the plane is lit.
    EXPECT_GT(checked_dark, 600);
    EXPECT_GT(checked_lit, 8000);
  }

  MaterialHandle material;
  MaterialHandle plane_material;  // the plane's, when not `material`
  MeshHandle plane;
  MeshHandle box_meshes[2];
};

TEST_F(ShadowTest, OutlineLiesWithinAPixelOfTheProjectedBoxes) {
  Scene scene;
  fill(scene, {0, 5, 0});
  const RgbaImage image = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().shadow_casters, 3u);
  check_outline(image);
}

TEST_F(ShadowTest, GouraudShadowsPerPixelAlike) {
  // The plane's four vertices lie 20 m out: a per-vertex shadow could not draw these outlines.
  MaterialDesc matte;
  matte.base_color_factor = glm::vec4(kDiffuse, 1.0f);
  matte.specular_color = glm::vec3(0.0f);
  matte.shading = Shading::kGouraud;
  plane_material = renderer->create_material(matte);
  Scene scene;
  fill(scene, {0, 5, 0});
  check_outline(render(scene));
}

TEST_F(ShadowTest, EdgesStayPutAsTheCameraMoves) {
  // The camera moves by 9 pixels (14 cm, not a whole number of shadow map texels); the map,
  // fitted to the view, moves with it in whole texels, so the shadow edges sample the same texels
  // and the image moves by 9 pixels. Without the snapping edges change by up to 46/255 here.
  Scene scene;
  fill(scene, {0, 5, 0});
  const RgbaImage first = render(scene);
  fill(scene, {9 * kPixel, 5, 0});
  const RgbaImage moved = render(scene);
  int worst = 0;
  for (int j = 0; j < kPixels; ++j) {
    for (int i = 0; i + 9 < kPixels; ++i) {
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(int(first.at(i + 9, j)[c]) - int(moved.at(i, j)[c])));
    }
  }
  EXPECT_LE(worst, 2);
}

TEST_F(ShadowTest, AGroundThatCastsNothingIsShadowedUnderTheBoxesOnly) {
  // The map then fits the boxes, and the plane takes the lookup only within the screen rectangle
  // their shadows can reach (drawn in scissored parts): the outline must be the same.
  MaterialDesc ground;
  ground.base_color_factor = glm::vec4(kDiffuse, 1.0f);
  ground.specular_color = glm::vec3(0.0f);
  ground.casts_shadows = false;
  plane_material = renderer->create_material(ground);
  Scene scene;
  fill(scene, {0, 5, 0});
  const RgbaImage image = render(scene);
  const FrameStats& stats = renderer->last_frame_stats();
  EXPECT_EQ(stats.shadow_casters, 2u);
  EXPECT_EQ(stats.shadow_receivers, 3u);  // the plane and each box, shadowed by itself or the other
  EXPECT_GT(stats.draw_calls, 2u) << "the plane is drawn in parts";
  check_outline(image);
}

TEST_F(ShadowTest, WhatLiesOutsideEveryShadowSkipsTheLookup) {
  // Non-casting tiles: one under the boxes' shadows, one in the corner the shadows do not reach
  // (but the map, a power of two metres wide over the boxes, covers); the corner tile is lit.
  MaterialDesc ground;
  ground.base_color_factor = glm::vec4(kDiffuse, 1.0f);
  ground.specular_color = glm::vec3(0.0f);
  ground.casts_shadows = false;
  const MaterialHandle receiver = renderer->create_material(ground);
  const MeshHandle tile = renderer->create_mesh(testing::make_quad(0.6f));
  Scene scene;
  scene.camera = Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 1.0f, 1.0f, 0.1f, 20.0f);
  scene.ambient = kAmbient;
  scene.add_light(DirectionalLight{sun, kSunColor});
  scene.add_instance(tile, receiver, glm::translate(glm::mat4(1.0f), {-0.3f, 0.0f, 0.0f}));
  scene.add_instance(tile, receiver, glm::translate(glm::mat4(1.0f), {0.65f, 0.0f, 0.65f}));
  for (int b = 0; b < 2; ++b) {
    scene.add_instance(box_meshes[b], material, glm::translate(glm::mat4(1.0f), boxes[b].center));
  }
  const RgbaImage image = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().shadow_receivers, 3u);  // the first tile and the boxes
  // The corner tile, x and z in [0.35, 0.95], is clear of both shadows and fully lit.
  const glm::vec3 lit = kDiffuse * kAmbient + kDiffuse * kSunColor * -sun.y;
  for (float x = 0.4f; x < 0.95f; x += 0.1f) {
    for (float z = 0.4f; z < 0.95f; z += 0.1f) {
      ASSERT_FALSE(shadowed(x, z));
      EXPECT_TRUE(pixel_near(image, int((x + 1.0f) / kPixel), int((z + 1.0f) / kPixel), lit));
    }
  }
}

TEST_F(ShadowTest, OffLightsEverythingAndSkipsThePass) {
  Scene scene;
  fill(scene, {0, 5, 0});
  scene.shadows.enabled = false;
  const RgbaImage image = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().shadow_draw_calls, 0u);
  const glm::vec3 lit = kDiffuse * kAmbient + kDiffuse * kSunColor * -sun.y;
  // (x, z) = (-0.3, 0.2) is deep in the resting box's shadow when shadows are on.
  ASSERT_TRUE(shadowed(-0.3f - 0.2f, 0.2f + 0.1f));
  const int i = int((-0.5f + 1.0f) / kPixel), j = int((0.3f + 1.0f) / kPixel);
  EXPECT_TRUE(pixel_near(image, i, j, lit));
}

TEST_F(ShadowTest, NoCasterInViewDrawsNoShadowPass) {
  Scene scene;
  fill(scene, {0, 5, 0});
  scene.clear();
  fill(scene, {0, 5, 0});
  // Only the plane, with a material that does not cast.
  MaterialDesc ground;
  ground.casts_shadows = false;
  const MaterialHandle receiver = renderer->create_material(ground);
  scene.clear();
  scene.camera = Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 1, 1, 0.1f, 20.0f);
  scene.add_light(DirectionalLight{sun, kSunColor});
  scene.add_instance(plane, receiver, glm::mat4(1.0f));
  render(scene);
  EXPECT_EQ(renderer->last_frame_stats().shadow_draw_calls, 0u);
  EXPECT_EQ(renderer->last_frame_stats().draw_calls, 1u);
}

TEST_F(ShadowTest, ShadowsDistanceMustBePositive) {
  Scene scene;
  fill(scene, {0, 5, 0});
  scene.shadows.distance = 0.0f;
  EXPECT_THROW(renderer->draw(*target, scene), Error);
  scene.shadows.distance = std::nanf("");
  EXPECT_THROW(renderer->draw(*target, scene), Error);
  scene.shadows.distance = 10.0f;
  EXPECT_TRUE(renderer->draw(*target, scene));  // still usable
}

// Golden images: a sphere on a plane under a floating box (the box shadows the sphere and the
// ground, the sphere the ground) and a bent skinned beam (its shadow follows the skinned pose),
// seen in perspective.
class ShadowGoldenTest : public RenderTest {};

TEST_F(ShadowGoldenTest, CastersShadowTheGroundAndEachOther) {
  MaterialDesc ground;
  ground.base_color_factor = {0.7f, 0.7f, 0.7f, 1.0f};
  ground.specular_color = glm::vec3(0.0f);
  ground.casts_shadows = false;
  MaterialDesc ball;
  ball.base_color_factor = {0.9f, 0.3f, 0.2f, 1.0f};
  ball.specular_color = glm::vec3(0.4f);
  MaterialDesc grey;
  grey.base_color_factor = {0.5f, 0.6f, 0.8f, 1.0f};
  const MeshHandle plane = renderer->create_mesh(testing::make_quad(8.0f));
  const MeshHandle sphere = renderer->create_mesh(testing::make_sphere(0.5f));
  const MeshHandle box = renderer->create_mesh(testing::make_box({0.3f, 0.05f, 0.3f}));
  const MeshHandle beam = renderer->create_mesh(testing::make_two_bone_beam());
  Scene scene;
  scene.camera = Camera::perspective({0, 3, 4}, {0, 0.3f, 0}, {0, 1, 0}, 0.9f, 1.0f, 0.1f, 30.0f);
  scene.ambient = glm::vec3(0.08f);
  scene.clear_color = {0.05f, 0.05f, 0.1f, 1.0f};
  scene.add_light(DirectionalLight{{-0.5f, -1.0f, -0.3f}, {1.0f, 0.95f, 0.9f}});
  scene.add_instance(plane, renderer->create_material(ground), glm::mat4(1.0f));
  const MaterialHandle grey_material = renderer->create_material(grey);
  scene.add_instance(sphere, renderer->create_material(ball),
                     glm::translate(glm::mat4(1.0f), {0, 0.5f, 0}));
  scene.add_instance(box, grey_material, glm::translate(glm::mat4(1.0f), {0.45f, 1.5f, 0.2f}));
  // The beam lies along +X at 0.5 m height, its second bone bent 60 degrees up about Z at x = 1.
  const glm::mat4 bend = glm::translate(glm::mat4(1.0f), {1, 0, 0}) *
                         glm::rotate(glm::mat4(1.0f), glm::radians(60.0f), {0, 0, 1}) *
                         glm::translate(glm::mat4(1.0f), {-1, 0, 0});
  const glm::mat4 joints[2] = {glm::mat4(1.0f), bend};
  scene.add_skinned_instance(beam, grey_material,
                             glm::translate(glm::mat4(1.0f), {-1.8f, 0.4f, 0.9f}), joints);
  const RgbaImage image = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().shadow_casters, 3u);
  EXPECT_TRUE(testing::matches_golden(image, driver(), "shadow_casters"));
}

}  // namespace
}  // namespace skitter::render
