#include "skitter/render/window.hpp"

#include <GLFW/glfw3.h>

#include <mutex>
#include <string>

#include "glfw_context.hpp"
#include "skitter/render/error.hpp"

namespace skitter::render {
namespace detail {
namespace {
std::mutex glfw_mutex;
int glfw_users = 0;
}  // namespace

void acquire_glfw() {
  std::lock_guard lock(glfw_mutex);
  if (glfw_users == 0) {
    if (!glfwInit()) {
      const char* description = nullptr;
      glfwGetError(&description);
      throw VulkanUnavailableError(
          std::string("GLFW could not start (is there a display? DISPLAY ") +
          "must name an X server, e.g. under xvfb-run): " +
          (description ? description : "unknown error"));
    }
    if (!glfwVulkanSupported()) {
      glfwTerminate();
      throw VulkanUnavailableError("GLFW found no Vulkan loader with surface support");
    }
  }
  ++glfw_users;
}

void release_glfw() {
  std::lock_guard lock(glfw_mutex);
  if (--glfw_users == 0) glfwTerminate();
}

}  // namespace detail

Window::Window(const WindowDesc& desc) {
  detail::acquire_glfw();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, desc.resizable ? GLFW_TRUE : GLFW_FALSE);
  window_ =
      glfwCreateWindow(int(desc.width), int(desc.height), desc.title.c_str(), nullptr, nullptr);
  if (!window_) {
    detail::release_glfw();
    throw VulkanUnavailableError("GLFW could not create a window");
  }
}

Window::~Window() {
  glfwDestroyWindow(window_);
  detail::release_glfw();
}

bool Window::should_close() const {
  return glfwWindowShouldClose(window_);
}
void Window::poll_events() {
  glfwPollEvents();
}
void Window::wait_events(double timeout_seconds) {
  glfwWaitEventsTimeout(timeout_seconds);
}

glm::uvec2 Window::framebuffer_size() const {
  // On X11 an iconified window keeps its size; report (0, 0) as other platforms do, so that every
  // platform skips frames while minimised.
  if (glfwGetWindowAttrib(window_, GLFW_ICONIFIED)) return {0, 0};
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return {std::uint32_t(width > 0 ? width : 0), std::uint32_t(height > 0 ? height : 0)};
}

void Window::set_size(std::uint32_t width, std::uint32_t height) {
  glfwSetWindowSize(window_, int(width), int(height));
}
void Window::iconify() {
  glfwIconifyWindow(window_);
}
void Window::restore() {
  glfwRestoreWindow(window_);
}

}  // namespace skitter::render
