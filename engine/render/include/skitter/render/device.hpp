#pragma once
// The Vulkan instance, physical and logical device, graphics queue and debug messenger.
//
// Picks a discrete GPU when there is one, else an integrated, virtual or CPU device (lavapipe).
// Requires Vulkan 1.2+ with dynamic rendering (core in 1.3, VK_KHR_dynamic_rendering on 1.2).

#include <cstdint>
#include <memory>
#include <string>

#include "skitter/render/validation_counter.hpp"

namespace skitter::render {

namespace detail {
struct Access;  // src/impl_access.hpp: how the renderer's sources reach the implementation
}

struct DeviceDesc {
  // Enable VK_LAYER_KHRONOS_validation and a debug_utils messenger counting messages by severity.
  bool validation = false;
  // Enable the surface and swapchain extensions so a WindowTarget can be made (initialises GLFW).
  bool window_support = false;
  // When not empty, only devices whose name contains this string are considered.
  std::string device_name_filter{};
  // Opt-in, for a program that owns its process (the game does; a library should not): on a CPU
  // device (lavapipe) with glibc, raise malloc's mmap threshold to 32 MB and its trim threshold to
  // 256 MB with mallopt, which changes them for the whole process. Why it exists: the driver
  // mallocs and frees tens of MB of vertex data every frame; with glibc's defaults those pages go
  // back to the OS and are faulted in again each frame, which made 8 skinned meshes 4x slower here
  // (BENCHMARKS.md). The cost: freed memory stays in the process. Off: malloc is left alone.
  bool tune_malloc_for_cpu_device = false;
  // Where validation messages are counted. Must outlive the Device so that messages sent while it
  // shuts down (leak reports) are seen. Null: the Device keeps its own counter.
  ValidationCounter* validation_counter = nullptr;
};

struct DeviceInfo {
  std::string name;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string type;  // "discrete", "integrated", "virtual", "cpu" or "other"
  std::string
      driver_slug;  // first word of the name, lower case, for per-driver goldens: "llvmpipe"
  std::uint32_t api_version = 0;
};

class Device {
 public:
  // Throws VulkanUnavailableError when there is no driver, no suitable device, or validation was
  // asked for and the layer is not installed; VulkanError when a Vulkan call fails.
  explicit Device(const DeviceDesc& desc = {});
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  const DeviceInfo& info() const;
  const ValidationCounter& validation() const;
  void wait_idle();

  struct Impl;  // opaque; defined in src/device_impl.hpp

 private:
  friend struct detail::Access;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skitter::render
