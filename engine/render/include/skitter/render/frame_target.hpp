#pragma once
// The seam between the engine and where a frame goes: Renderer::draw takes a FrameTarget and never
// knows whether it is an offscreen image (CI, tools) or a window's swapchain (the game).

#include <cstdint>
#include <memory>

#include <glm/vec2.hpp>

#include "skitter/render/error.hpp"
#include "skitter/render/image.hpp"

namespace skitter::render {

class Device;
class Window;
namespace detail {
class TargetImpl;  // src/frame_target_impl.hpp
struct Access;     // src/impl_access.hpp
}  // namespace detail

class FrameTarget {
 public:
  virtual ~FrameTarget();
  FrameTarget(const FrameTarget&) = delete;
  FrameTarget& operator=(const FrameTarget&) = delete;

  // Current size in pixels; (0, 0) for a minimised window.
  glm::uvec2 extent() const;

 protected:
  explicit FrameTarget(std::unique_ptr<detail::TargetImpl> impl);
  std::unique_ptr<detail::TargetImpl> impl_;

 private:
  friend struct detail::Access;
};

// A colour (RGBA8 UNORM) and depth image that frames are drawn into and read back from.
class OffscreenTarget final : public FrameTarget {
 public:
  static constexpr std::uint32_t kMaxSize = 8192;
  // Throws render::Error for a zero size or one above kMaxSize.
  OffscreenTarget(Device& device, std::uint32_t width, std::uint32_t height);

  // The pixels of the last frame drawn (waits for it). Before any frame: undefined content.
  RgbaImage read_pixels();
  // Same, into an image whose pixel storage is reused (no allocation once it has the right size).
  void read_pixels(RgbaImage& out);
};

// A swapchain on a Window. It is recreated when the window is resized or the surface reports out
// of date / suboptimal; frames are skipped while the window is minimised (zero size).
// The Device must have been made with window_support.
class WindowTarget final : public FrameTarget {
 public:
  WindowTarget(Device& device, Window& window);
  // How many times the swapchain has been (re)built, for tests.
  std::uint32_t swapchain_generation() const;
};

}  // namespace skitter::render
