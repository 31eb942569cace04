// Renderer::draw and OffscreenTarget::read_pixels allocate nothing on the C++ heap once warmed up
// (the per-frame buffers and scratch keep their capacity). This executable replaces the global
// operator new to count allocations, so it is its own test binary. It counts what the renderer
// (and any C++ in the driver) allocates; lavapipe's own malloc calls are not counted.

#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "skitter/render/device.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/png_encoder.hpp"
#include "skitter/render/renderer.hpp"
#include "test_meshes.hpp"

namespace skitter::render {
namespace {

TEST(RenderNoAllocation, WarmedUpFramesAllocateNothing) {
  ValidationCounter counter;
  {
    // No validation layer here: it is C++ and allocates through this operator new for every
    // command it checks; the window and golden tests run with it.
    Device device({.validation = false, .validation_counter = &counter});
    Renderer renderer(device);
    OffscreenTarget target(device, 64, 64);
    const MeshHandle beam = renderer.create_mesh(testing::make_two_bone_beam());
    const MeshHandle sphere = renderer.create_mesh(testing::make_sphere(0.5f, 8, 16));
    const MaterialHandle material = renderer.create_material({});
    // A ground that only receives: drawn in parts, with the shadow lookup under the casters only.
    const MeshHandle ground = renderer.create_mesh(testing::make_quad(30.0f));
    const MaterialHandle ground_material = renderer.create_material({.casts_shadows = false});
    const std::vector<glm::mat4> joints = {glm::mat4(1.0f), glm::mat4(1.0f)};
    Scene scene;
    RgbaImage pixels;
    auto frame = [&](int n) {
      scene.clear();
      scene.camera = Camera::perspective({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f, 0.1f, 50.0f);
      scene.add_light(DirectionalLight{{-1, -1, -1}, glm::vec3(1.0f)});
      scene.add_light(PointLight{{0, 2, 0}, glm::vec3(1.0f), {1, 0.1f, 0.1f}});
      scene.add_instance(ground, ground_material,
                         glm::translate(glm::mat4(1.0f), {0.0f, -0.5f, 0.0f}));
      // 40 casters on even frames, 16 on odd ones: each caster's footprint, and their union past
      // 32 casters.
      for (int k = 0; k < (n % 2 == 0 ? 20 : 8); ++k) {
        const glm::mat4 model = glm::translate(
            glm::mat4(1.0f), {float(k % 5) - 2.0f, 0.0f, float(k / 5) - 2.0f + 0.01f * n});
        scene.add_skinned_instance(beam, material, model, joints);
        scene.add_instance(sphere, material, model);
        scene.add_line({0, 0, 0}, {0, 1, 0}, {1, 0, 0});
      }
      renderer.draw(target, scene);
      target.read_pixels(pixels);
    };
    for (int n = 0; n < 5; ++n) frame(n);  // warm up: pipelines, buffer capacities
    const long before = skitter::testing::allocation_count();
    for (int n = 0; n < 20; ++n) frame(n);
    EXPECT_EQ(skitter::testing::allocation_count() - before, 0);
    EXPECT_EQ(renderer.last_frame_stats().shadow_casters, 16u);  // the shadow pass ran too
    EXPECT_EQ(renderer.last_frame_stats().shadow_receivers, 17u);
    EXPECT_GT(renderer.last_frame_stats().draw_calls, 4u) << "the ground drawn in parts";
  }
  EXPECT_EQ(counter.errors(), 0u);
  EXPECT_EQ(counter.warnings(), 0u);
}

// The headless tools encode every frame with one PngEncoder per writer thread.
TEST(RenderNoAllocation, AWarmedUpPngEncoderAllocatesNothing) {
  RgbaImage image{320, 180, std::vector<std::uint8_t>(320 * 180 * 4)};
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::uint8_t(i * 31 / 7);
  PngEncoder encoder;
  std::size_t bytes = encoder.encode(image).size();
  const long before = skitter::testing::allocation_count();
  for (int n = 0; n < 5; ++n) {
    image.pixels[std::size_t(n) * 4] = std::uint8_t(n);
    bytes += encoder.encode(image).size();
  }
  EXPECT_EQ(skitter::testing::allocation_count() - before, 0);
  EXPECT_GT(bytes, 0u);
}

TEST(RenderNoAllocation, CounterSeesAllocations) {
  const long before = skitter::testing::allocation_count();
  int* volatile p = new int(3);
  delete p;
  EXPECT_EQ(skitter::testing::allocation_count() - before, 1);
}

}  // namespace
}  // namespace skitter::render
