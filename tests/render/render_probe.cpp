// skitter-render-probe [--validate]: makes a device, draws one empty offscreen frame and reads it
// back. Prints `device: NAME (TYPE)` and, with --validate, `validation: E errors, W warnings`.
// Exit 0 on success, 1 with one line on stderr when Vulkan is unavailable or fails.

#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>

#include "skitter/render/device.hpp"
#include "skitter/render/error.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/renderer.hpp"

int main(int argc, char** argv) {
  using namespace skitter::render;
  const bool validate = argc > 1 && std::strcmp(argv[1], "--validate") == 0;
  ValidationCounter counter;
  try {
    {
      Device device({.validation = validate, .validation_counter = &counter});
      std::printf("device: %s (%s)\n", device.info().name.c_str(), device.info().type.c_str());
      Renderer renderer(device);
      OffscreenTarget target(device, 16, 16);
      Scene scene;
      renderer.draw(target, scene);
      target.read_pixels();
    }
    if (validate) std::printf("%s\n", counter.summary().c_str());
    return counter.errors() + counter.warnings() == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skitter-render-probe: %s\n", e.what());
    return 1;
  }
}
