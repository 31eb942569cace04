// The window path: a GLFW window swapchain on the same Renderer, for a few frames, through a
// resize and a minimise. Needs an X display: ctest runs it under `xvfb-run -a`; run by hand
// without DISPLAY it skips.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include <glm/gtc/matrix_transform.hpp>

#include "skitter/render/device.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/renderer.hpp"
#include "skitter/render/window.hpp"
#include "test_meshes.hpp"

namespace skitter::render {
namespace {

TEST(WindowTarget, DrawsThroughResizeAndMinimise) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    GTEST_SKIP() << "no DISPLAY: run under xvfb-run (ctest does when xvfb-run is installed)";
  }
  ValidationCounter counter;
  {
    Device device({.validation = true, .window_support = true, .validation_counter = &counter});
    Window window({.title = "skitter window test", .width = 160, .height = 120});
    WindowTarget target(device, window);
    Renderer renderer(device);
    const MeshHandle sphere = renderer.create_mesh(testing::make_sphere(1.0f));
    const MaterialHandle material =
        renderer.create_material({.base_color_factor = {0.9f, 0.4f, 0.2f, 1}});
    Scene scene;
    scene.add_light(DirectionalLight{{-1, -1, -1}, glm::vec3(1.0f)});
    scene.add_instance(sphere, material, glm::mat4(1.0f));
    scene.add_line({-1, -1, 0}, {1, 1, 0}, {1, 1, 0});
    auto frames = [&](int count) {
      int drawn = 0;
      for (int i = 0; i < count; ++i) {
        window.poll_events();
        const glm::uvec2 size = target.extent();
        const float aspect = size.y > 0 ? float(size.x) / float(size.y) : 1.0f;
        scene.camera =
            Camera::perspective({0, 1, 4}, {0, 0, 0}, {0, 1, 0}, 0.8f, aspect, 0.1f, 20.0f);
        drawn += renderer.draw(target, scene) ? 1 : 0;
      }
      return drawn;
    };
    EXPECT_EQ(frames(5), 5);
    EXPECT_EQ(target.swapchain_generation(), 1u);

    window.set_size(240, 180);
    for (int i = 0; i < 50 && window.framebuffer_size() != glm::uvec2(240, 180); ++i)
      window.poll_events();
    EXPECT_EQ(window.framebuffer_size(), glm::uvec2(240, 180));
    EXPECT_EQ(frames(5), 5);
    EXPECT_GE(target.swapchain_generation(), 2u) << "the swapchain is rebuilt for the new size";

    // Minimised: frames are skipped while the window is iconified (framebuffer_size() is (0, 0)),
    // then drawing resumes. Iconifying needs a window manager: under one
    // (tests/support/with_window_manager.sh) it must happen; a bare Xvfb ignores the request.
    window.iconify();
    for (int i = 0; i < 100 && window.framebuffer_size() != glm::uvec2(0, 0); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      window.poll_events();
    }
    const bool minimised = window.framebuffer_size() == glm::uvec2(0, 0);
    if (std::getenv("SKITTER_TEST_WINDOW_MANAGER")) {
      EXPECT_TRUE(minimised) << "a window manager runs, yet the window was not iconified";
    }
    std::printf("window test: the server %s the window\n",
                minimised ? "minimised" : "did not minimise");
    EXPECT_EQ(frames(3), minimised ? 0 : 3);
    window.restore();
    for (int i = 0; i < 10; ++i) window.poll_events();
    EXPECT_EQ(frames(5), 5);
    renderer.wait_idle();
  }
  EXPECT_EQ(counter.errors(), 0u);
  EXPECT_EQ(counter.warnings(), 0u);
}

}  // namespace
}  // namespace skitter::render
