#include "skitter/render/frame_target.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "device_impl.hpp"
#include "frame_target_impl.hpp"
#include "gpu_buffer.hpp"
#include "gpu_image.hpp"
#include "skitter/render/device.hpp"
#include "skitter/render/error.hpp"
#include "skitter/render/window.hpp"
#include "vk_check.hpp"

namespace skitter::render {
namespace {

VkImageAspectFlags depth_aspect_of(VkFormat format) {
  return format == VK_FORMAT_D24_UNORM_S8_UINT
             ? VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT)
             : VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT);
}

class OffscreenImpl final : public detail::TargetImpl {
 public:
  OffscreenImpl(Device::Impl& device, std::uint32_t width, std::uint32_t height) : d_(device) {
    const VkExtent2D extent{width, height};
    depth_format_ = detail::pick_depth_format(d_);
    color_ = detail::GpuImage::create(
        d_, VK_FORMAT_R8G8B8A8_UNORM, extent,
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
        VK_IMAGE_ASPECT_COLOR_BIT);
    try {
      depth_ = detail::GpuImage::create(d_, depth_format_, extent,
                                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                        VK_IMAGE_ASPECT_DEPTH_BIT);
      readback_ = detail::GpuBuffer::create(d_, VkDeviceSize(width) * height * 4,
                                            VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    } catch (...) {
      depth_.destroy(d_.device);
      color_.destroy(d_.device);
      throw;
    }
  }
  ~OffscreenImpl() override {
    vkDeviceWaitIdle(d_.device);
    readback_.destroy(d_.device);
    depth_.destroy(d_.device);
    color_.destroy(d_.device);
  }

  VkFormat color_format() const override { return color_.format; }
  VkFormat depth_format() const override { return depth_format_; }
  glm::uvec2 extent() const override { return {color_.extent.width, color_.extent.height}; }
  VkImageLayout final_layout() const override { return VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL; }
  VkPipelineStageFlags final_stage() const override { return VK_PIPELINE_STAGE_TRANSFER_BIT; }
  VkAccessFlags final_access() const override { return VK_ACCESS_TRANSFER_READ_BIT; }

  bool acquire(std::uint32_t, detail::AcquiredImage& out) override {
    out = {};
    out.color = color_.image;
    out.color_view = color_.view;
    out.depth = depth_.image;
    out.depth_view = depth_.view;
    out.depth_aspect = depth_aspect_of(depth_format_);
    out.extent = color_.extent;
    drawn_ = true;
    return true;
  }
  void present(const detail::AcquiredImage&) override {}

  void read(RgbaImage& out) {
    const glm::uvec2 size = extent();
    if (!drawn_) {
      throw std::logic_error(
          "OffscreenTarget::read_pixels: no frame has been drawn into the target");
    }
    // The frame's commands left the image in TRANSFER_SRC_OPTIMAL with a barrier to the transfer
    // stage; this copy is submitted after them on the same queue.
    d_.submit_and_wait([&](VkCommandBuffer cmd) {
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageExtent = {size.x, size.y, 1};
      vkCmdCopyImageToBuffer(cmd, color_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                             readback_.buffer, 1, &region);
      VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
      barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                           &barrier, 0, nullptr, 0, nullptr);
    });
    out.width = size.x;
    out.height = size.y;
    out.pixels.resize(std::size_t(size.x) * size.y * 4);
    std::memcpy(out.pixels.data(), readback_.mapped, out.pixels.size());
  }

 private:
  Device::Impl& d_;
  VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
  detail::GpuImage color_;
  detail::GpuImage depth_;
  detail::GpuBuffer readback_;
  bool drawn_ = false;
};

class WindowImpl final : public detail::TargetImpl {
 public:
  static constexpr std::uint32_t kSlots = 2;  // Renderer::kFramesInFlight

  WindowImpl(Device::Impl& device, Window& window) : d_(device), window_(window) {
    if (!d_.desc.window_support) {
      throw Error("WindowTarget: the Device was made without window_support");
    }
    SKITTER_VK_CHECK(glfwCreateWindowSurface(d_.instance, window.native(), nullptr, &surface_));
    VkBool32 supported = VK_FALSE;
    vkGetPhysicalDeviceSurfaceSupportKHR(d_.physical, d_.queue_family, surface_, &supported);
    if (!supported) {
      vkDestroySurfaceKHR(d_.instance, surface_, nullptr);
      throw VulkanUnavailableError("the device's graphics queue cannot present to this window");
    }
    depth_format_ = detail::pick_depth_format(d_);
    choose_format();
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (VkSemaphore& s : image_available_)
      SKITTER_VK_CHECK(vkCreateSemaphore(d_.device, &info, nullptr, &s));
    const glm::uvec2 size = window_.framebuffer_size();
    if (size.x > 0 && size.y > 0) build(size);
  }

  ~WindowImpl() override {
    vkDeviceWaitIdle(d_.device);
    destroy_swapchain_resources();
    if (swapchain_) vkDestroySwapchainKHR(d_.device, swapchain_, nullptr);
    for (VkSemaphore s : image_available_) {
      if (s) vkDestroySemaphore(d_.device, s, nullptr);
    }
    vkDestroySurfaceKHR(d_.instance, surface_, nullptr);
  }

  VkFormat color_format() const override { return format_.format; }
  VkFormat depth_format() const override { return depth_format_; }
  glm::uvec2 extent() const override { return window_.framebuffer_size(); }
  VkImageLayout final_layout() const override { return VK_IMAGE_LAYOUT_PRESENT_SRC_KHR; }
  VkPipelineStageFlags final_stage() const override { return VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT; }
  VkAccessFlags final_access() const override { return 0; }

  bool acquire(std::uint32_t frame_slot, detail::AcquiredImage& out) override {
    const glm::uvec2 size = window_.framebuffer_size();
    if (size.x == 0 || size.y == 0) return false;  // minimised
    if (!swapchain_ || needs_rebuild_ || size.x != extent_.width || size.y != extent_.height) {
      build(size);
      if (!swapchain_) return false;
    }
    VkSemaphore available = image_available_[frame_slot % kSlots];
    std::uint32_t index = 0;
    VkResult result =
        vkAcquireNextImageKHR(d_.device, swapchain_, UINT64_MAX, available, VK_NULL_HANDLE, &index);
    if (result == VK_ERROR_OUT_OF_DATE_KHR) {
      // Nothing was signalled; rebuild and try once more.
      build(size);
      if (!swapchain_) return false;
      result = vkAcquireNextImageKHR(d_.device, swapchain_, UINT64_MAX, available, VK_NULL_HANDLE,
                                     &index);
      if (result == VK_ERROR_OUT_OF_DATE_KHR) {
        needs_rebuild_ = true;
        return false;
      }
    }
    if (result == VK_SUBOPTIMAL_KHR) {
      needs_rebuild_ = true;  // the image is acquired and the semaphore signalled: draw it first
    } else {
      SKITTER_VK_CHECK(result);
    }
    out = {};
    out.color = images_[index];
    out.color_view = views_[index];
    out.depth = depth_.image;
    out.depth_view = depth_.view;
    out.depth_aspect = depth_aspect_of(depth_format_);
    out.extent = extent_;
    out.image_index = index;
    out.wait_semaphore = available;
    out.signal_semaphore = render_finished_[index];
    return true;
  }

  void present(const detail::AcquiredImage& image) override {
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &image.signal_semaphore;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &image.image_index;
    const VkResult result = vkQueuePresentKHR(d_.queue, &info);
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) {
      needs_rebuild_ = true;
    } else {
      SKITTER_VK_CHECK(result);
    }
  }

  std::uint32_t generation() const override { return generation_; }

 private:
  void choose_format() {
    const auto formats = detail::enumerate<VkSurfaceFormatKHR>(
        "vkGetPhysicalDeviceSurfaceFormatsKHR", [&](std::uint32_t* count, VkSurfaceFormatKHR* out) {
          return vkGetPhysicalDeviceSurfaceFormatsKHR(d_.physical, surface_, count, out);
        });
    if (formats.empty()) throw VulkanUnavailableError("the window surface offers no formats");
    // UNORM like the offscreen target, so a window shows the same values a golden image holds.
    format_ = formats[0];
    for (const VkSurfaceFormatKHR& f : formats) {
      if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
          f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
        format_ = f;
        break;
      }
    }
  }

  void destroy_swapchain_resources() {
    for (VkImageView v : views_) vkDestroyImageView(d_.device, v, nullptr);
    for (VkSemaphore s : render_finished_) vkDestroySemaphore(d_.device, s, nullptr);
    views_.clear();
    render_finished_.clear();
    images_.clear();
    depth_.destroy(d_.device);
  }

  // (Re)creates the swapchain for the framebuffer size; leaves swapchain_ null when the surface
  // currently has zero extent.
  void build(glm::uvec2 size) {
    vkDeviceWaitIdle(d_.device);
    VkSurfaceCapabilitiesKHR caps;
    SKITTER_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(d_.physical, surface_, &caps));
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == 0xFFFFFFFFu) {
      extent.width = std::clamp(size.x, caps.minImageExtent.width, caps.maxImageExtent.width);
      extent.height = std::clamp(size.y, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    destroy_swapchain_resources();
    if (extent.width == 0 || extent.height == 0) {
      if (swapchain_) vkDestroySwapchainKHR(d_.device, swapchain_, nullptr);
      swapchain_ = VK_NULL_HANDLE;
      return;
    }
    std::uint32_t image_count = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) image_count = std::min(image_count, caps.maxImageCount);
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = image_count;
    info.imageFormat = format_.format;
    info.imageColorSpace = format_.colorSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    if (!(caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)) {
      info.compositeAlpha = VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
    }
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    SKITTER_VK_CHECK(vkCreateSwapchainKHR(d_.device, &info, nullptr, &created));
    if (swapchain_) vkDestroySwapchainKHR(d_.device, swapchain_, nullptr);
    swapchain_ = created;
    extent_ = extent;
    needs_rebuild_ = false;
    ++generation_;

    images_ = detail::enumerate<VkImage>(
        "vkGetSwapchainImagesKHR", [&](std::uint32_t* count, VkImage* out) {
          return vkGetSwapchainImagesKHR(d_.device, swapchain_, count, out);
        });
    VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (VkImage image : images_) {
      VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
      view.image = image;
      view.viewType = VK_IMAGE_VIEW_TYPE_2D;
      view.format = format_.format;
      view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      VkImageView v = VK_NULL_HANDLE;
      SKITTER_VK_CHECK(vkCreateImageView(d_.device, &view, nullptr, &v));
      views_.push_back(v);
      VkSemaphore s = VK_NULL_HANDLE;
      SKITTER_VK_CHECK(vkCreateSemaphore(d_.device, &semaphore_info, nullptr, &s));
      render_finished_.push_back(s);
    }
    depth_ = detail::GpuImage::create(d_, depth_format_, extent,
                                      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                      VK_IMAGE_ASPECT_DEPTH_BIT);
  }

  Device::Impl& d_;
  Window& window_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSurfaceFormatKHR format_{};
  VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkSemaphore> render_finished_;  // one per swapchain image
  VkSemaphore image_available_[kSlots]{};     // one per frame in flight
  detail::GpuImage depth_;
  bool needs_rebuild_ = false;
  std::uint32_t generation_ = 0;
};

}  // namespace

FrameTarget::FrameTarget(std::unique_ptr<detail::TargetImpl> impl) : impl_(std::move(impl)) {}
FrameTarget::~FrameTarget() = default;
glm::uvec2 FrameTarget::extent() const {
  return impl_->extent();
}

namespace {
std::unique_ptr<detail::TargetImpl> make_offscreen(Device& device, std::uint32_t width,
                                                   std::uint32_t height) {
  if (width == 0 || height == 0 || width > OffscreenTarget::kMaxSize ||
      height > OffscreenTarget::kMaxSize) {
    throw Error("OffscreenTarget: size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1.." + std::to_string(OffscreenTarget::kMaxSize));
  }
  return std::make_unique<OffscreenImpl>(detail::impl(device), width, height);
}
}  // namespace

OffscreenTarget::OffscreenTarget(Device& device, std::uint32_t width, std::uint32_t height)
    : FrameTarget(make_offscreen(device, width, height)) {}

RgbaImage OffscreenTarget::read_pixels() {
  RgbaImage image;
  read_pixels(image);
  return image;
}

void OffscreenTarget::read_pixels(RgbaImage& out) {
  static_cast<OffscreenImpl&>(*impl_).read(out);
}

WindowTarget::WindowTarget(Device& device, Window& window)
    : FrameTarget(std::make_unique<WindowImpl>(detail::impl(device), window)) {}

std::uint32_t WindowTarget::swapchain_generation() const {
  return static_cast<const WindowImpl&>(*impl_).generation();
}

}  // namespace skitter::render
