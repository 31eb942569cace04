// Draws a glTF model offscreen, framed by its bounds at rest, and writes frame.png into the
// working folder. With --validate it runs under the Vulkan validation layer and fails on any
// warning or error. Exit codes: 0 written, 1 the PNG could not be written or another error,
// 2 bad arguments, 3 a file that cannot be loaded or drawn, 4 no usable Vulkan, 5 validation.
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <skitter/assets.hpp>
#include <skitter/model.hpp>
#include <skitter/render.hpp>

namespace {

int draw(const std::string& path, bool validate) {
  using namespace skitter;
  assets::Model gltf;
  try {
    gltf = assets::load_gltf(path);
  } catch (const assets::LoadError& e) {  // names the file and what is wrong with it
    std::fprintf(stderr, "draw_model: %s\n", e.what());
    return 3;
  }
  if (gltf.default_scene < 0) {
    std::fprintf(stderr, "draw_model: %s: the file has no scene to draw\n", path.c_str());
    return 3;
  }
  render::ValidationCounter validation;
  {
    std::optional<render::Device> device;
    try {
      device.emplace(render::DeviceDesc{.validation = validate, .validation_counter = &validation});
    } catch (const render::VulkanUnavailableError& e) {
      std::fprintf(stderr, "draw_model: %s\n", e.what());
      return 4;
    }
    render::Renderer renderer(*device);
    render::OffscreenTarget target(*device, 640, 480);
    std::optional<model::ModelView> view;
    try {
      view.emplace(renderer, gltf);  // uploads every mesh, texture and material once
    } catch (const model::ModelUploadError& e) {
      std::fprintf(stderr, "draw_model: %s: %s\n", path.c_str(), e.what());
      return 3;
    }

    // The default scene at rest: every node's transform, then the box around every vertex.
    const std::vector<glm::mat4> globals =
        assets::compute_global_transforms(gltf, gltf.default_scene, assets::make_rest_pose(gltf));
    render::Scene scene;
    scene.camera =
        model::frame_camera(assets::compute_bounds(gltf, gltf.default_scene, globals), 640.f / 480);
    scene.ambient = glm::vec3(0.3f);
    scene.clear_color = glm::vec4(0.55f, 0.62f, 0.7f, 1.0f);
    scene.add_light(render::DirectionalLight{{-0.4f, -1.0f, -0.5f}, glm::vec3(0.85f)});
    view->add_to_scene(scene, globals);

    renderer.draw(target, scene);
    render::write_png("frame.png", target.read_pixels());  // core::WriteError if it cannot
    renderer.wait_idle();
  }  // the device shuts down here: its leak reports arrive before the count below
  if (validate) {
    std::printf("%s\n", validation.summary().c_str());
    if (validation.errors() + validation.warnings() > 0) return 5;
  }
  std::printf("wrote frame.png\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const bool validate = args.size() == 2 && args[1] == "--validate";
  if (args.size() != 1 && !validate) {
    std::fprintf(stderr, "usage: draw_model MODEL.gltf|MODEL.glb [--validate]\n");
    return 2;
  }
  try {
    return draw(args[0], validate);
  } catch (const std::exception& e) {  // a failed write (core::WriteError) or Vulkan call
    std::fprintf(stderr, "draw_model: %s\n", e.what());
    return 1;
  }
}
