#include "game_app.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <vector>

#include "contact_sheet.hpp"
#include "frame_output.hpp"
#include "game_session.hpp"
#include "input_script.hpp"
#include "overlay.hpp"
#include "skitter/cli/exit_codes.hpp"
#include "skitter/cli/limits.hpp"
#include "skitter/render/device.hpp"
#include "skitter/render/error.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/image.hpp"
#include "skitter/render/imgui_layer.hpp"
#include "skitter/render/window.hpp"

namespace skitter::game {

static_assert(cli::kMaxImageSide <= render::OffscreenTarget::kMaxSize);

namespace {

using Clock = std::chrono::steady_clock;

// The game owns its process, so it opts in to the Device's malloc tuning for CPU devices
// (DeviceDesc::tune_malloc_for_cpu_device): 32 skinned meshes render 2 to 3 times faster with it
// on lavapipe (BENCHMARKS.md, "malloc tuning as an opt-in").
constexpr bool kTuneMallocForCpuDevice = true;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::optional<InputScriptPlayer> load_script(const GameOptions& o) {
  if (!o.script) return std::nullopt;
  return InputScriptPlayer(load_input_script(*o.script));
}

// Prints the validation line when asked for and turns problems into exit code 5.
int finish_validation(const GameOptions& o, const render::ValidationCounter& counter, int status) {
  if (!o.validate) return status;
  std::cout << counter.summary() << "\n";
  if (counter.errors() + counter.warnings() > 0) {
    for (const std::string& p : counter.problems()) std::cerr << "skitter: " << p << "\n";
    return status == 0 ? cli::kExitValidation : status;
  }
  return status;
}

// Builds the overlay's widgets for this frame (before fill_scene: a leg count change respawns).
void build_overlay(render::ImGuiLayer& layer, glm::uvec2 size, Overlay& overlay,
                   GameSession& session, const InputState& input, const OverlayStats& stats,
                   float delta_seconds) {
  overlay.sample(session);
  if (!input.overlay_visible()) return;
  if (!overlay.built_once()) {
    // ImGui lays a new window out on its first frame and draws it from the second: lay it out
    // once without drawing, so the first frame shown has the panel.
    layer.new_frame(size, delta_seconds);
    ImGui::NewFrame();
    overlay.build(session, stats);
    ImGui::EndFrame();
  }
  layer.new_frame(size, delta_seconds);
  ImGui::NewFrame();
  overlay.build(session, stats);
  ImGui::Render();
}

struct Timings {
  double simulate_ms = 0, scene_ms = 0, render_ms = 0, write_ms = 0;
  int frames = 0;
  std::vector<double> frame_render_ms;  // per frame: render and readback

  // The first frame builds the renderer's pipelines; the median of the others (at least one) is
  // the steady rate.
  double steady_render_ms() const {
    std::vector<double> rest(frame_render_ms.begin() + 1, frame_render_ms.end());
    std::nth_element(rest.begin(), rest.begin() + rest.size() / 2, rest.end());
    return rest[rest.size() / 2];
  }
};

}  // namespace

std::filesystem::path default_asset_dir() {
  if (const char* env = std::getenv("SKITTER_ASSETS"); env && *env) return env;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  // Without /proc the path stays relative to the working directory; a missing file then names it.
  return (error ? std::filesystem::path() : exe.parent_path()) / SKITTER_ASSET_DIR_FROM_EXE;
}

int run_headless(const GameOptions& o, const std::filesystem::path& asset_dir) {
  std::optional<InputScriptPlayer> script = load_script(o);
  render::ValidationCounter validation;
  std::optional<render::Device> device;
  try {
    device.emplace(render::DeviceDesc{.validation = o.validate,
                                      .tune_malloc_for_cpu_device = kTuneMallocForCpuDevice,
                                      .validation_counter = &validation});
  } catch (const render::VulkanUnavailableError& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return cli::kExitNoDevice;
  }
  const int frames = o.frames.value_or(kDefaultHeadlessFrames);
  if (o.write_pngs) std::filesystem::create_directories(o.out_dir);
  Timings timings;
  double flush_ms = 0, png_ms = 0, video_ms = 0, loop_ms = 0;
  int written = 0;
  std::string encoder;  // the video's
  {
    // Before the session: a video that cannot be opened fails before any work.
    frames::FrameOutput output(
        frames::FrameOutputDesc{.width = o.width,
                                .height = o.height,
                                .png_dir = o.write_pngs ? std::optional(o.out_dir) : std::nullopt,
                                .video = o.video,
                                .fps = kHeadlessFps});
    render::Renderer renderer(*device);
    GameConfig config{o.legs,     o.seed,  asset_dir, o.demo || !o.script,
                      o.creature, o.crowd, o.threads, o.model};
    GameSession session(renderer, config);
    render::OffscreenTarget target(*device, o.width, o.height);
    render::Scene scene;
    scene.shadows.enabled = o.shadows;
    InputState input;
    input.set_overlay_visible(o.overlay);
    render::ImGuiLayer layer(renderer, target);
    Overlay overlay;
    ContactSheet sheet(320, 4);
    const int stride = contact_sheet_stride(frames);
    const double dt = 1.0 / kHeadlessFps;
    timings.frame_render_ms.reserve(static_cast<std::size_t>(frames));
    const auto loop_start = Clock::now();
    for (int i = 0; i < frames && !input.quit_requested(); ++i) {
      auto t0 = Clock::now();
      if (script) {
        for (const InputEvent& e : script->due(i * dt)) input.apply(e);
      }
      const int steps = session.update(dt, input);
      timings.simulate_ms += ms_since(t0);
      t0 = Clock::now();
      build_overlay(layer, target.extent(), overlay, session, input,
                    OverlayStats{1000.0 * dt, steps, 0.0, false}, static_cast<float>(dt));
      scene.clear();
      session.fill_scene(scene, static_cast<float>(o.width) / static_cast<float>(o.height),
                         input.debug_lines_visible());
      timings.scene_ms += ms_since(t0);
      t0 = Clock::now();
      renderer.draw(target, scene, input.overlay_visible() ? &layer : nullptr);
      double render_ms = ms_since(t0);
      // Waits only while the writer thread still holds every buffer.
      t0 = Clock::now();
      render::RgbaImage& image = output.next_buffer();
      timings.write_ms += ms_since(t0);
      t0 = Clock::now();
      target.read_pixels(image);
      render_ms += ms_since(t0);
      timings.render_ms += render_ms;
      timings.frame_render_ms.push_back(render_ms);
      t0 = Clock::now();
      if (o.write_pngs && i % stride == 0) sheet.add(image);
      output.submit();
      timings.write_ms += ms_since(t0);
      ++timings.frames;
    }
    const auto flush_start = Clock::now();
    output.finish();
    if (o.write_pngs)
      render::write_png((o.out_dir / "contact_sheet.png").string(), sheet.compose());
    flush_ms = ms_since(flush_start);
    loop_ms = ms_since(loop_start);
    png_ms = output.png_ms();
    video_ms = output.video_ms();
    written = output.frames_written();
    encoder = output.video_encoder();
    renderer.wait_idle();
  }
  device.reset();
  const double n = std::max(timings.frames, 1);
  if (o.write_pngs) {
    std::printf("skitter: wrote %d frames and contact_sheet.png to %s\n", timings.frames,
                o.out_dir.string().c_str());
  }
  if (o.video) {
    std::printf("skitter: wrote %d frames to %s (%s)\n", written, o.video->string().c_str(),
                encoder.c_str());
  }
  if (o.discard)
    std::printf("skitter: rendered %d frames and wrote nothing (--discard)\n", timings.frames);
  std::printf(
      "skitter: per frame: simulate %.2f ms, scene+skinning %.2f ms, render+readback %.2f ms, "
      "waiting for the writer %.2f ms (%.1f fps without it)\n",
      timings.simulate_ms / n, timings.scene_ms / n, timings.render_ms / n,
      (timings.write_ms + flush_ms) / n,
      1000.0 / ((timings.simulate_ms + timings.scene_ms + timings.render_ms) / n));
  if (timings.frames > 1) {
    const double steady = timings.steady_render_ms();
    std::printf(
        "skitter: render+readback: first frame %.1f ms (it builds the pipelines), median of the "
        "rest %.2f ms (%.1f fps)\n",
        timings.frame_render_ms.front(), steady, 1000.0 / steady);
  }
  std::printf("skitter: %d frames in %.2f s, everything included: %.1f fps\n", timings.frames,
              loop_ms / 1000.0, 1000.0 * timings.frames / std::max(loop_ms, 1e-3));
  if (!o.discard) {
    std::printf("skitter: writer thread per frame: png %.2f ms, video %.2f ms\n", png_ms / n,
                video_ms / n);
  }
  return finish_validation(o, validation, 0);
}

namespace {

// GLFW callbacks feed this; the window's user pointer points at it.
struct WindowInput {
  InputState* state = nullptr;
  render::ImGuiLayer* imgui = nullptr;  // gets every event first
  bool dragging = false;
  double last_x = 0, last_y = 0;
};

std::optional<Key> key_from_glfw(int key) {
  switch (key) {
    case GLFW_KEY_W:
      return Key::kW;
    case GLFW_KEY_A:
      return Key::kA;
    case GLFW_KEY_S:
      return Key::kS;
    case GLFW_KEY_D:
      return Key::kD;
    case GLFW_KEY_Q:
      return Key::kQ;
    case GLFW_KEY_E:
      return Key::kE;
    case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT:
      return Key::kShift;
    case GLFW_KEY_F1:
      return Key::kF1;
    case GLFW_KEY_F2:
      return Key::kF2;
    case GLFW_KEY_ESCAPE:
      return Key::kEscape;
    default:
      return std::nullopt;
  }
}

void install_callbacks(GLFWwindow* window, WindowInput* input) {
  glfwSetWindowUserPointer(window, input);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
    auto* in = static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
    if (!in) return;
    in->imgui->forward_key(key, scancode, action, mods);
    const std::optional<Key> k = key_from_glfw(key);
    if (!k) return;
    // Typing into a widget is not steering; releases always pass so no key stays held, and F1
    // and Esc always work.
    const bool imgui_owns = in->state->overlay_visible() && in->imgui->wants_keyboard() &&
                            *k != Key::kF1 && *k != Key::kEscape;
    if (action == GLFW_PRESS && !imgui_owns) in->state->key_down(*k);
    if (action == GLFW_RELEASE) in->state->key_up(*k);
  });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int codepoint) {
    auto* in = static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
    if (in) in->imgui->forward_char(codepoint);
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
    auto* in = static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
    if (!in) return;
    in->imgui->forward_mouse_button(button, action, mods);
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    // A press on the overlay drags its slider, not the camera; a release always ends a drag.
    if (action == GLFW_PRESS && in->state->overlay_visible() && in->imgui->wants_mouse()) return;
    in->dragging = action == GLFW_PRESS;
    glfwGetCursorPos(w, &in->last_x, &in->last_y);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    auto* in = static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
    if (in && in->dragging)
      in->state->add_drag(static_cast<float>(x - in->last_x), static_cast<float>(y - in->last_y));
    in->last_x = x;
    in->last_y = y;
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double dx, double dy) {
    auto* in = static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
    if (!in) return;
    in->imgui->forward_scroll(dx, dy);
    if (in->state->overlay_visible() && in->imgui->wants_mouse()) return;
    in->state->add_wheel(static_cast<float>(dy));
  });
}

}  // namespace

int run_windowed(const GameOptions& o, const std::filesystem::path& asset_dir) {
  std::optional<InputScriptPlayer> script = load_script(o);
  render::ValidationCounter validation;
  std::optional<render::Device> device;
  std::optional<render::Window> window;
  try {
    device.emplace(render::DeviceDesc{.validation = o.validate,
                                      .window_support = true,
                                      .tune_malloc_for_cpu_device = kTuneMallocForCpuDevice,
                                      .validation_counter = &validation});
    window.emplace(render::WindowDesc{"Skitter", o.width, o.height, true});
  } catch (const render::VulkanUnavailableError& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return cli::kExitNoDevice;
  }
  {
    render::Renderer renderer(*device);
    GameSession session(renderer, GameConfig{o.legs, o.seed, asset_dir, o.demo, o.creature, o.crowd,
                                             o.threads, o.model});
    render::WindowTarget target(*device, *window);
    render::Scene scene;
    scene.shadows.enabled = o.shadows;
    InputState input;
    input.set_overlay_visible(o.overlay);
    render::ImGuiLayer layer(renderer, target, &*window);
    Overlay overlay;
    WindowInput window_input{&input, &layer};
    install_callbacks(window->native(), &window_input);
    const auto start = Clock::now();
    auto last = start;
    int frames = 0;
    while (!window->should_close() && !input.quit_requested() &&
           (!o.frames || frames < *o.frames)) {
      window->poll_events();
      const auto now = Clock::now();
      const double dt = std::min(std::chrono::duration<double>(now - last).count(), 0.25);
      last = now;
      if (script) {
        for (const InputEvent& e : script->due(std::chrono::duration<double>(now - start).count()))
          input.apply(e);
      }
      const auto update_start = Clock::now();
      const int steps = session.update(dt, input);
      const double update_ms = ms_since(update_start);
      const glm::uvec2 size = target.extent();
      if (size.x == 0 || size.y == 0) {  // minimised: nothing to draw into, so idle, not spin
        window->wait_events(0.05);
        continue;
      }
      build_overlay(layer, size, overlay, session, input,
                    OverlayStats{1000.0 * dt, steps, update_ms, true}, static_cast<float>(dt));
      scene.clear();
      session.fill_scene(scene, static_cast<float>(size.x) / static_cast<float>(size.y),
                         input.debug_lines_visible());
      renderer.draw(target, scene, input.overlay_visible() ? &layer : nullptr);
      ++frames;
    }
    renderer.wait_idle();
    glfwSetWindowUserPointer(window->native(), nullptr);
  }
  window.reset();
  device.reset();
  return finish_validation(o, validation, 0);
}

}  // namespace skitter::game
