#pragma once
// GLFW is initialised once per process while a Device with window support or a Window lives.

namespace skitter::render::detail {

// Throws VulkanUnavailableError when GLFW cannot start or has no Vulkan loader.
void acquire_glfw();
void release_glfw();

}  // namespace skitter::render::detail
