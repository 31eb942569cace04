#include "descriptor_writer.hpp"

#include <stdexcept>

namespace skitter::render::detail {

VkWriteDescriptorSet& DescriptorWriter::next(std::uint32_t binding, VkDescriptorType type) {
  // A programming error in the renderer, not bad user input.
  if (count_ == kMaxWrites) throw std::logic_error("DescriptorWriter: more than kMaxWrites writes");
  VkWriteDescriptorSet& write = writes_[count_];
  write = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  return write;
}

DescriptorWriter& DescriptorWriter::buffer(std::uint32_t binding, VkDescriptorType type,
                                           VkBuffer buffer, VkDeviceSize offset,
                                           VkDeviceSize range) {
  VkWriteDescriptorSet& write = next(binding, type);
  buffers_[count_] = {buffer, offset, range};
  write.pBufferInfo = &buffers_[count_];
  ++count_;
  return *this;
}

DescriptorWriter& DescriptorWriter::image(std::uint32_t binding, VkDescriptorType type,
                                          VkSampler sampler, VkImageView view,
                                          VkImageLayout layout) {
  VkWriteDescriptorSet& write = next(binding, type);
  images_[count_] = {sampler, view, layout};
  write.pImageInfo = &images_[count_];
  ++count_;
  return *this;
}

void DescriptorWriter::update(VkDevice device, VkDescriptorSet set) {
  for (std::uint32_t i = 0; i < count_; ++i) writes_[i].dstSet = set;
  vkUpdateDescriptorSets(device, count_, writes_.data(), 0, nullptr);
  count_ = 0;
}

}  // namespace skitter::render::detail
