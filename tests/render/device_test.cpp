// Device creation, the validation counter (it must see real layer messages, also those sent
// while shutting down), and the clear errors when there is no driver or no matching device.

#include <gtest/gtest.h>

#include <vulkan/vulkan.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "device_impl.hpp"     // engine/render/src
#include "process_runner.hpp"  // tests/support
#include "skitter/render/device.hpp"
#include "skitter/render/error.hpp"
#include "vk_check.hpp"

namespace skitter::render {
namespace {

TEST(Device, PicksADeviceAndNamesIt) {
  ValidationCounter counter;
  {
    Device device({.validation = true, .validation_counter = &counter});
    EXPECT_FALSE(device.info().name.empty());
    EXPECT_FALSE(device.info().driver_slug.empty());
    EXPECT_GE(device.info().api_version, VK_API_VERSION_1_2);
  }
  EXPECT_EQ(counter.errors(), 0u);
  EXPECT_EQ(counter.warnings(), 0u);
  // A clean run still sends info/verbose messages: the messenger is live.
  EXPECT_GT(counter.infos() + counter.verbose(), 0u);
  EXPECT_EQ(counter.summary(), "validation: 0 errors, 0 warnings");
}

TEST(Device, ValidationCounterCountsARealError) {
  ValidationCounter counter;
  {
    Device device({.validation = true, .validation_counter = &counter});
    // A buffer of size 0 breaks VUID-VkBufferCreateInfo-size-00912; the layer reports it and does
    // not pass the call on.
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = 0;
    info.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    vkCreateBuffer(detail::impl(device).device, &info, nullptr, &buffer);
    if (buffer) vkDestroyBuffer(detail::impl(device).device, buffer, nullptr);
  }
  EXPECT_GE(counter.errors(), 1u);
  ASSERT_FALSE(counter.problems().empty());
  EXPECT_NE(counter.problems()[0].find("size"), std::string::npos) << counter.problems()[0];
}

TEST(Device, LeakAtShutdownIsReported) {
  // An object left alive when the device goes is reported by the layer during vkDestroyDevice:
  // the counter, owned here, outlives the Device and sees it.
  ValidationCounter counter;
  {
    Device device({.validation = true, .validation_counter = &counter});
    VkSemaphoreCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore leaked = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateSemaphore(detail::impl(device).device, &info, nullptr, &leaked), VK_SUCCESS);
  }
  EXPECT_GE(counter.errors(), 1u);
}

TEST(Device, NoMatchingDeviceIsOneClearError) {
  try {
    Device device({.device_name_filter = "no-such-gpu-anywhere"});
    FAIL() << "expected VulkanUnavailableError";
  } catch (const VulkanUnavailableError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no usable Vulkan device"), std::string::npos) << message;
    EXPECT_NE(message.find("looked for"), std::string::npos) << message;
    EXPECT_NE(message.find("found"), std::string::npos) << message;
  }
}

TEST(Device, NoDriverIsOneClearErrorAndNonZeroExit) {
  // A separate process, so the loader sees the environment before any instance exists.
  const auto result = skitter::testing::run_command(
      "VK_DRIVER_FILES=/nonexistent VK_ICD_FILENAMES=/nonexistent '" SKITTER_BIN_DIR
      "/skitter-render-probe'");
  EXPECT_EQ(result.exit_code, 1) << result.out << result.err;
  EXPECT_NE(result.err.find("no Vulkan"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("looked for"), std::string::npos) << result.err;
  // One line.
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

TEST(Device, ProbeSucceedsWithTheNormalDriver) {
  const auto result =
      skitter::testing::run_command("'" SKITTER_BIN_DIR "/skitter-render-probe' --validate");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("device: "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("validation: 0 errors, 0 warnings"), std::string::npos) << result.out;
}

// detail::enumerate, which every vkEnumerate* call in the Device goes through, on scripted
// results: a list that grows between the count and the fill is asked for again, and a failed
// call is a VulkanError naming it, never a partial list.
TEST(Device, EnumerationRetriesAnIncompleteListAndRefusesAFailedOne) {
  int calls = 0;
  // The list has 2 items at the count, 3 by the first fill (VK_INCOMPLETE), then stays at 3.
  const auto grows = [&](std::uint32_t* count, int* items) {
    ++calls;
    const std::uint32_t size = calls == 1 ? 2 : 3;
    if (!items) {
      *count = size;
      return VK_SUCCESS;
    }
    const std::uint32_t written = std::min(*count, size);
    for (std::uint32_t i = 0; i < written; ++i) items[i] = int(10 + i);
    *count = written;
    return written < size ? VK_INCOMPLETE : VK_SUCCESS;
  };
  EXPECT_EQ(detail::enumerate<int>("vkEnumerateGrowing", grows), (std::vector<int>{10, 11, 12}));
  EXPECT_EQ(calls, 4);  // count and fill, twice

  const auto fails = [](std::uint32_t* count, int* items) {
    if (!items) *count = 1;
    return items ? VK_ERROR_OUT_OF_HOST_MEMORY : VK_SUCCESS;
  };
  try {
    detail::enumerate<int>("vkEnumerateFailing", fails);
    FAIL() << "expected VulkanError";
  } catch (const VulkanError& e) {
    EXPECT_NE(std::string(e.what()).find("vkEnumerateFailing failed: VK_ERROR_OUT_OF_HOST_MEMORY"),
              std::string::npos)
        << e.what();
  }
  // A list that never settles is an error too, not a loop.
  const auto never_settles = [](std::uint32_t* count, int* items) {
    *count = 1;
    return items ? VK_INCOMPLETE : VK_SUCCESS;
  };
  EXPECT_THROW(detail::enumerate<int>("vkEnumerateCount", never_settles), VulkanError);
}

}  // namespace
}  // namespace skitter::render
