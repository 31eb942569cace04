#include "skitter/render/device.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <malloc.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "device_impl.hpp"
#include "glfw_context.hpp"
#include "vk_check.hpp"

namespace skitter::render {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL debug_callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
  auto* counter = static_cast<ValidationCounter*>(user);
  MessageSeverity s = MessageSeverity::kVerbose;
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    s = MessageSeverity::kError;
  } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    s = MessageSeverity::kWarning;
  } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT) {
    s = MessageSeverity::kInfo;
  }
  const char* message = data && data->pMessage ? data->pMessage : "";
  counter->record(s, message);
  if (s == MessageSeverity::kError || s == MessageSeverity::kWarning) {
    std::fprintf(stderr, "vulkan %s: %s\n", s == MessageSeverity::kError ? "error" : "warning",
                 message);
  }
  return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info(ValidationCounter* counter) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_VERBOSE_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = debug_callback;
  info.pUserData = counter;
  return info;
}

const char* type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "cpu";
    default:
      return "other";
  }
}

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 1;
    default:
      return 0;
  }
}

bool has_extension(VkPhysicalDevice physical, const char* name) {
  const auto extensions = detail::enumerate<VkExtensionProperties>(
      "vkEnumerateDeviceExtensionProperties",
      [&](std::uint32_t* count, VkExtensionProperties* out) {
        return vkEnumerateDeviceExtensionProperties(physical, nullptr, count, out);
      });
  return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

struct Candidate {
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties{};
  std::uint32_t queue_family = 0;
  bool dynamic_rendering_is_core = false;
  std::string rejection;  // empty: usable
};

Candidate evaluate(VkPhysicalDevice physical, const DeviceDesc& desc) {
  Candidate c;
  c.physical = physical;
  vkGetPhysicalDeviceProperties(physical, &c.properties);
  const std::string name = c.properties.deviceName;
  if (!desc.device_name_filter.empty() && name.find(desc.device_name_filter) == std::string::npos) {
    c.rejection = "name does not contain \"" + desc.device_name_filter + "\"";
    return c;
  }
  if (c.properties.apiVersion < VK_API_VERSION_1_2) {
    c.rejection = "Vulkan " + std::to_string(VK_API_VERSION_MAJOR(c.properties.apiVersion)) + "." +
                  std::to_string(VK_API_VERSION_MINOR(c.properties.apiVersion)) + " < 1.2";
    return c;
  }
  c.dynamic_rendering_is_core = c.properties.apiVersion >= VK_API_VERSION_1_3;
  if (!c.dynamic_rendering_is_core &&
      !has_extension(physical, VK_KHR_DYNAMIC_RENDERING_EXTENSION_NAME)) {
    c.rejection = "no dynamic rendering";
    return c;
  }
  VkPhysicalDeviceDynamicRenderingFeatures dynamic{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &dynamic;
  vkGetPhysicalDeviceFeatures2(physical, &features);
  if (!dynamic.dynamicRendering) {
    c.rejection = "dynamicRendering feature off";
    return c;
  }
  if (desc.window_support && !has_extension(physical, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) {
    c.rejection = "no VK_KHR_swapchain";
    return c;
  }
  std::uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &family_count, families.data());
  for (std::uint32_t i = 0; i < family_count; ++i) {
    const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    if ((families[i].queueFlags & needed) != needed) continue;
    c.queue_family = i;
    return c;
  }
  c.rejection = "no graphics+compute queue";
  return c;
}

const char* const kLookedFor =
    "looked for a Vulkan 1.2+ device with dynamic rendering and a graphics+compute queue";

// Throws VulkanUnavailableError when the Khronos validation layer is not installed.
void require_validation_layer() {
  const auto available = detail::enumerate<VkLayerProperties>(
      "vkEnumerateInstanceLayerProperties", [](std::uint32_t* count, VkLayerProperties* out) {
        return vkEnumerateInstanceLayerProperties(count, out);
      });
  const bool found = std::any_of(
      available.begin(), available.end(),
      [](const VkLayerProperties& l) { return std::strcmp(l.layerName, kValidationLayer) == 0; });
  if (!found) {
    throw VulkanUnavailableError(std::string("validation was requested but the layer ") +
                                 kValidationLayer +
                                 " is not installed (Debian: vulkan-validationlayers)");
  }
}

// The instance, with GLFW's surface extensions for window support and, for validation, the
// Khronos layer and debug utils. Throws VulkanUnavailableError when there is no driver or layer.
void create_instance(Device::Impl& d) {
  const DeviceDesc& desc = d.desc;
  std::vector<const char*> extensions;
  if (desc.window_support) {
    detail::acquire_glfw();
    d.glfw_acquired = true;
    std::uint32_t count = 0;
    const char** glfw_extensions = glfwGetRequiredInstanceExtensions(&count);
    if (!glfw_extensions) {
      throw VulkanUnavailableError(
          "no Vulkan window support: GLFW found no surface extensions for this display");
    }
    extensions.assign(glfw_extensions, glfw_extensions + count);
  }
  std::vector<const char*> layers;
  if (desc.validation) {
    require_validation_layer();
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "skitter";
  app.pEngineName = "skitter";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pApplicationInfo = &app;
  instance_info.enabledLayerCount = std::uint32_t(layers.size());
  instance_info.ppEnabledLayerNames = layers.data();
  instance_info.enabledExtensionCount = std::uint32_t(extensions.size());
  instance_info.ppEnabledExtensionNames = extensions.data();
  // Chained so that vkCreateInstance and vkDestroyInstance themselves are validated too.
  VkDebugUtilsMessengerCreateInfoEXT debug_info = messenger_info(d.counter);
  if (desc.validation) instance_info.pNext = &debug_info;

  const VkResult created = vkCreateInstance(&instance_info, nullptr, &d.instance);
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER || created == VK_ERROR_INITIALIZATION_FAILED) {
    d.instance = VK_NULL_HANDLE;
    throw VulkanUnavailableError(
        std::string("no Vulkan driver: vkCreateInstance returned ") + detail::result_name(created) +
        "; " + kLookedFor +
        " (is a driver installed, e.g. mesa-vulkan-drivers? VK_DRIVER_FILES selects one)");
  }
  SKITTER_VK_CHECK(created);
}

// The debug utils messenger that counts validation messages (only with validation).
void create_messenger(Device::Impl& d) {
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(d.instance, "vkCreateDebugUtilsMessengerEXT"));
  if (!create) throw VulkanUnavailableError("VK_EXT_debug_utils is not available");
  const VkDebugUtilsMessengerCreateInfoEXT info = messenger_info(d.counter);
  SKITTER_VK_CHECK(create(d.instance, &info, nullptr, &d.messenger));
}

// The best usable physical device: discrete before integrated, virtual and CPU. Throws
// VulkanUnavailableError naming every device found and why each was refused.
Candidate choose_physical_device(const Device::Impl& d) {
  const DeviceDesc& desc = d.desc;
  const auto physicals = detail::enumerate<VkPhysicalDevice>(
      "vkEnumeratePhysicalDevices", [&](std::uint32_t* count, VkPhysicalDevice* out) {
        return vkEnumeratePhysicalDevices(d.instance, count, out);
      });
  Candidate best;
  std::string found;
  for (VkPhysicalDevice physical : physicals) {
    Candidate c = evaluate(physical, desc);
    if (desc.window_support && c.rejection.empty() &&
        !glfwGetPhysicalDevicePresentationSupport(d.instance, physical, c.queue_family)) {
      c.rejection = "cannot present to this display";
    }
    found += std::string(found.empty() ? "" : "; ") + c.properties.deviceName + " (" +
             type_name(c.properties.deviceType) + (c.rejection.empty() ? "" : ": " + c.rejection) +
             ")";
    if (!c.rejection.empty()) continue;
    if (best.physical == VK_NULL_HANDLE ||
        type_rank(c.properties.deviceType) > type_rank(best.properties.deviceType)) {
      best = c;
    }
  }
  if (best.physical == VK_NULL_HANDLE) {
    throw VulkanUnavailableError(std::string("no usable Vulkan device: ") + kLookedFor +
                                 (desc.window_support ? " and swapchain support" : "") +
                                 "; found " + (found.empty() ? "no devices" : found));
  }
  return best;
}

// Records the chosen device and what DeviceInfo says about it.
void use_physical_device(Device::Impl& d, const Candidate& chosen) {
  d.physical = chosen.physical;
  d.properties = chosen.properties;
  d.queue_family = chosen.queue_family;
  vkGetPhysicalDeviceMemoryProperties(d.physical, &d.memory);
  d.info.name = d.properties.deviceName;
  d.info.type = type_name(d.properties.deviceType);
  d.info.api_version = d.properties.apiVersion;
  for (char ch : d.info.name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) break;
    d.info.driver_slug += char(std::tolower(static_cast<unsigned char>(ch)));
  }
}

// The logical device with one graphics+compute queue, dynamic rendering (core or the KHR
// extension) and, for windows, the swapchain extension.
void create_logical_device(Device::Impl& d, const Candidate& chosen) {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = d.queue_family;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  std::vector<const char*> device_extensions;
  if (!chosen.dynamic_rendering_is_core)
    device_extensions.push_back(VK_KHR_DYNAMIC_RENDERING_EXTENSION_NAME);
  if (d.desc.window_support) device_extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  VkPhysicalDeviceDynamicRenderingFeatures dynamic{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES};
  dynamic.dynamicRendering = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &dynamic;
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device_info.pNext = &features;
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  device_info.enabledExtensionCount = std::uint32_t(device_extensions.size());
  device_info.ppEnabledExtensionNames = device_extensions.data();
  SKITTER_VK_CHECK(vkCreateDevice(d.physical, &device_info, nullptr, &d.device));
  vkGetDeviceQueue(d.device, d.queue_family, 0, &d.queue);

  const char* begin_name =
      chosen.dynamic_rendering_is_core ? "vkCmdBeginRendering" : "vkCmdBeginRenderingKHR";
  const char* end_name =
      chosen.dynamic_rendering_is_core ? "vkCmdEndRendering" : "vkCmdEndRenderingKHR";
  d.cmd_begin_rendering =
      reinterpret_cast<PFN_vkCmdBeginRenderingKHR>(vkGetDeviceProcAddr(d.device, begin_name));
  d.cmd_end_rendering =
      reinterpret_cast<PFN_vkCmdEndRenderingKHR>(vkGetDeviceProcAddr(d.device, end_name));
  if (!d.cmd_begin_rendering || !d.cmd_end_rendering) {
    throw VulkanUnavailableError("dynamic rendering entry points are missing");
  }
}

// The command pool, buffer and fence for one-off submissions (uploads, readback).
void create_upload_commands(Device::Impl& d) {
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = d.queue_family;
  SKITTER_VK_CHECK(vkCreateCommandPool(d.device, &pool_info, nullptr, &d.upload_pool));
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = d.upload_pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  SKITTER_VK_CHECK(vkAllocateCommandBuffers(d.device, &alloc, &d.upload_cmd));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  SKITTER_VK_CHECK(vkCreateFence(d.device, &fence_info, nullptr, &d.upload_fence));
}

// Opted in with DeviceDesc::tune_malloc_for_cpu_device (see there): process-wide, so never by
// default.
void tune_malloc_for_cpu_device(const Device::Impl& d) {
#ifdef __GLIBC__
  if (d.desc.tune_malloc_for_cpu_device && d.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  }
#else
  (void)d;
#endif
}
}  // namespace

void ValidationCounter::record(MessageSeverity severity, std::string_view message) {
  switch (severity) {
    case MessageSeverity::kError:
      ++errors_;
      break;
    case MessageSeverity::kWarning:
      ++warnings_;
      break;
    case MessageSeverity::kInfo:
      ++infos_;
      return;
    case MessageSeverity::kVerbose:
      ++verbose_;
      return;
  }
  std::lock_guard lock(mutex_);
  if (problems_.size() < kMaxKeptMessages) problems_.emplace_back(message);
}

std::vector<std::string> ValidationCounter::problems() const {
  std::lock_guard lock(mutex_);
  return problems_;
}

std::string ValidationCounter::summary() const {
  return "validation: " + std::to_string(errors()) + " errors, " + std::to_string(warnings()) +
         " warnings";
}

Device::Device(const DeviceDesc& desc) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.desc = desc;
  if (desc.validation_counter) d.counter = desc.validation_counter;
  create_instance(d);
  if (desc.validation) create_messenger(d);
  const Candidate chosen = choose_physical_device(d);
  use_physical_device(d, chosen);
  tune_malloc_for_cpu_device(d);
  create_logical_device(d, chosen);
  create_upload_commands(d);
}

Device::~Device() = default;

detail::DeviceTestOptions& detail::test_options(Device& device) {
  return impl(device).test_options;
}

Device::Impl::~Impl() {
  // Reverse order of creation.
  if (device) {
    vkDeviceWaitIdle(device);
    if (upload_fence) vkDestroyFence(device, upload_fence, nullptr);
    if (upload_pool) vkDestroyCommandPool(device, upload_pool, nullptr);
    vkDestroyDevice(device, nullptr);
  }
  if (messenger) {
    auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy_messenger) destroy_messenger(instance, messenger, nullptr);
  }
  if (instance) vkDestroyInstance(instance, nullptr);
  if (glfw_acquired) detail::release_glfw();
}

const DeviceInfo& Device::info() const {
  return impl_->info;
}
const ValidationCounter& Device::validation() const {
  return *impl_->counter;
}
void Device::wait_idle() {
  SKITTER_VK_CHECK(vkDeviceWaitIdle(impl_->device));
}

std::uint32_t Device::Impl::find_memory_type(std::uint32_t type_bits,
                                             VkMemoryPropertyFlags required) const {
  for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if ((type_bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & required) == required) {
      return i;
    }
  }
  throw VulkanError("no Vulkan memory type with the required properties");
}

VkCommandBuffer Device::Impl::begin_one_off() {
  SKITTER_VK_CHECK(vkResetCommandBuffer(upload_cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  SKITTER_VK_CHECK(vkBeginCommandBuffer(upload_cmd, &begin));
  return upload_cmd;
}

void Device::Impl::end_one_off_and_wait(VkCommandBuffer cmd) {
  SKITTER_VK_CHECK(vkEndCommandBuffer(cmd));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  SKITTER_VK_CHECK(vkResetFences(device, 1, &upload_fence));
  SKITTER_VK_CHECK(vkQueueSubmit(queue, 1, &submit, upload_fence));
  SKITTER_VK_CHECK(vkWaitForFences(device, 1, &upload_fence, VK_TRUE, UINT64_MAX));
}

}  // namespace skitter::render
