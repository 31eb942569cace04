#pragma once
// The renderer's errors: one type for "there is no Vulkan here to use", one for a failed call.

#include <stdexcept>
#include <string>

namespace skitter::render {

// No Vulkan driver, no device that meets the requirements, or a missing layer/extension that was
// asked for. The message says what was looked for and what was found.
class VulkanUnavailableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A Vulkan call failed at run time (out of memory, device lost, ...). The message names the call
// and the VkResult.
class VulkanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace skitter::render
