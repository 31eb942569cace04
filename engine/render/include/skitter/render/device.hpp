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

struct DeviceDesc {
  // Enable VK_LAYER_KHRONOS_validation and a debug_utils messenger counting messages by severity.
  bool validation = false;
  // Enable the surface and swapchain extensions so a WindowTarget can be made (initialises GLFW).
  bool window_support = false;
  // Upload meshes through a staging buffer even when device memory is host visible (lavapipe's
  // only memory type is), so the staging path a discrete GPU takes gets exercised too.
  bool force_staging_uploads = false;
  // Build texture mip chains on the CPU (box filter) instead of with linear blits, as is done
  // anyway where the format cannot be blitted linearly; lets tests cover that path on lavapipe.
  bool force_cpu_mip_generation = false;
  // When not empty, only devices whose name contains this string are considered.
  std::string device_name_filter{};
  // On a CPU device (lavapipe) with glibc: raise malloc's trim and mmap thresholds for the whole
  // process. The driver mallocs and frees tens of MB of vertex data every frame; with glibc's
  // defaults those pages go back to the OS and are faulted in again each frame, which made 8
  // skinned meshes 4x slower here. The cost: freed memory stays in the process.
  bool tune_malloc_for_cpu_device = true;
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

  struct Impl;  // defined in src/device_impl.hpp
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace skitter::render
