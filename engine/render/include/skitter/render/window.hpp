#pragma once
// A desktop window (GLFW, no client API): what a WindowTarget presents into.

#include <cstdint>
#include <string>

#include <glm/vec2.hpp>

struct GLFWwindow;

namespace skitter::render {

struct WindowDesc {
  std::string title = "skitter";
  std::uint32_t width = 1280;
  std::uint32_t height = 720;
  bool resizable = true;
};

class Window {
 public:
  // Throws VulkanUnavailableError when GLFW cannot start (no display) or has no Vulkan support.
  explicit Window(const WindowDesc& desc);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  bool should_close() const;
  void poll_events();
  // Like poll_events, but sleeps until an event arrives or `timeout_seconds` pass: for idling
  // while minimised instead of spinning.
  void wait_events(double timeout_seconds);
  // Pixels; (0, 0) while minimised.
  glm::uvec2 framebuffer_size() const;
  void set_size(std::uint32_t width, std::uint32_t height);
  void iconify();
  void restore();
  // For input handling by the game.
  GLFWwindow* native() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace skitter::render
