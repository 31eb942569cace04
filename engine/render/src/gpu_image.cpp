#include "gpu_image.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "gpu_buffer.hpp"
#include "vk_check.hpp"

namespace skitter::render::detail {

GpuImage GpuImage::create(Device::Impl& d, VkFormat format, VkExtent2D extent,
                          VkImageUsageFlags usage, VkImageAspectFlags aspect,
                          std::uint32_t mip_levels) {
  GpuImage img;
  img.format = format;
  img.extent = extent;
  img.mip_levels = mip_levels;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = mip_levels;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  SKITTER_VK_CHECK(vkCreateImage(d.device, &info, nullptr, &img.image));
  try {
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(d.device, img.image, &requirements);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = requirements.size;
    alloc.memoryTypeIndex =
        d.find_memory_type(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    SKITTER_VK_CHECK(vkAllocateMemory(d.device, &alloc, nullptr, &img.memory));
    SKITTER_VK_CHECK(vkBindImageMemory(d.device, img.image, img.memory, 0));
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = img.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, mip_levels, 0, 1};
    SKITTER_VK_CHECK(vkCreateImageView(d.device, &view, nullptr, &img.view));
  } catch (...) {
    img.destroy(d.device);
    throw;
  }
  return img;
}

void GpuImage::destroy(VkDevice device) {
  if (view) vkDestroyImageView(device, view, nullptr);
  if (image) vkDestroyImage(device, image, nullptr);
  if (memory) vkFreeMemory(device, memory, nullptr);
  *this = {};
}

std::uint32_t mip_level_count(std::uint32_t width, std::uint32_t height) {
  std::uint32_t levels = 1;
  for (std::uint32_t size = std::max(width, height); size > 1; size /= 2) ++levels;
  return levels;
}

void transition(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                VkImageLayout to, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                VkPipelineStageFlags dst_stage, VkAccessFlags dst_access, std::uint32_t base_mip,
                std::uint32_t mip_count) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = src_access;
  barrier.dstAccessMask = dst_access;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, base_mip, mip_count, 0, 1};
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

namespace {

// Level n+1 from level n: each texel the mean of (up to) 2x2 texels, rounded.
std::vector<std::uint8_t> box_filter(const std::vector<std::uint8_t>& src, std::uint32_t w,
                                     std::uint32_t h) {
  const std::uint32_t nw = std::max(1u, w / 2), nh = std::max(1u, h / 2);
  std::vector<std::uint8_t> dst(std::size_t(nw) * nh * 4);
  for (std::uint32_t y = 0; y < nh; ++y) {
    for (std::uint32_t x = 0; x < nw; ++x) {
      for (int c = 0; c < 4; ++c) {
        unsigned sum = 0, n = 0;
        for (std::uint32_t dy = 0; dy < 2; ++dy) {
          for (std::uint32_t dx = 0; dx < 2; ++dx) {
            const std::uint32_t sx = std::min(w - 1, 2 * x + dx), sy = std::min(h - 1, 2 * y + dy);
            sum += src[(std::size_t(sy) * w + sx) * 4 + c];
            ++n;
          }
        }
        dst[(std::size_t(y) * nw + x) * 4 + c] = std::uint8_t((sum + n / 2) / n);
      }
    }
  }
  return dst;
}

}  // namespace

GpuImage create_texture(Device::Impl& d, const TextureData& texture) {
  const VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  const std::uint32_t levels = mip_level_count(texture.width, texture.height);
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(d.physical, format, &props);
  const VkFormatFeatureFlags blit_needs = VK_FORMAT_FEATURE_BLIT_SRC_BIT |
                                          VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                          VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  const bool gpu_mips =
      (props.optimalTilingFeatures & blit_needs) == blit_needs && !d.test_options.force_cpu_mip_generation;

  // Staging data: the base level only (GPU mips) or every level (CPU mips), packed one after
  // another.
  std::vector<std::uint8_t> staging_bytes = texture.rgba;
  std::vector<VkBufferImageCopy> regions;
  VkBufferImageCopy base{};
  base.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  base.imageExtent = {texture.width, texture.height, 1};
  regions.push_back(base);
  if (!gpu_mips) {
    std::vector<std::uint8_t> level = texture.rgba;
    std::uint32_t w = texture.width, h = texture.height;
    for (std::uint32_t mip = 1; mip < levels; ++mip) {
      level = box_filter(level, w, h);
      w = std::max(1u, w / 2);
      h = std::max(1u, h / 2);
      VkBufferImageCopy region{};
      region.bufferOffset = staging_bytes.size();
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, 1};
      region.imageExtent = {w, h, 1};
      regions.push_back(region);
      staging_bytes.insert(staging_bytes.end(), level.begin(), level.end());
    }
  }

  GpuImage img = GpuImage::create(d, format, {texture.width, texture.height},
                                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT, levels);
  GpuBuffer staging =
      GpuBuffer::create(d, staging_bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::memcpy(staging.mapped, staging_bytes.data(), staging_bytes.size());
  try {
    d.submit_and_wait([&](VkCommandBuffer cmd) {
      const VkImageAspectFlags color = VK_IMAGE_ASPECT_COLOR_BIT;
      transition(cmd, img.image, color, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                 VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
      vkCmdCopyBufferToImage(cmd, staging.buffer, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                             std::uint32_t(regions.size()), regions.data());
      if (gpu_mips) {
        std::int32_t w = std::int32_t(texture.width), h = std::int32_t(texture.height);
        for (std::uint32_t mip = 1; mip < levels; ++mip) {
          // Level mip-1 becomes a blit source, level mip is still TRANSFER_DST.
          transition(cmd, img.image, color, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                     VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                     VK_ACCESS_TRANSFER_READ_BIT, mip - 1, 1);
          const std::int32_t nw = std::max(1, w / 2), nh = std::max(1, h / 2);
          VkImageBlit blit{};
          blit.srcSubresource = {color, mip - 1, 0, 1};
          blit.srcOffsets[1] = {w, h, 1};
          blit.dstSubresource = {color, mip, 0, 1};
          blit.dstOffsets[1] = {nw, nh, 1};
          vkCmdBlitImage(cmd, img.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, img.image,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
          w = nw;
          h = nh;
        }
        // Levels 0..n-2 are TRANSFER_SRC, the last one TRANSFER_DST.
        if (levels > 1) {
          transition(cmd, img.image, color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                     VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_SHADER_READ_BIT, 0, levels - 1);
        }
        transition(cmd, img.image, color, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_SHADER_READ_BIT, levels - 1, 1);
      } else {
        transition(cmd, img.image, color, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_SHADER_READ_BIT);
      }
    });
  } catch (...) {
    staging.destroy(d.device);
    img.destroy(d.device);
    throw;
  }
  staging.destroy(d.device);
  return img;
}

VkFormat pick_depth_format(const Device::Impl& d) {
  for (VkFormat format : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D16_UNORM}) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(d.physical, format, &props);
    if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return format;
  }
  throw VulkanError("no depth attachment format (D32_SFLOAT, D24_UNORM_S8_UINT, D16_UNORM)");
}

}  // namespace skitter::render::detail
