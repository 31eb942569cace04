#pragma once
// A Dear ImGui overlay drawn over a frame, with every Vulkan object kept inside the renderer.
//
// The layer owns the ImGui context, ImGui's Vulkan backend (font texture, pipeline, a descriptor
// pool, a render pass that loads and stores the frame's colour) and, with a window, ImGui's GLFW
// backend. The application builds the UI itself between new_frame() and ImGui::Render():
//
//   layer.new_frame(target.extent(), 1.0f / 30.0f);
//   ImGui::NewFrame();
//   ImGui::SliderFloat("f", &f, 0.1f, 5.0f);
//   ImGui::Render();
//   renderer.draw(target, scene, &layer);  // records ImGui::GetDrawData() after the scene
//
// ImGui allocates internally while building and drawing the UI; the layer itself allocates only
// when it meets a new target image (one framebuffer per image, rebuilt with the swapchain).

#include <cstdint>
#include <memory>

#include <glm/vec2.hpp>

namespace skitter::render {

class FrameTarget;
class Renderer;
class Window;
namespace detail {
struct Access;  // src/impl_access.hpp
}

class ImGuiLayer {
 public:
  // For targets with `target`'s colour format (an OffscreenTarget, or a WindowTarget's swapchain).
  // With a window, ImGui's GLFW backend reads the mouse position and display size from it; it
  // installs no GLFW callbacks: the application forwards events with the forward_* functions.
  // Without one (headless), new_frame() sets the display size and time step, so frames are
  // deterministic. One layer at a time (ImGui has one current context); throws std::logic_error
  // when another exists. Destroy it before the Renderer.
  ImGuiLayer(Renderer& renderer, FrameTarget& target, Window* window = nullptr);
  ~ImGuiLayer();  // waits for the GPU
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Call before ImGui::NewFrame(). Headless: display_size and delta_seconds (> 0, else 1/30) are
  // ImGui's display size and time step. With a window, GLFW's framebuffer size and clock are used.
  void new_frame(glm::uvec2 display_size, float delta_seconds);

  // Whether ImGui uses the mouse / keyboard now (the pointer is over a window, a widget is
  // active): the application should then not act on those events itself.
  bool wants_mouse() const;
  bool wants_keyboard() const;

  // GLFW events for ImGui, with GLFW's arguments (the application's callbacks call these).
  void forward_key(int key, int scancode, int action, int mods);
  void forward_char(unsigned int codepoint);
  void forward_mouse_button(int button, int action, int mods);
  void forward_scroll(double x_offset, double y_offset);

  struct Impl;  // opaque; defined in src/imgui_layer_impl.hpp

 private:
  friend struct detail::Access;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skitter::render
