#include "gpu_buffer.hpp"

#include <cstring>

#include "vk_check.hpp"

namespace skitter::render::detail {

GpuBuffer GpuBuffer::create(Device::Impl& d, VkDeviceSize size, VkBufferUsageFlags usage,
                            bool host_visible) {
  GpuBuffer b;
  b.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  SKITTER_VK_CHECK(vkCreateBuffer(d.device, &info, nullptr, &b.buffer));
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(d.device, b.buffer, &requirements);
  const VkMemoryPropertyFlags wanted =
      host_visible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                   : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = requirements.size;
  try {
    alloc.memoryTypeIndex = d.find_memory_type(requirements.memoryTypeBits, wanted);
    SKITTER_VK_CHECK(vkAllocateMemory(d.device, &alloc, nullptr, &b.memory));
  } catch (...) {
    vkDestroyBuffer(d.device, b.buffer, nullptr);
    throw;
  }
  SKITTER_VK_CHECK(vkBindBufferMemory(d.device, b.buffer, b.memory, 0));
  const VkMemoryPropertyFlags flags = d.memory.memoryTypes[alloc.memoryTypeIndex].propertyFlags;
  const VkMemoryPropertyFlags mappable =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  if ((flags & mappable) == mappable) {
    SKITTER_VK_CHECK(vkMapMemory(d.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  }
  return b;
}

void GpuBuffer::destroy(VkDevice device) {
  if (buffer) vkDestroyBuffer(device, buffer, nullptr);
  if (memory) vkFreeMemory(device, memory, nullptr);  // unmaps implicitly
  *this = {};
}

GpuBuffer create_buffer_with_data(Device::Impl& d, const void* bytes, VkDeviceSize size,
                                  VkBufferUsageFlags usage) {
  GpuBuffer target = GpuBuffer::create(d, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  if (target.mapped && !d.test_options.force_staging_uploads) {
    std::memcpy(target.mapped, bytes, size);
    return target;
  }
  GpuBuffer staging = GpuBuffer::create(d, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::memcpy(staging.mapped, bytes, size);
  try {
    d.submit_and_wait([&](VkCommandBuffer cmd) {
      VkBufferCopy region{0, 0, size};
      vkCmdCopyBuffer(cmd, staging.buffer, target.buffer, 1, &region);
      // Make the copy visible to whatever later submissions read the buffer.
      VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
      barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      barrier.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT;
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                           0, 1, &barrier, 0, nullptr, 0, nullptr);
    });
  } catch (...) {
    staging.destroy(d.device);
    target.destroy(d.device);
    throw;
  }
  staging.destroy(d.device);
  return target;
}

}  // namespace skitter::render::detail
