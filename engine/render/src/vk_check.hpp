#pragma once
// Checking VkResults: a failed call becomes a VulkanError naming the call and the result.

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "skitter/render/error.hpp"

namespace skitter::render::detail {

const char* result_name(VkResult result);

[[noreturn]] void throw_vulkan_error(const char* call, VkResult result);

inline void check(VkResult result, const char* call) {
  if (result != VK_SUCCESS) throw_vulkan_error(call, result);
}

// A vkEnumerate* / vkGet*Properties list: `list(&count, nullptr)` for the count, then
// `list(&count, items)` for the items, every result checked (VulkanError naming `call`).
// VK_INCOMPLETE (the list grew between the two calls) asks again, a few times at most.
template <class T, class List>
std::vector<T> enumerate(const char* call, List&& list) {
  constexpr int kTries = 4;
  std::vector<T> items;
  for (int attempt = 0; attempt < kTries; ++attempt) {
    std::uint32_t count = 0;
    check(list(&count, static_cast<T*>(nullptr)), call);
    items.resize(count);
    const VkResult result = list(&count, items.data());
    if (result == VK_INCOMPLETE) continue;
    check(result, call);
    items.resize(count);
    return items;
  }
  throw_vulkan_error(call, VK_INCOMPLETE);
}

}  // namespace skitter::render::detail

#define SKITTER_VK_CHECK(call) ::skitter::render::detail::check((call), #call)
