#pragma once
// Collects descriptor writes and applies them in one vkUpdateDescriptorSets, in the manner of
// vulkan-guide's DescriptorWriter; fixed capacity, so writing allocates nothing.

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>

namespace skitter::render::detail {

class DescriptorWriter {
 public:
  static constexpr std::uint32_t kMaxWrites = 8;

  // One buffer descriptor at `binding`; the range defaults to the whole buffer from `offset`.
  DescriptorWriter& buffer(std::uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                           VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);
  // One image descriptor (combined image sampler, sampled or storage image) at `binding`.
  DescriptorWriter& image(std::uint32_t binding, VkDescriptorType type, VkSampler sampler,
                          VkImageView view, VkImageLayout layout);
  // Writes everything collected into `set` and forgets it.
  void update(VkDevice device, VkDescriptorSet set);

 private:
  VkWriteDescriptorSet& next(std::uint32_t binding, VkDescriptorType type);

  std::array<VkWriteDescriptorSet, kMaxWrites> writes_{};
  std::array<VkDescriptorBufferInfo, kMaxWrites> buffers_{};
  std::array<VkDescriptorImageInfo, kMaxWrites> images_{};
  std::uint32_t count_ = 0;
};

}  // namespace skitter::render::detail
