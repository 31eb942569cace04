#pragma once
// A VkBuffer with its own memory allocation; host-mapped when its memory is host visible.

#include <vulkan/vulkan.h>

#include <cstddef>

#include "device_impl.hpp"

namespace skitter::render::detail {

struct GpuBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // non-null when host visible and coherent

  // `host_visible`: mapped for CPU writes every frame; else device local (maybe also mappable).
  static GpuBuffer create(Device::Impl& device, VkDeviceSize size, VkBufferUsageFlags usage,
                          bool host_visible);
  void destroy(VkDevice device);
};

// A device-local buffer holding `bytes`: written through the mapping when the memory is host
// visible (and staging is not forced), else through a staging buffer and a copy command.
GpuBuffer create_buffer_with_data(Device::Impl& device, const void* bytes, VkDeviceSize size,
                                  VkBufferUsageFlags usage);

}  // namespace skitter::render::detail
