#pragma once
// The Device's Vulkan objects, shared by the other renderer sources.

#include <vulkan/vulkan.h>

#include <memory>

#include "impl_access.hpp"  // every source that uses an Impl reaches it through detail::impl
#include "skitter/render/device.hpp"
#include "test_hooks.hpp"

namespace skitter::render {

struct Device::Impl {
  DeviceDesc desc;
  detail::DeviceTestOptions test_options;  // set by tests after construction (test_hooks.hpp)
  DeviceInfo info;
  ValidationCounter own_counter;
  ValidationCounter* counter = &own_counter;
  bool glfw_acquired = false;

  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  VkDevice device = VK_NULL_HANDLE;
  std::uint32_t queue_family = 0;
  VkQueue queue = VK_NULL_HANDLE;
  VkCommandPool upload_pool = VK_NULL_HANDLE;  // for one-off submissions (uploads, readback)
  VkFence upload_fence = VK_NULL_HANDLE;

  PFN_vkCmdBeginRenderingKHR cmd_begin_rendering = nullptr;
  PFN_vkCmdEndRenderingKHR cmd_end_rendering = nullptr;

  // Memory type with all `required` flags among `type_bits`; throws VulkanError when none.
  std::uint32_t find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags required) const;
  VkCommandBuffer upload_cmd = VK_NULL_HANDLE;  // reused: one-off work is submitted and waited on

  // Records `record` into the one-off command buffer, submits it and waits for it. A template so
  // that a capturing lambda costs no heap allocation (readback runs every frame in tools).
  template <class Record>
  void submit_and_wait(Record&& record) {
    VkCommandBuffer cmd = begin_one_off();
    record(cmd);
    end_one_off_and_wait(cmd);
  }
  VkCommandBuffer begin_one_off();
  void end_one_off_and_wait(VkCommandBuffer cmd);

  ~Impl();
};

}  // namespace skitter::render
