#pragma once
// A VkImage with its own memory and one view; the texture upload with its mip chain.

#include <vulkan/vulkan.h>

#include <cstdint>

#include "device_impl.hpp"
#include "skitter/render/mesh_data.hpp"

namespace skitter::render::detail {

struct GpuImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  std::uint32_t mip_levels = 1;

  static GpuImage create(Device::Impl& device, VkFormat format, VkExtent2D extent,
                         VkImageUsageFlags usage, VkImageAspectFlags aspect,
                         std::uint32_t mip_levels = 1);
  void destroy(VkDevice device);
};

// floor(log2(max(width, height))) + 1
std::uint32_t mip_level_count(std::uint32_t width, std::uint32_t height);

// An RGBA8 UNORM texture with a full mip chain, left in SHADER_READ_ONLY_OPTIMAL. The chain is
// blitted on the GPU (linear filter) when the format supports linear blits, else box-filtered on
// the CPU and uploaded level by level.
GpuImage create_texture(Device::Impl& device, const TextureData& texture);

// The first depth format usable as an optimal-tiling depth attachment.
VkFormat pick_depth_format(const Device::Impl& device);

// A full-image layout transition with the given stages and accesses.
void transition(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                VkImageLayout to, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                VkPipelineStageFlags dst_stage, VkAccessFlags dst_access,
                std::uint32_t base_mip = 0, std::uint32_t mip_count = VK_REMAINING_MIP_LEVELS);

}  // namespace skitter::render::detail
