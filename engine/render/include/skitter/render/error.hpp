#pragma once
// The renderer's errors: render::Error, its one type, for invalid input (a camera, mesh, material,
// scene or image that cannot be used) and, derived from it, one type for "there is no Vulkan here
// to use" and one for a failed call.

#include "skitter/core/error.hpp"

namespace skitter::render {

// Invalid input to a render call, or an image file that cannot be read or written.
class Error : public core::Error {
 public:
  using core::Error::Error;
};

// No Vulkan driver, no device that meets the requirements, or a missing layer/extension that was
// asked for. The message says what was looked for and what was found.
class VulkanUnavailableError : public Error {
 public:
  using Error::Error;
};

// A Vulkan call failed at run time (out of memory, device lost, ...). The message names the call
// and the VkResult.
class VulkanError : public Error {
 public:
  using Error::Error;
};

}  // namespace skitter::render
