#pragma once
// What Renderer::draw needs from an ImGuiLayer: recording ImGui's draw data into its command
// buffer, after the scene's rendering and before the colour image's final transition.

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "device_impl.hpp"
#include "frame_target_impl.hpp"
#include "skitter/render/imgui_layer.hpp"

struct ImGuiContext;

namespace skitter::render {

struct ImGuiLayer::Impl {
  Device::Impl& d;
  VkFormat color_format = VK_FORMAT_UNDEFINED;
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
  ImGuiContext* context = nullptr;
  bool vulkan_backend = false;
  bool glfw_backend = false;

  // One framebuffer per target image view met so far. Cleared when the target's swapchain
  // generation changes: the views may then be gone and their handles reused.
  struct CachedFramebuffer {
    VkImageView view = VK_NULL_HANDLE;
    VkExtent2D extent{};
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
  };
  std::vector<CachedFramebuffer> framebuffers;
  std::uint32_t target_generation = 0;

  explicit Impl(Device::Impl& device) : d(device) {}
  ~Impl();

  // Records ImGui::GetDrawData() (when ImGui::Render() was called this frame) into `cmd`, whose
  // colour image is in COLOR_ATTACHMENT_OPTIMAL and stays there. The scene's rendering must have
  // ended; Renderer::draw has checked that the target's colour format is the layer's.
  void record(VkCommandBuffer cmd, const detail::AcquiredImage& image,
              const detail::TargetImpl& target);

 private:
  VkFramebuffer framebuffer_for(const detail::AcquiredImage& image);
  void destroy_framebuffers();
};

// The Device a Renderer draws with (renderer.cpp).
Device::Impl& device_of(Renderer& renderer);

}  // namespace skitter::render
