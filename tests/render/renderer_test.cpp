// Renderer: instancing (one draw per mesh and material), debug lines, determinism, the staging
// upload path, and rejected input.

#include <gtest/gtest.h>

#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "image_compare.hpp"
#include "render_fixture.hpp"
#include "test_hooks.hpp"  // engine/render/src
#include "test_meshes.hpp"

namespace skitter::render {
namespace {

using testing::RenderTest;

// Orthographic top-down view of x, z in [-2, 2] (pixel (i, j): x = -2 + (i + 0.5)/32,
// z = -2 + (j + 0.5)/32 on a 128x128 image).
Camera top_down() {
  return Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 2.0f, 2.0f, 0.1f, 20.0f);
}

TEST_F(RenderTest, InstancesOfOneMeshAndMaterialAreOneDraw) {
  const MeshHandle beam = renderer->create_mesh(testing::make_two_bone_beam());
  const MeshHandle quad = renderer->create_mesh(testing::make_quad(0.3f));
  const MaterialHandle red = renderer->create_material({.base_color_factor = {1, 0, 0, 1}});
  const MaterialHandle green = renderer->create_material({.base_color_factor = {0, 1, 0, 1}});
  const std::vector<glm::mat4> joints = {glm::mat4(1.0f), glm::mat4(1.0f)};
  Scene scene;
  scene.camera = top_down();
  scene.ambient = glm::vec3(1.0f);
  // 12 skinned beams (interleaved in submission order with the quads) and 5 quads in green.
  for (int k = 0; k < 12; ++k) {
    scene.add_skinned_instance(
        beam, red, glm::translate(glm::mat4(1.0f), {-1.9f, 0, -1.8f + 0.3f * k}), joints);
    if (k < 5)
      scene.add_instance(quad, green, glm::translate(glm::mat4(1.0f), {1.5f, 0, -1.5f + 0.7f * k}));
  }
  const RgbaImage image = render(scene);
  const FrameStats& stats = renderer->last_frame_stats();
  EXPECT_EQ(stats.draw_calls, 2u);
  EXPECT_EQ(stats.instances, 17u);
  // Each quad k covers x in [1.35, 1.65], z = -1.5 + 0.7k +- 0.15: its centre pixel is green.
  for (int k = 0; k < 5; ++k) {
    const int i = int((1.5f + 2.0f) * 32), j = int((-1.5f + 0.7f * k + 2.0f) * 32);
    EXPECT_EQ(image.at(i, j), glm::u8vec4(0, 255, 0, 255)) << "quad " << k;
  }
  // Each beam k lies along x in [-1.9, 0.1] at z = -1.8 + 0.3k (top face y = 0.2, +-0.2 wide).
  for (int k = 0; k < 12; ++k) {
    const int i = int((-1.0f + 2.0f) * 32), j = int((-1.8f + 0.3f * k + 2.0f) * 32);
    EXPECT_EQ(image.at(i, j), glm::u8vec4(255, 0, 0, 255)) << "beam " << k;
  }
  // Between two quads: background.
  EXPECT_EQ(image.at(int(3.5f * 32), int((-1.5f + 0.35f + 2.0f) * 32)), glm::u8vec4(0, 0, 0, 255));
}

TEST_F(RenderTest, MaterialsDrawInIncreasingDrawOrder) {
  // Two copies of one quad at the same depth: the one drawn last shows (the depth test passes on
  // equal depth). Without a draw order the renderer draws by material handle, red then green.
  const MeshHandle quad = renderer->create_mesh(testing::make_quad(1.0f));
  Scene scene;
  scene.camera = top_down();
  scene.ambient = glm::vec3(1.0f);
  const glm::u8vec4 red(255, 0, 0, 255), green(0, 255, 0, 255);
  for (const int red_order : {0, 1}) {
    const MaterialHandle r = renderer->create_material({.base_color_factor = {1, 0, 0, 1},
                                                        .specular_color = glm::vec3(0.0f),
                                                        .draw_order = red_order});
    const MaterialHandle g = renderer->create_material(
        {.base_color_factor = {0, 1, 0, 1}, .specular_color = glm::vec3(0.0f)});
    scene.clear();
    scene.add_instance(quad, r, glm::mat4(1.0f));
    scene.add_instance(quad, g, glm::mat4(1.0f));
    const RgbaImage image = render(scene);
    EXPECT_EQ(image.at(64, 64), red_order == 1 ? red : green) << "red draw order " << red_order;
  }
}

TEST_F(RenderTest, EachInstanceUsesItsOwnJointMatrices) {
  // Two instances of one beam: one straight, one with joint 1 lifted 1 m along Y... seen from the
  // side (camera on +Z), the lifted beam's tip is 1 m higher.
  const MeshHandle beam = renderer->create_mesh(testing::make_two_bone_beam());
  const MaterialHandle white = renderer->create_material({.specular_color = glm::vec3(0.0f)});
  Scene scene;
  scene.camera = Camera::orthographic({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 2.0f, 2.0f, 0.1f, 20.0f);
  scene.ambient = glm::vec3(1.0f);
  const std::vector<glm::mat4> straight = {glm::mat4(1.0f), glm::mat4(1.0f)};
  const std::vector<glm::mat4> lifted = {glm::mat4(1.0f),
                                         glm::translate(glm::mat4(1.0f), {0, 1, 0})};
  scene.add_skinned_instance(beam, white, glm::translate(glm::mat4(1.0f), {-1, -1.5f, 0}),
                             straight);
  scene.add_skinned_instance(beam, white, glm::translate(glm::mat4(1.0f), {-1, 0.0f, 0}), lifted);
  const RgbaImage image = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().draw_calls, 1u);
  // Pixel (i, j): x = -2 + (i + 0.5)/32, y = 2 - (j + 0.5)/32. Tips at x = 0.8 (i = 89):
  // straight at y = -1.5 (j = 112), lifted at y = 1.0 (j = 32); the lifted root at y = 0 (x =
  // -0.8).
  EXPECT_EQ(image.at(89, 112).r, 255);
  EXPECT_EQ(image.at(89, 32).r, 255);
  EXPECT_EQ(image.at(89, 64).r, 0);
  EXPECT_EQ(image.at(38, 64).r, 255);
}

TEST_F(RenderTest, DebugLinesAreDrawnAndDepthTested) {
  const MeshHandle quad = renderer->create_mesh(testing::make_quad(1.0f));
  const MaterialHandle grey =
      renderer->create_material({.base_color_factor = {0.5f, 0.5f, 0.5f, 1}});
  Scene scene;
  scene.camera = top_down();
  scene.ambient = glm::vec3(1.0f);
  // The quad at y = 0.5 covers x, z in [-0.5, 0.5]; the line along x at y = 0, z = 0.0156 runs
  // under it, so only its parts outside the quad show.
  scene.add_instance(quad, grey, glm::translate(glm::mat4(1.0f), {0, 0.5f, 0}));
  scene.add_line({-2, 0, 1.0f / 64}, {2, 0, 1.0f / 64}, {1, 1, 0});
  const RgbaImage image = render(scene);
  EXPECT_EQ(renderer->last_frame_stats().lines, 1u);
  EXPECT_EQ(renderer->last_frame_stats().draw_calls, 2u);
  EXPECT_EQ(image.at(10, 64), glm::u8vec4(255, 255, 0, 255));    // x = -1.67: line
  EXPECT_EQ(image.at(120, 64), glm::u8vec4(255, 255, 0, 255));   // x = 1.77: line
  EXPECT_EQ(image.at(64, 64), glm::u8vec4(128, 128, 128, 255));  // under the quad: hidden
  EXPECT_EQ(image.at(10, 20), glm::u8vec4(0, 0, 0, 255));        // off the line
}

TEST_F(RenderTest, SameSceneGivesIdenticalBytes) {
  const MeshHandle sphere = renderer->create_mesh(testing::make_sphere(1.0f));
  const MaterialHandle material =
      renderer->create_material({.base_color_factor = {0.8f, 0.5f, 0.3f, 1}});
  Scene scene;
  scene.camera = Camera::perspective({0, 1, 4}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f, 0.1f, 20.0f);
  scene.add_light(PointLight{{2, 2, 2}, glm::vec3(1.0f), {1, 0.1f, 0.05f}});
  scene.add_instance(sphere, material, glm::mat4(1.0f));
  const RgbaImage first = render(scene);
  for (int k = 0; k < 3; ++k) render(scene);
  const RgbaImage again = render(scene);
  EXPECT_EQ(first.pixels, again.pixels);
}

TEST_F(RenderTest, StagingUploadsGiveTheSameImage) {
  // lavapipe's one memory type is host visible, so uploads normally memcpy; force the staging
  // buffer + copy path a discrete GPU takes and expect the very same frame.
  auto draw_scene = [&] {
    const MeshHandle sphere = renderer->create_mesh(testing::make_sphere(1.0f));
    MaterialDesc desc;
    desc.base_color_texture = renderer->create_texture(testing::make_checkerboard(64, 64, 8));
    const MaterialHandle material = renderer->create_material(desc);
    Scene scene;
    scene.camera = Camera::perspective({0, 1, 4}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f, 0.1f, 20.0f);
    scene.add_light(DirectionalLight{{-1, -1, -1}, glm::vec3(1.0f)});
    scene.add_instance(sphere, material, glm::mat4(1.0f));
    return render(scene);
  };
  const RgbaImage mapped = draw_scene();
  make(kSize, kSize);
  detail::test_options(*device).force_staging_uploads = true;
  const RgbaImage staged = draw_scene();
  EXPECT_EQ(mapped.pixels, staged.pixels);
  // And it is not an empty frame.
  EXPECT_NE(mapped.at(64, 64), glm::u8vec4(0, 0, 0, 255));
}

TEST_F(RenderTest, PerFrameBuffersGrowPastTheirFirstCapacity) {
  // More instances and joints than the first per-frame buffers hold (64 instances, 256 joints).
  const MeshHandle beam = renderer->create_mesh(testing::make_two_bone_beam(4));
  const MaterialHandle white = renderer->create_material({});
  const std::vector<glm::mat4> joints(8, glm::mat4(1.0f));
  Scene scene;
  scene.camera = top_down();
  scene.ambient = glm::vec3(1.0f);
  for (int k = 0; k < 200; ++k) {
    scene.add_skinned_instance(beam, white,
                               glm::translate(glm::mat4(1.0f), {-2.0f + 0.02f * k, 0, 0}), joints);
  }
  for (int frame = 0; frame < 3; ++frame) render(scene);
  EXPECT_EQ(renderer->last_frame_stats().instances, 200u);
  EXPECT_EQ(renderer->last_frame_stats().draw_calls, 1u);
}

TEST_F(RenderTest, RejectsUnknownHandles) {
  const MeshHandle quad = renderer->create_mesh(testing::make_quad(1.0f));
  const MaterialHandle material = renderer->create_material({});
  Scene scene;
  scene.add_instance(MeshHandle{42}, material, glm::mat4(1.0f));
  EXPECT_THROW(renderer->draw(*target, scene), render::Error);
  scene.clear();
  scene.add_instance(quad, MaterialHandle{42}, glm::mat4(1.0f));
  EXPECT_THROW(renderer->draw(*target, scene), render::Error);
  MaterialDesc bad_texture;
  bad_texture.base_color_texture = TextureHandle{42};
  EXPECT_THROW(renderer->create_material(bad_texture), render::Error);
}

TEST_F(RenderTest, RejectsInvalidSceneSettings) {
  Scene scene;
  scene.fog = Fog{true, glm::vec3(0.5f), 10.0f, 10.0f};
  EXPECT_THROW(renderer->draw(*target, scene), render::Error);
  scene.fog = Fog{true, glm::vec3(0.5f), 1.0f, std::numeric_limits<float>::infinity()};
  EXPECT_THROW(renderer->draw(*target, scene), render::Error);
  scene.fog = Fog{};
  scene.ambient = glm::vec3(-0.1f, 0, 0);
  EXPECT_THROW(renderer->draw(*target, scene), render::Error);
  scene.ambient = glm::vec3(std::numeric_limits<float>::quiet_NaN());
  EXPECT_THROW(renderer->draw(*target, scene), render::Error);
  scene.ambient = glm::vec3(0.1f);
  scene.clear_color.g = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(renderer->draw(*target, scene), render::Error);
  scene.clear_color = {0, 0, 0, 1};
  EXPECT_TRUE(renderer->draw(*target, scene));
}

TEST_F(RenderTest, RejectsInvalidResources) {
  MeshData mesh = testing::make_quad(1.0f);
  mesh.indices[0] = 99;
  EXPECT_THROW(renderer->create_mesh(mesh), render::Error);
  TextureData texture = testing::make_checkerboard(4, 4, 1);
  texture.rgba.pop_back();
  EXPECT_THROW(renderer->create_texture(texture), render::Error);
  EXPECT_THROW(renderer->create_material({.shininess = 0.0f}), render::Error);
}

TEST_F(RenderTest, OffscreenTargetRejectsBadSizesAndEarlyReads) {
  EXPECT_THROW(OffscreenTarget(*device, 0, 16), render::Error);
  EXPECT_THROW(OffscreenTarget(*device, 16, OffscreenTarget::kMaxSize + 1), render::Error);
  OffscreenTarget fresh(*device, 8, 8);
  EXPECT_THROW(fresh.read_pixels(), std::logic_error);
  EXPECT_EQ(fresh.extent(), glm::uvec2(8, 8));
}

TEST_F(RenderTest, ClearColourFillsAnEmptyFrame) {
  Scene scene;
  scene.clear_color = {0.2f, 0.4f, 0.6f, 1.0f};
  const RgbaImage image = render(scene);
  // 0.2 * 255 = 51, 0.4 * 255 = 102, 0.6 * 255 = 153.
  EXPECT_EQ(image.at(0, 0), glm::u8vec4(51, 102, 153, 255));
  EXPECT_EQ(image.at(127, 127), glm::u8vec4(51, 102, 153, 255));
}

}  // namespace
}  // namespace skitter::render
