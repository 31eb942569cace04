#pragma once
// Graphics pipelines for dynamic rendering: one colour attachment and a depth attachment, or a
// depth attachment alone (no fragment shader, colour format VK_FORMAT_UNDEFINED: a shadow pass).

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <vector>

namespace skitter::render::detail {

VkShaderModule create_shader_module(VkDevice device, std::span<const std::uint32_t> code);

struct PipelineBuilder {
  VkShaderModule vertex = VK_NULL_HANDLE;
  VkShaderModule fragment = VK_NULL_HANDLE;  // none: depth only
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
  bool depth_write = true;
  // Rasteriser depth bias (both zero: off); the slope factor scales with the depth slope.
  float depth_bias_constant = 0.0f;
  float depth_bias_slope = 0.0f;
  VkFormat color_format = VK_FORMAT_UNDEFINED;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  // Specialisation constants of every stage: constant_id i takes constants[i].
  std::vector<std::uint32_t> constants;

  // Adds a binding of one attribute (de-interleaved vertex buffers).
  void add_attribute(std::uint32_t location, VkFormat format, std::uint32_t stride);
  VkPipeline build(VkDevice device) const;
};

}  // namespace skitter::render::detail
