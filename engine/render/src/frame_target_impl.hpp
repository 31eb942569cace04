#pragma once
// What Renderer needs from a frame target; the two implementations are the offscreen image and the
// window swapchain (frame_target.cpp).

#include <vulkan/vulkan.h>

#include <cstdint>

#include <glm/vec2.hpp>

namespace skitter::render::detail {

struct AcquiredImage {
  VkImage color = VK_NULL_HANDLE;
  VkImageView color_view = VK_NULL_HANDLE;
  VkImage depth = VK_NULL_HANDLE;
  VkImageView depth_view = VK_NULL_HANDLE;
  VkImageAspectFlags depth_aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  VkExtent2D extent{};
  std::uint32_t image_index = 0;
  VkSemaphore wait_semaphore = VK_NULL_HANDLE;    // signalled when the image may be drawn into
  VkSemaphore signal_semaphore = VK_NULL_HANDLE;  // to signal when drawing is done (present)
};

class TargetImpl {
 public:
  virtual ~TargetImpl() = default;
  virtual VkFormat color_format() const = 0;
  virtual VkFormat depth_format() const = 0;
  virtual glm::uvec2 extent() const = 0;
  // Where the colour image goes after drawing, and what reads it next.
  virtual VkImageLayout final_layout() const = 0;
  virtual VkPipelineStageFlags final_stage() const = 0;
  virtual VkAccessFlags final_access() const = 0;
  // The image for the next frame, `frame_slot` being the renderer's frame in flight. False: there
  // is nothing to draw into now (minimised window); skip the frame.
  virtual bool acquire(std::uint32_t frame_slot, AcquiredImage& out) = 0;
  // After the frame's commands are submitted.
  virtual void present(const AcquiredImage& image) = 0;
  // Changes whenever the target's images are rebuilt (a window's swapchain); 0 for fixed ones.
  virtual std::uint32_t generation() const { return 0; }
};

}  // namespace skitter::render::detail
