#include "vk_check.hpp"

#include <string>

namespace skitter::render::detail {

const char* result_name(VkResult result) {
  switch (result) {
#define SKITTER_RESULT(name) \
  case name:                 \
    return #name;
    SKITTER_RESULT(VK_SUCCESS)
    SKITTER_RESULT(VK_NOT_READY)
    SKITTER_RESULT(VK_TIMEOUT)
    SKITTER_RESULT(VK_INCOMPLETE)
    SKITTER_RESULT(VK_SUBOPTIMAL_KHR)
    SKITTER_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    SKITTER_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    SKITTER_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    SKITTER_RESULT(VK_ERROR_DEVICE_LOST)
    SKITTER_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    SKITTER_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    SKITTER_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    SKITTER_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    SKITTER_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    SKITTER_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    SKITTER_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    SKITTER_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    SKITTER_RESULT(VK_ERROR_SURFACE_LOST_KHR)
    SKITTER_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    SKITTER_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
#undef SKITTER_RESULT
    default:
      return "VkResult(unknown)";
  }
}

void throw_vulkan_error(const char* call, VkResult result) {
  throw VulkanError(std::string(call) + " failed: " + result_name(result) + " (" +
                    std::to_string(int(result)) + ")");
}

}  // namespace skitter::render::detail
