#pragma once
// Checking VkResults: a failed call becomes a VulkanError naming the call and the result.

#include <vulkan/vulkan.h>

#include "skitter/render/error.hpp"

namespace skitter::render::detail {

const char* result_name(VkResult result);

[[noreturn]] void throw_vulkan_error(const char* call, VkResult result);

inline void check(VkResult result, const char* call) {
  if (result != VK_SUCCESS) throw_vulkan_error(call, result);
}

}  // namespace skitter::render::detail

#define SKITTER_VK_CHECK(call) ::skitter::render::detail::check((call), #call)
