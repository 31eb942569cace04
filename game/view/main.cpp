// skitter-view MODEL [--time T] [--size WxH] [--out FILE.png]
//              [--frames N --fps F [--out-dir DIR] [--video FILE.mp4|.webm] | --discard]
//              [--shadows on|off] [--shading phong|gouraud] [--validate]
// Frames a glTF model automatically (camera from its bounds), samples its first animation and
// writes PNGs, on any Vulkan device (lavapipe included).
//
// Exit codes (skitter/cli/exit_codes.hpp): 0 success, also for --help; 2 bad arguments; 3 the
// model could not be loaded; 4 no usable Vulkan; 5 validation reported warnings or errors; 1 a
// failed write or anything else. One line on stderr says what failed.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frame_output.hpp"
#include "skitter/assets/animation_sampling.hpp"
#include "skitter/assets/bounds.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/assets/scene_pose.hpp"
#include "skitter/cli/args.hpp"
#include "skitter/cli/exit_codes.hpp"
#include "skitter/cli/limits.hpp"
#include "skitter/cli/renderer_asan_options.hpp"
#include "skitter/cli/tool.hpp"
#include "skitter/core/atomic_file.hpp"
#include "skitter/model/framing.hpp"
#include "skitter/model/model_view.hpp"
#include "skitter/render/device.hpp"
#include "skitter/render/error.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/image.hpp"
#include "skitter/video/video_writer.hpp"

namespace {

using namespace skitter;

static_assert(cli::kMaxImageSide <= render::OffscreenTarget::kMaxSize);

constexpr const char* kUsage =
    "usage: skitter-view MODEL [--time T] [--size WxH] [--out FILE.png]\n"
    "                    [--frames N --fps F [--out-dir DIR] [--video FILE.mp4|.webm]\n"
    "                    [--discard]] [--shadows on|off] [--shading phong|gouraud]\n"
    "                    [--validate] [--help]\n";

struct Options {
  bool help = false;
  std::string model;
  double time = 0.0;
  std::uint32_t width = 512, height = 512;
  std::string out;
  int frames = 0;  // 0: one image to --out
  double fps = 30.0;
  std::string out_dir;
  std::string video;
  bool discard = false;  // --frames: render and read back, write nothing
  bool validate = false;
  bool shadows = true;
  render::Shading shading = render::Shading::kPhong;  // for every material of the model
};

Options parse(int argc, char** argv) {
  const cli::Args a(std::vector<std::string>(argv + 1, argv + argc),
                    {"time", "size", "out", "frames", "fps", "out-dir", "video", "shadows",
                     "shading"},
                    {"validate", "discard"}, 1);
  Options o;
  if (a.help()) {
    o.help = true;
    return o;
  }
  if (a.positionals().empty()) throw cli::UsageError("no MODEL given");
  o.model = a.positionals().front();
  o.time = a.number("time", o.time);
  const cli::ImageSize size = a.image_size("size", {o.width, o.height});
  o.width = size.width;
  o.height = size.height;
  o.out = a.text("out", "");
  o.frames = static_cast<int>(a.integer("frames", 0, 1, cli::kMaxFrames));
  o.fps = a.number("fps", o.fps);
  if (!(o.fps > 0.0 && o.fps <= 1000.0)) throw cli::UsageError("--fps must be in (0, 1000]");
  o.out_dir = a.text("out-dir", "");
  o.video = a.text("video", "");
  o.discard = a.has("discard");
  o.validate = a.has("validate");
  if (!o.video.empty() && !video::codec_for(o.video))
    throw cli::UsageError("--video needs a .mp4 (H.264) or .webm (VP9) file name");
  if (!o.video.empty() && (o.width % 2 != 0 || o.height % 2 != 0))
    throw cli::UsageError("--video needs an even --size (4:2:0 chroma)");
  if (o.discard && (!o.out_dir.empty() || !o.video.empty()))
    throw cli::UsageError("--discard writes nothing: give it without --out-dir and --video");
  if (o.frames > 0 && o.out_dir.empty() && o.video.empty() && !o.discard)
    throw cli::UsageError("--frames needs --out-dir, --video or --discard");
  o.shadows = a.choice("shadows", {"off", "on"}, 1) == 1;
  o.shading = a.choice("shading", {"phong", "gouraud"}, 0) == 1 ? render::Shading::kGouraud
                                                                : render::Shading::kPhong;
  if (o.frames == 0 && !o.out_dir.empty()) throw cli::UsageError("--out-dir needs --frames");
  if (o.frames == 0 && !o.video.empty()) throw cli::UsageError("--video needs --frames");
  if (o.frames == 0 && o.discard) throw cli::UsageError("--discard needs --frames");
  if (o.frames == 0 && o.out.empty()) {
    o.out = std::filesystem::path(o.model).stem().string() + ".png";
  }
  return o;
}

void light_scene(render::Scene& scene) {
  scene.ambient = glm::vec3(0.3f);
  scene.clear_color = glm::vec4(0.55f, 0.62f, 0.7f, 1.0f);
  scene.add_light(render::DirectionalLight{glm::vec3(-0.4f, -1.0f, -0.5f), glm::vec3(0.85f)});
  scene.add_light(render::DirectionalLight{glm::vec3(0.6f, -0.2f, 0.7f), glm::vec3(0.25f)});
}

int run(const Options& o) {
  assets::Model model;
  try {
    model = assets::load_gltf(o.model);
  } catch (const assets::LoadError& e) {
    std::cerr << "skitter-view: " << e.what() << "\n";
    return cli::kExitBadInput;
  }
  // Converted before any device starts: a model the bridge refuses could not be loaded (exit 3).
  model::ModelUpload upload;
  try {
    upload = model::convert_model(model);
    for (model::MaterialUpload& m : upload.materials) m.desc.shading = o.shading;
  } catch (const model::ModelUploadError& e) {
    std::cerr << "skitter-view: " << model.source_name << ": " << e.what() << "\n";
    return 3;
  }
  render::ValidationCounter validation;
  std::optional<render::Device> device;
  try {
    device.emplace(render::DeviceDesc{.validation = o.validate, .validation_counter = &validation});
  } catch (const render::VulkanUnavailableError& e) {
    std::cerr << "skitter-view: " << e.what() << "\n";
    return cli::kExitNoDevice;
  }
  int status = cli::kExitOk;
  {
    render::Renderer renderer(*device);
    model::ModelView view(renderer, model, std::move(upload));
    for (const std::string& s : view.skipped()) std::cerr << "skitter-view: skipped " << s << "\n";
    render::OffscreenTarget target(*device, o.width, o.height);
    render::Scene scene;
    scene.shadows.enabled = o.shadows;
    assets::Pose pose = assets::make_rest_pose(model);
    std::vector<glm::mat4> globals(model.nodes.size());
    const bool animated = !model.animations.empty();
    auto pose_at = [&](double t) {
      pose = assets::make_rest_pose(model);
      if (animated) assets::sample_animation(model, 0, static_cast<float>(t), pose);
      if (model.default_scene >= 0)
        assets::compute_global_transforms(model, model.default_scene, pose, globals);
    };
    pose_at(o.time);
    // The camera is framed once, on the first pose, so an animation does not make it jump.
    const assets::Aabb box = model.default_scene >= 0
                                 ? assets::compute_bounds(model, model.default_scene, globals)
                                 : assets::Aabb{};
    scene.camera =
        model::frame_camera(box, static_cast<float>(o.width) / static_cast<float>(o.height));
    const auto draw_at = [&](int i) {
      if (i > 0) pose_at(o.time + i / o.fps);
      scene.clear();
      light_scene(scene);
      view.add_to_scene(scene, globals);
      renderer.draw(target, scene);
    };
    if (o.frames == 0) {
      draw_at(0);
      render::write_png(o.out, target.read_pixels());
    } else {
      if (!o.out_dir.empty()) std::filesystem::create_directories(o.out_dir);
      frames::FrameOutput output(frames::FrameOutputDesc{
          .width = o.width,
          .height = o.height,
          .png_dir =
              o.out_dir.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.out_dir),
          .video = o.video.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.video),
          .fps = o.fps});
      // The writer thread encodes frame i while frame i + 1 renders.
      for (int i = 0; i < o.frames; ++i) {
        draw_at(i);
        target.read_pixels(output.next_buffer());
        output.submit();
      }
      output.finish();
    }
    renderer.wait_idle();
  }
  device.reset();  // shut down before counting: leak reports arrive at destruction
  if (o.validate) {
    std::cout << validation.summary() << "\n";
    if (validation.errors() + validation.warnings() > 0) {
      for (const std::string& p : validation.problems()) std::cerr << "skitter-view: " << p << "\n";
      status = cli::kExitValidation;
    }
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  cli::start_tool();
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const cli::UsageError& e) {
    std::cerr << "skitter-view: " << e.what() << "\n" << kUsage;
    return cli::kExitUsage;
  }
  if (options.help) {
    std::cout << kUsage;
    return cli::finish_stdout("skitter-view", cli::kExitOk);
  }
  int code = cli::kExitFailure;
  try {
    code = run(options);
  } catch (const core::WriteError& e) {
    std::cerr << "skitter-view: " << e.what() << "\n";
    code = cli::kExitWriteFailed;
  } catch (const std::exception& e) {
    std::cerr << "skitter-view: " << e.what() << "\n";
    code = cli::kExitFailure;
  }
  return cli::finish_stdout("skitter-view", code);
}
