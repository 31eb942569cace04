#include "skitter/render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "deletion_queue.hpp"
#include "descriptor_writer.hpp"
#include "device_impl.hpp"
#include "frame_target_impl.hpp"
#include "gpu_buffer.hpp"
#include "gpu_image.hpp"
#include "gpu_layout.hpp"
#include "imgui_layer_impl.hpp"
#include "pipeline_builder.hpp"
#include "shader_library.hpp"
#include "shadow_fit.hpp"
#include "skitter/render/device.hpp"
#include "skitter/render/error.hpp"
#include "vk_check.hpp"

namespace skitter::render {

using detail::GpuBuffer;
using detail::GpuImage;

namespace {

// Attribute offsets inside a mesh's one buffer, each aligned for binding as a storage buffer too
// (the skinning capture reads the uploaded data).
struct GpuMesh {
  GpuBuffer buffer;
  VkDeviceSize positions = 0, normals = 0, uvs = 0, colors = 0, joints = 0, weights = 0,
               indices = 0;
  std::uint32_t vertex_count = 0;
  std::uint32_t index_count = 0;
  std::uint32_t joint_count = 0;  // max joint index + 1; 0 for a static mesh
  bool skinned = false;
  detail::Box3 bounds;                     // of the positions, in model space
  std::vector<detail::Box3> joint_bounds;  // per joint: the bind-pose vertices it moves
};

struct GpuMaterial {
  detail::MaterialConstants constants;
  VkDescriptorSet set = VK_NULL_HANDLE;
  bool double_sided = false;
  bool textured = false;  // false: the white texture is bound and the shader skips the fetch
  bool specular = false;  // false: a zero specular colour, the shader leaves the term out
  bool gouraud = false;
  bool casts_shadows = true;
  int draw_order = 0;
};

// Pipeline variants, a bit set: one mesh pipeline per combination, plus the line pipeline.
constexpr int kVariantDoubleSided = 1;
constexpr int kVariantSkinned = 2;
constexpr int kVariantTextured = 4;
constexpr int kVariantSpecular = 8;
constexpr int kVariantLines = 16;
constexpr int kVariantGouraud = 32;
constexpr int kVariantShadowPass = 64;  // depth only into the shadow map, with kVariantSkinned
// Receives the sun's shadow this frame: the instance overlaps the shadow map. Others are drawn
// without the lookup: a CPU device runs both sides of a branch, so the shader cannot skip it
// cheaply per pixel.
constexpr int kVariantShadowed = 128;
constexpr int kVariantCasts = 256;  // drawn into the shadow map this frame
// Reaches past the fog's start distance from the eye: only these pixels compute the fog.
constexpr int kVariantFogged = 512;

// The shader's light configuration: kLightTypes and kShadowSlot (shaders/include/lighting.glsl).
struct LightConfig {
  std::uint32_t types = 0;  // 2 bits per slot, type + 1
  int shadow_slot = -1;     // the shadowed light's slot, -1 for none
  bool operator==(const LightConfig&) const = default;
};

struct FrameResources {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  GpuBuffer uniforms;
  GpuBuffer instances;
  GpuBuffer joints;
  GpuBuffer lines;
  VkDescriptorSet set = VK_NULL_HANDLE;
};

struct PipelineKey {
  VkFormat color;
  VkFormat depth;
  int variant;         // kVariant* bits
  LightConfig lights;  // default for lines and the shadow pass
  VkPipeline pipeline;
};

constexpr VkShaderStageFlags kMaterialStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

constexpr VkDeviceSize kStorageAlignment = 256;  // >= minStorageBufferOffsetAlignment everywhere

VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

// The joint buffer layout of shaders/include/skinning.glsl: the top three rows of each (affine)
// joint matrix, 12 floats.
void write_joint_rows(std::span<const glm::mat4> joints, void* mapped) {
  auto* out = static_cast<glm::vec4*>(mapped);
  for (const glm::mat4& m : joints) {
    for (int row = 0; row < 3; ++row)
      *out++ = glm::vec4(m[0][row], m[1][row], m[2][row], m[3][row]);
  }
}
constexpr VkDeviceSize kJointRowBytes = 3 * sizeof(glm::vec4);

// Inverse transpose of the upper 3x3, through the cofactor matrix times sign(det): the direction
// of the inverse transpose (the shader normalises) without dividing by a zero determinant.
glm::mat4 normal_matrix(const glm::mat4& model) {
  const glm::vec3 a(model[0]), b(model[1]), c(model[2]);
  const float det = glm::dot(a, glm::cross(b, c));
  const float sign = det < 0.0f ? -1.0f : 1.0f;
  const glm::mat3 cofactor(glm::cross(b, c) * sign, glm::cross(c, a) * sign,
                           glm::cross(a, b) * sign);
  return glm::mat4(cofactor);
}

}  // namespace

struct Renderer::Impl {
  Device::Impl& d;
  detail::DeletionQueue deletion;  // device objects made at construction, freed in reverse

  VkDescriptorSetLayout frame_layout = VK_NULL_HANDLE;
  VkDescriptorSetLayout material_layout = VK_NULL_HANDLE;
  VkDescriptorSetLayout capture_layout = VK_NULL_HANDLE;
  VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;
  VkPipelineLayout capture_pipeline_layout = VK_NULL_HANDLE;
  VkPipeline capture_pipeline = VK_NULL_HANDLE;
  std::array<VkShaderModule, 6> modules{};
  VkDescriptorPool frame_pool = VK_NULL_HANDLE;
  std::vector<VkDescriptorPool> material_pools;
  std::uint32_t materials_in_last_pool = 0;
  static constexpr std::uint32_t kMaterialsPerPool = 64;
  std::array<VkSampler, 3> samplers{};  // indexed by TextureFilter
  VkCommandPool frame_command_pool = VK_NULL_HANDLE;
  // One shadow map for every frame in flight: each frame's pass waits for the previous frame's
  // reads (a barrier), and outside the pass it is always SHADER_READ_ONLY_OPTIMAL.
  GpuImage shadow_map;
  VkSampler shadow_sampler = VK_NULL_HANDLE;

  std::vector<GpuMesh> meshes;
  std::vector<GpuImage> textures;
  std::vector<GpuMaterial> materials;
  TextureHandle white_texture;
  std::vector<PipelineKey> pipelines;
  std::array<FrameResources, kFramesInFlight> frames;
  std::uint32_t frame_index = 0;

  // Per-frame scratch, kept between frames.
  std::vector<std::uint32_t> order;
  std::vector<int> variants;                 // per scene instance: kVariant* bits
  std::vector<detail::Box3> light_boxes;     // per scene instance: its bounds in the sun's space
  std::vector<detail::Box3> footprints;      // the casters' shadow footprints (mark_receivers)
  std::vector<detail::Box3> world_boxes;     // per scene instance: its world bounds
  std::vector<LightConfig> instance_lights;  // per scene instance: the lights that reach it
  std::vector<glm::vec4> receiver_rects;     // per shadowed instance: where shadow can fall on it

  explicit Impl(Device::Impl& device) : d(device) {}

  ~Impl() {
    vkDeviceWaitIdle(d.device);
    for (FrameResources& f : frames) {
      f.uniforms.destroy(d.device);
      f.instances.destroy(d.device);
      f.joints.destroy(d.device);
      f.lines.destroy(d.device);
      if (f.fence) vkDestroyFence(d.device, f.fence, nullptr);
    }
    for (PipelineKey& p : pipelines) vkDestroyPipeline(d.device, p.pipeline, nullptr);
    shadow_map.destroy(d.device);
    for (auto it = textures.rbegin(); it != textures.rend(); ++it) it->destroy(d.device);
    for (auto it = meshes.rbegin(); it != meshes.rend(); ++it) it->buffer.destroy(d.device);
    for (auto it = material_pools.rbegin(); it != material_pools.rend(); ++it) {
      vkDestroyDescriptorPool(d.device, *it, nullptr);
    }
    deletion.flush();
  }

  template <class T, class Destroy>
  T keep(T object, Destroy destroy) {
    deletion.push([this, object, destroy] { destroy(d.device, object, nullptr); });
    return object;
  }

  void create_layouts() {
    VkDescriptorSetLayoutBinding frame_bindings[4]{};
    frame_bindings[0] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                         VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    frame_bindings[1] = {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT,
                         nullptr};
    frame_bindings[2] = {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT,
                         nullptr};
    frame_bindings[3] = {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = 4;
    info.pBindings = frame_bindings;
    SKITTER_VK_CHECK(vkCreateDescriptorSetLayout(d.device, &info, nullptr, &frame_layout));
    keep(frame_layout, vkDestroyDescriptorSetLayout);

    VkDescriptorSetLayoutBinding texture_binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                 VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    info.bindingCount = 1;
    info.pBindings = &texture_binding;
    SKITTER_VK_CHECK(vkCreateDescriptorSetLayout(d.device, &info, nullptr, &material_layout));
    keep(material_layout, vkDestroyDescriptorSetLayout);

    VkDescriptorSetLayoutBinding capture_bindings[6]{};
    for (std::uint32_t i = 0; i < 6; ++i) {
      capture_bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT,
                             nullptr};
    }
    info.bindingCount = 6;
    info.pBindings = capture_bindings;
    SKITTER_VK_CHECK(vkCreateDescriptorSetLayout(d.device, &info, nullptr, &capture_layout));
    keep(capture_layout, vkDestroyDescriptorSetLayout);

    const VkDescriptorSetLayout sets[2] = {frame_layout, material_layout};
    // The vertex stage reads the material too: Gouraud's specular term.
    VkPushConstantRange push{kMaterialStages, 0, sizeof(detail::MaterialConstants)};
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.setLayoutCount = 2;
    layout_info.pSetLayouts = sets;
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &push;
    SKITTER_VK_CHECK(vkCreatePipelineLayout(d.device, &layout_info, nullptr, &pipeline_layout));
    keep(pipeline_layout, vkDestroyPipelineLayout);

    VkPushConstantRange capture_push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(std::uint32_t)};
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &capture_layout;
    layout_info.pPushConstantRanges = &capture_push;
    SKITTER_VK_CHECK(
        vkCreatePipelineLayout(d.device, &layout_info, nullptr, &capture_pipeline_layout));
    keep(capture_pipeline_layout, vkDestroyPipelineLayout);
  }

  void create_shaders() {
    using detail::ShaderId;
    const ShaderId ids[6] = {ShaderId::kMeshStaticVert, ShaderId::kMeshSkinnedVert,
                             ShaderId::kMeshFrag,       ShaderId::kLineVert,
                             ShaderId::kLineFrag,       ShaderId::kSkinCaptureComp};
    for (int i = 0; i < 6; ++i) {
      modules[i] = keep(detail::create_shader_module(d.device, detail::shader_code(ids[i])),
                        vkDestroyShaderModule);
    }
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = modules[5];
    info.stage.pName = "main";
    info.layout = capture_pipeline_layout;
    SKITTER_VK_CHECK(
        vkCreateComputePipelines(d.device, VK_NULL_HANDLE, 1, &info, nullptr, &capture_pipeline));
    keep(capture_pipeline, vkDestroyPipeline);
  }

  void create_samplers() {
    for (int i = 0; i < 3; ++i) {
      const auto filter = TextureFilter(i);
      VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
      const bool linear = filter != TextureFilter::kNearest;
      info.magFilter = linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
      info.minFilter = info.magFilter;
      info.mipmapMode = filter == TextureFilter::kTrilinear ? VK_SAMPLER_MIPMAP_MODE_LINEAR
                                                            : VK_SAMPLER_MIPMAP_MODE_NEAREST;
      info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
      info.minLod = 0.0f;
      // Nearest and bilinear read the base level only.
      info.maxLod = filter == TextureFilter::kTrilinear ? VK_LOD_CLAMP_NONE : 0.0f;
      SKITTER_VK_CHECK(vkCreateSampler(d.device, &info, nullptr, &samplers[i]));
      keep(samplers[i], vkDestroySampler);
    }
  }

  // The shadow map (D32_SFLOAT, or D16_UNORM where that cannot be sampled), cleared to the far
  // end and left readable, and its comparison sampler: bilinear filtering of the comparisons
  // where the format allows it, a white border (lit) outside the map.
  void create_shadow_map() {
    VkFormat format = VK_FORMAT_D16_UNORM;
    bool linear = false;
    for (VkFormat candidate : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM}) {
      VkFormatProperties props;
      vkGetPhysicalDeviceFormatProperties(d.physical, candidate, &props);
      const VkFormatFeatureFlags need =
          VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
      if ((props.optimalTilingFeatures & need) == need) {
        format = candidate;
        linear = props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
        break;
      }
    }
    shadow_map = GpuImage::create(d, format, {detail::kShadowMapSize, detail::kShadowMapSize},
                                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                  VK_IMAGE_ASPECT_DEPTH_BIT);
    d.submit_and_wait([&](VkCommandBuffer cmd) {
      detail::transition(cmd, shadow_map.image, VK_IMAGE_ASPECT_DEPTH_BIT,
                         VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_ACCESS_TRANSFER_WRITE_BIT);
      const VkClearDepthStencilValue far{1.0f, 0};
      const VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
      vkCmdClearDepthStencilImage(cmd, shadow_map.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far,
                                  1, &range);
      detail::transition(cmd, shadow_map.image, VK_IMAGE_ASPECT_DEPTH_BIT,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_SHADER_READ_BIT);
    });
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = info.addressModeV = info.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    info.compareEnable = VK_TRUE;
    info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;  // lit where the point is not behind the map
    info.maxLod = 0.0f;
    SKITTER_VK_CHECK(vkCreateSampler(d.device, &info, nullptr, &shadow_sampler));
    keep(shadow_sampler, vkDestroySampler);
  }

  void create_frames() {
    VkDescriptorPoolSize sizes[3] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFramesInFlight},
                                     {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * kFramesInFlight},
                                     {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFramesInFlight}};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = kFramesInFlight;
    pool_info.poolSizeCount = 3;
    pool_info.pPoolSizes = sizes;
    SKITTER_VK_CHECK(vkCreateDescriptorPool(d.device, &pool_info, nullptr, &frame_pool));
    keep(frame_pool, vkDestroyDescriptorPool);

    VkCommandPoolCreateInfo command_pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    command_pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    command_pool_info.queueFamilyIndex = d.queue_family;
    SKITTER_VK_CHECK(
        vkCreateCommandPool(d.device, &command_pool_info, nullptr, &frame_command_pool));
    keep(frame_command_pool, vkDestroyCommandPool);

    for (FrameResources& f : frames) {
      VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      alloc.commandPool = frame_command_pool;
      alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      alloc.commandBufferCount = 1;
      SKITTER_VK_CHECK(vkAllocateCommandBuffers(d.device, &alloc, &f.cmd));
      VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
      SKITTER_VK_CHECK(vkCreateFence(d.device, &fence_info, nullptr, &f.fence));
      VkDescriptorSetAllocateInfo set_alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
      set_alloc.descriptorPool = frame_pool;
      set_alloc.descriptorSetCount = 1;
      set_alloc.pSetLayouts = &frame_layout;
      SKITTER_VK_CHECK(vkAllocateDescriptorSets(d.device, &set_alloc, &f.set));
      f.uniforms = GpuBuffer::create(d, sizeof(detail::FrameUniforms),
                                     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
      f.instances = GpuBuffer::create(d, 64 * sizeof(detail::GpuInstance),
                                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
      f.joints =
          GpuBuffer::create(d, 256 * sizeof(glm::mat4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
      f.lines = GpuBuffer::create(d, 256 * sizeof(Scene::LineVertex),
                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true);
      write_frame_set(f);
    }
  }

  void write_frame_set(FrameResources& f) {
    detail::DescriptorWriter()
        .buffer(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, f.uniforms.buffer)
        .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, f.instances.buffer)
        .buffer(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, f.joints.buffer)
        .image(3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, shadow_sampler, shadow_map.view,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
        .update(d.device, f.set);
  }

  // Grows a per-frame buffer to at least `needed` bytes (doubling). Only called after the frame's
  // fence was waited on, so nothing still reads the old buffer. Returns true when it was replaced.
  bool ensure_capacity(GpuBuffer& buffer, VkDeviceSize needed, VkBufferUsageFlags usage) {
    if (needed <= buffer.size) return false;
    const VkDeviceSize size = std::max(needed, buffer.size * 2);
    buffer.destroy(d.device);
    buffer = GpuBuffer::create(d, size, usage, true);
    return true;
  }

  VkPipeline pipeline_for(VkFormat color, VkFormat depth, int variant, LightConfig lights = {}) {
    for (const PipelineKey& p : pipelines) {
      if (p.color == color && p.depth == depth && p.variant == variant && p.lights == lights) {
        return p.pipeline;
      }
    }
    detail::PipelineBuilder builder;
    builder.color_format = color;
    builder.depth_format = depth;
    builder.layout = pipeline_layout;
    const bool skinned = (variant & kVariantSkinned) != 0;
    if (variant == kVariantLines) {
      builder.vertex = modules[3];
      builder.fragment = modules[4];
      builder.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
      builder.cull = VK_CULL_MODE_NONE;
      builder.depth_write = false;
      // One interleaved binding: vec4 position, vec4 colour.
      builder.bindings.push_back({0, sizeof(Scene::LineVertex), VK_VERTEX_INPUT_RATE_VERTEX});
      builder.attributes.push_back({0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0});
      builder.attributes.push_back({1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 16});
    } else {
      builder.vertex = modules[skinned ? 1 : 0];
      const bool shadow_pass = (variant & kVariantShadowPass) != 0;
      // Constant ids of shaders/include/lighting.glsl, the same list for both stages.
      builder.constants = {lights.types,
                           (variant & kVariantTextured) ? 1u : 0u,
                           (variant & kVariantSpecular) ? 1u : 0u,
                           std::uint32_t((variant & kVariantShadowed) ? lights.shadow_slot : -1),
                           (variant & kVariantGouraud) ? 1u : 0u,
                           shadow_pass ? 1u : 0u,
                           (variant & kVariantDoubleSided) ? 1u : 0u,
                           (variant & kVariantFogged) ? 1u : 0u};
      if (shadow_pass) {
        // Depth only. Both faces cast (open meshes too); the slope-scaled bias keeps surfaces lit
        // at grazing sun angles, the receiver's normal offset (shaders/include/shadow.glsl) does
        // the rest, so the constant part stays small and shadows stay attached to their casters.
        builder.cull = VK_CULL_MODE_NONE;
        builder.depth_bias_constant = 1.0f;
        builder.depth_bias_slope = 1.5f;
      } else {
        builder.fragment = modules[2];
        builder.cull = (variant & kVariantDoubleSided) ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
      }
      builder.add_attribute(0, VK_FORMAT_R32G32B32_SFLOAT, 12);
      builder.add_attribute(1, VK_FORMAT_R32G32B32_SFLOAT, 12);
      builder.add_attribute(2, VK_FORMAT_R32G32_SFLOAT, 8);
      builder.add_attribute(3, VK_FORMAT_R32G32B32A32_SFLOAT, 16);
      if (skinned) {
        builder.add_attribute(4, VK_FORMAT_R16G16B16A16_UINT, 8);
        builder.add_attribute(5, VK_FORMAT_R32G32B32A32_SFLOAT, 16);
      }
    }
    const VkPipeline pipeline = builder.build(d.device);
    pipelines.push_back({color, depth, variant, lights, pipeline});
    return pipeline;
  }

  VkDescriptorSet allocate_material_set() {
    if (material_pools.empty() || materials_in_last_pool == kMaterialsPerPool) {
      VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kMaterialsPerPool};
      VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
      info.maxSets = kMaterialsPerPool;
      info.poolSizeCount = 1;
      info.pPoolSizes = &size;
      VkDescriptorPool pool = VK_NULL_HANDLE;
      SKITTER_VK_CHECK(vkCreateDescriptorPool(d.device, &info, nullptr, &pool));
      material_pools.push_back(pool);
      materials_in_last_pool = 0;
    }
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = material_pools.back();
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &material_layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    SKITTER_VK_CHECK(vkAllocateDescriptorSets(d.device, &alloc, &set));
    ++materials_in_last_pool;
    return set;
  }

  // ---- Recording steps of Renderer::draw, in the order it calls them. ----

  // Throws render::Error for anything draw cannot draw, before any GPU state is touched, so a bad
  // scene leaves the renderer usable.
  void validate(FrameTarget& target, const Scene& scene, ImGuiLayer* overlay) const {
    if (overlay && detail::impl(*overlay).color_format != detail::impl(target).color_format()) {
      throw Error("Renderer::draw: the overlay was made for a target of another colour format");
    }
    const Fog& fog = scene.fog;
    if (fog.enabled &&
        !(std::isfinite(fog.start) && std::isfinite(fog.end) && fog.start < fog.end &&
          std::isfinite(fog.color.r + fog.color.g + fog.color.b))) {
      throw Error("Renderer::draw: fog needs finite start < end and a finite colour");
    }
    const glm::vec3 ambient = scene.ambient;
    if (!std::isfinite(ambient.r + ambient.g + ambient.b) || ambient.r < 0 || ambient.g < 0 ||
        ambient.b < 0) {
      throw Error("Renderer::draw: ambient must be finite and non-negative");
    }
    if (!(std::isfinite(scene.shadows.distance) && scene.shadows.distance > 0.0f)) {
      throw Error("Renderer::draw: shadows.distance must be finite and > 0");
    }
    const glm::vec4 clear = scene.clear_color;
    if (!std::isfinite(clear.r + clear.g + clear.b + clear.a)) {
      throw Error("Renderer::draw: clear colour must be finite");
    }
    for (const Scene::Instance& instance : scene.instances()) {
      if (instance.mesh.index >= meshes.size()) {
        throw Error("Renderer::draw: unknown mesh handle " + std::to_string(instance.mesh.index));
      }
      if (instance.material.index >= materials.size()) {
        throw Error("Renderer::draw: unknown material handle " +
                    std::to_string(instance.material.index));
      }
      const GpuMesh& mesh = meshes[instance.mesh.index];
      if (instance.joint_count > 0 && !mesh.skinned) {
        throw Error("Renderer::draw: skinned instance of static mesh " +
                    std::to_string(instance.mesh.index));
      }
      if (instance.joint_count > 0 && instance.joint_count < mesh.joint_count) {
        throw Error("Renderer::draw: mesh " + std::to_string(instance.mesh.index) + " uses " +
                    std::to_string(mesh.joint_count) + " joints but the instance has " +
                    std::to_string(instance.joint_count));
      }
    }
  }

  // Grows this frame's buffers to the scene (only when too small) and fills uniforms, joint rows
  // and line vertices. Returns the shaders' light configuration for the scene's lights.
  LightConfig upload_frame_data(FrameResources& frame, const Scene& scene) {
    const auto instances = scene.instances();
    const auto joints = scene.joint_matrices();
    const auto lines = scene.line_vertices();
    bool rebind = ensure_capacity(
        frame.instances, std::max<std::size_t>(1, instances.size()) * sizeof(detail::GpuInstance),
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    rebind |=
        ensure_capacity(frame.joints, std::max<std::size_t>(1, joints.size()) * kJointRowBytes,
                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (rebind) write_frame_set(frame);
    ensure_capacity(frame.lines, std::max<std::size_t>(1, lines.size()) * sizeof(Scene::LineVertex),
                    VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);

    auto* uniforms = static_cast<detail::FrameUniforms*>(frame.uniforms.mapped);
    uniforms->view = scene.camera.view;
    uniforms->projection = scene.camera.projection;
    uniforms->camera_position = glm::vec4(scene.camera.position, 1.0f);
    uniforms->ambient = glm::vec4(scene.ambient, 0.0f);
    uniforms->fog_color = glm::vec4(scene.fog.color, scene.fog.enabled ? 1.0f : 0.0f);
    uniforms->fog_range = glm::vec4(scene.fog.start, scene.fog.end, 0.0f, 0.0f);
    const auto lights = scene.lights();
    LightConfig config;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const Scene::Light& l = lights[i];
      config.types |= (std::uint32_t(l.type) + 1u) << (2 * i);
      if (scene.shadows.enabled && config.shadow_slot < 0 &&
          l.type == Scene::LightType::kDirectional) {
        config.shadow_slot = int(i);  // the sun
      }
      uniforms->lights[i] = {
          glm::vec4(l.position, 0.0f), glm::vec4(l.direction, l.exponent), glm::vec4(l.color, 0.0f),
          glm::vec4(l.attenuation.constant, l.attenuation.linear, l.attenuation.quadratic,
                    std::isinf(l.range) ? 0.0f : 1.0f / l.range)};
    }
    write_joint_rows(joints, frame.joints.mapped);
    if (!lines.empty()) std::memcpy(frame.lines.mapped, lines.data(), lines.size_bytes());
    return config;
  }

  // The sun's shadow map over the casters in view (shadow_fit.hpp), into the frame's uniforms.
  // Returns whether there is anything to draw into it.
  bool fit_shadows(FrameResources& frame, const Scene& scene, LightConfig lights) {
    auto* uniforms = static_cast<detail::FrameUniforms*>(frame.uniforms.mapped);
    uniforms->shadow_params = glm::vec4(0.0f);
    if (lights.shadow_slot < 0) return false;
    const glm::vec3 direction = scene.lights()[std::size_t(lights.shadow_slot)].direction;
    const glm::mat4 rotation = detail::light_rotation(direction);
    // Every instance (all receive) in world space (classify_instances), and each in light space.
    detail::Box3 world;
    light_boxes.assign(scene.instances().size(), detail::Box3{});
    for (std::size_t i = 0; i < scene.instances().size(); ++i) {
      world.add(world_boxes[i].lo);
      world.add(world_boxes[i].hi);
      add_bounds(light_boxes[i], scene, scene.instances()[i], rotation);
    }
    // What receives: the instances' world box cut to the view's (the view volume alone reaches
    // far below the ground and would spread the map over nothing).
    const detail::Box3 view =
        detail::frustum_bounds(glm::mat4(1.0f), scene.camera, scene.shadows.distance);
    const detail::Box3 receivers_world = detail::intersect(world, view);
    if (receivers_world.empty()) return false;
    detail::Box3 receivers;
    receivers.add_transformed(receivers_world, rotation);
    // Casters, each cut to the receivers across the light (its shadow falls at its own light-space
    // xy; its depth range stays whole): one far off then neither stretches the map nor is drawn.
    detail::Box3 casters;
    for (std::size_t i = 0; i < light_boxes.size(); ++i) {
      if (!materials[scene.instances()[i].material.index].casts_shadows) continue;
      detail::Box3 cut = detail::intersect(light_boxes[i], receivers);
      if (cut.lo.x > cut.hi.x || cut.lo.y > cut.hi.y) continue;
      cut.lo.z = light_boxes[i].lo.z;
      cut.hi.z = light_boxes[i].hi.z;
      casters.add(cut.lo);
      casters.add(cut.hi);
      variants[i] |= kVariantCasts;
    }
    const detail::ShadowFit fit =
        detail::fit_shadow_map(rotation, casters, receivers, detail::kShadowMapSize);
    if (!fit.valid) return false;
    mark_receivers(fit, rotation, scene.camera.projection * scene.camera.view);
    uniforms->shadow_view_projection = fit.view_projection;
    uniforms->shadow_params =
        glm::vec4(1.0f, fit.texel_metres, 1.0f / float(detail::kShadowMapSize), 0.0f);
    return true;
  }

  // Marks the instances that can be in shadow (kVariantShadowed): those that overlap a caster's
  // footprint across the light (a caster darkens only what lies behind it at its own light-space
  // xy) within the map. The footprints are padded by the reach of the lookup (the normal offset and
  // the 2 x 2 filter, under 3 texels), so every other instance samples only the map's far depth or
  // its border: fully lit, and drawn the same without the lookup. Past kMaxFootprints casters
  // (crowds) each instance is tested against the casters' union instead, keeping the test linear.
  void mark_receivers(const detail::ShadowFit& fit, const glm::mat4& rotation,
                      const glm::mat4& view_projection) {
    static constexpr std::size_t kMaxFootprints = 32;
    const float pad = 4.0f * fit.texel_metres;
    footprints.clear();
    detail::Box3 all;
    for (std::size_t i = 0; i < light_boxes.size(); ++i) {
      if (!(variants[i] & kVariantCasts)) continue;
      detail::Box3 f = detail::intersect(light_boxes[i], fit.region);
      f.lo -= glm::vec3(pad);
      f.hi.x += pad;
      f.hi.y += pad;
      all.add(f.lo);
      all.add(f.hi);
      if (footprints.size() < kMaxFootprints) footprints.push_back(f);
    }
    const std::span<const detail::Box3> tested = footprints.size() == kMaxFootprints
                                                     ? std::span<const detail::Box3>(&all, 1)
                                                     : std::span<const detail::Box3>(footprints);
    const glm::mat4 light_to_clip = view_projection * glm::transpose(rotation);
    receiver_rects.resize(light_boxes.size());
    for (std::size_t i = 0; i < light_boxes.size(); ++i) {
      const detail::Box3& b = light_boxes[i];
      glm::vec4 rect(1.0f, 1.0f, -1.0f, -1.0f);
      bool shadowed = false;
      for (const detail::Box3& f : tested) {
        // Where the footprint's column behind the caster meets this instance.
        detail::Box3 column = detail::intersect(f, b);
        column.lo.z = std::max(f.lo.z, b.lo.z);
        column.hi.z = b.hi.z;
        cut_to_heights(column, rotation, world_boxes[i].lo.y, world_boxes[i].hi.y);
        if (column.empty()) continue;
        shadowed = true;
        rect = unite(rect, screen_rect(column, light_to_clip));
      }
      if (!shadowed) continue;
      variants[i] |= kVariantShadowed;
      receiver_rects[i] = rect;
    }
  }

  // Cuts a light-space box to the points whose world height lies in [low, high]: along the light
  // a column crosses the height range in a short stretch of z (unless the sun is near the
  // horizon, where the box stays as it is).
  static void cut_to_heights(detail::Box3& box, const glm::mat4& rotation, float low, float high) {
    // World height y = x * ex.y + y * ey.y + z * d.y for light-space (x, y, z).
    const float ex = rotation[1][0], ey = rotation[1][1], d = rotation[1][2];
    if (std::abs(d) < 0.05f || box.empty()) return;
    float z_lo = 3.4e38f, z_hi = -3.4e38f;
    for (int corner = 0; corner < 8; ++corner) {
      const float x = (corner & 1) ? box.hi.x : box.lo.x, y = (corner & 2) ? box.hi.y : box.lo.y;
      const float h = (corner & 4) ? high : low;
      const float z = (h - x * ex - y * ey) / d;
      z_lo = std::min(z_lo, z);
      z_hi = std::max(z_hi, z);
    }
    box.lo.z = std::max(box.lo.z, z_lo);
    box.hi.z = std::min(box.hi.z, z_hi);
  }

  static glm::vec4 unite(const glm::vec4& a, const glm::vec4& b) {
    return glm::vec4(glm::min(glm::vec2(a), glm::vec2(b)),
                     glm::max(glm::vec2(a.z, a.w), glm::vec2(b.z, b.w)));
  }

  // The normalised-device rectangle (x0, y0, x1, y1) covering a box on screen (`to_clip` takes
  // the box's space to clip space); the whole screen where part of the box lies behind the eye
  // (its projection is then unbounded).
  static glm::vec4 screen_rect(const detail::Box3& box, const glm::mat4& to_clip) {
    glm::vec2 lo(1.0f), hi(-1.0f);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                        (corner & 4) ? box.hi.z : box.lo.z);
      const glm::vec4 clip = to_clip * glm::vec4(p, 1.0f);
      if (!(clip.w > 1e-6f)) return glm::vec4(-1.0f, -1.0f, 1.0f, 1.0f);
      const glm::vec2 ndc = glm::vec2(clip) / clip.w;
      lo = glm::min(lo, ndc);
      hi = glm::max(hi, ndc);
    }
    lo = glm::max(lo, glm::vec2(-1.0f));
    hi = glm::min(hi, glm::vec2(1.0f));
    return glm::vec4(lo, hi);
  }

  // Grows `box` by an instance's bounds taken through `to_box` (from world space); a skinned
  // instance's from its joints' bind-pose boxes in the current pose.
  void add_bounds(detail::Box3& box, const Scene& scene, const Scene::Instance& instance,
                  const glm::mat4& to_box) const {
    const GpuMesh& mesh = meshes[instance.mesh.index];
    if (instance.joint_count == 0) {
      box.add_transformed(mesh.bounds, to_box * instance.model);
      return;
    }
    const auto joints = scene.joint_matrices();
    for (std::uint32_t j = 0; j < mesh.joint_count; ++j) {
      box.add_transformed(mesh.joint_bounds[j],
                          to_box * instance.model * joints[instance.joint_offset + j]);
    }
  }

  // Each instance's world bounds into `world_boxes`, its pipeline variant into `variants` (the
  // shadow bits come with fit_shadows) and into `instance_lights` the scene's lights that can
  // reach it.
  void classify_instances(const Scene& scene, LightConfig lights, FrameStats& stats) {
    const auto instances = scene.instances();
    variants.resize(instances.size());
    world_boxes.assign(instances.size(), detail::Box3{});
    instance_lights.assign(instances.size(), lights);
    const auto scene_lights = scene.lights();
    for (std::size_t i = 0; i < instances.size(); ++i) {
      variants[i] = variant_of(instances[i]);
      add_bounds(world_boxes[i], scene, instances[i], glm::mat4(1.0f));
      if (scene.fog.enabled &&
          farthest_distance(scene.camera.position, world_boxes[i]) >= scene.fog.start) {
        variants[i] |= kVariantFogged;
      }
      // Per pixel only: per vertex a light that adds nothing costs little, and each subset of
      // the scene's lights is a pipeline to build.
      if (variants[i] & kVariantGouraud) continue;
      for (std::size_t slot = 0; slot < scene_lights.size(); ++slot) {
        if (reaches(scene_lights[slot], world_boxes[i])) continue;
        instance_lights[i].types &= ~(3u << (2 * slot));
        ++stats.lights_left_out;
      }
    }
  }

  static float farthest_distance(const glm::vec3& eye, const detail::Box3& box) {
    return glm::length(glm::max(glm::abs(box.lo - eye), glm::abs(box.hi - eye)));
  }

  // Whether any of a light can fall inside a box: not past a point or spot light's range, nor
  // behind a spot light (its factor is 0 from 90 degrees off its axis on).
  static bool reaches(const Scene::Light& light, const detail::Box3& box) {
    if (light.type == Scene::LightType::kDirectional) return true;
    const glm::vec3 nearest = glm::clamp(light.position, box.lo, box.hi);
    if (glm::length(nearest - light.position) >= light.range) return false;
    if (light.type != Scene::LightType::kSpot) return true;
    const glm::vec3 ahead = light.direction;  // the box corner farthest along the spot's axis
    const glm::vec3 corner(ahead.x >= 0 ? box.hi.x : box.lo.x, ahead.y >= 0 ? box.hi.y : box.lo.y,
                           ahead.z >= 0 ? box.hi.z : box.lo.z);
    return glm::dot(corner - light.position, ahead) > 0.0f;
  }

  int variant_of(const Scene::Instance& instance) const {
    const GpuMaterial& material = materials[instance.material.index];
    return (instance.joint_count > 0 ? kVariantSkinned : 0) |
           (material.double_sided ? kVariantDoubleSided : 0) |
           (material.textured ? kVariantTextured : 0) | (material.specular ? kVariantSpecular : 0) |
           (material.gouraud ? kVariantGouraud : 0);
  }

  // Instances sorted by (material draw order, pipeline variant, lights, mesh, material) into
  // `order`, and written in that order into the frame's instance buffer: each run of equal keys is
  // one instanced draw.
  // std::sort works in place, and `order` keeps its capacity.
  void sort_instances(FrameResources& frame, std::span<const Scene::Instance> instances) {
    order.resize(instances.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      const Scene::Instance& x = instances[a];
      const Scene::Instance& y = instances[b];
      const int ox = materials[x.material.index].draw_order;
      const int oy = materials[y.material.index].draw_order;
      if (ox != oy) return ox < oy;
      const int vx = variants[a], vy = variants[b];
      if (vx != vy) return vx < vy;
      if (instance_lights[a].types != instance_lights[b].types) {
        return instance_lights[a].types < instance_lights[b].types;
      }
      if (x.mesh.index != y.mesh.index) return x.mesh.index < y.mesh.index;
      if (x.material.index != y.material.index) return x.material.index < y.material.index;
      return a < b;
    });
    auto* gpu_instances = static_cast<detail::GpuInstance*>(frame.instances.mapped);
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Scene::Instance& instance = instances[order[k]];
      gpu_instances[k] = {instance.model, normal_matrix(instance.model),
                          glm::uvec4(instance.joint_offset, 0, 0, 0)};
    }
  }

  VkCommandBuffer begin_commands(FrameResources& frame) {
    VkCommandBuffer cmd = frame.cmd;
    SKITTER_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    SKITTER_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    return cmd;
  }

  // Colour and depth into attachment layouts, cleared, rendering begun, viewport and the frame's
  // descriptor set bound.
  void begin_main_pass(VkCommandBuffer cmd, const FrameResources& frame,
                       const detail::AcquiredImage& image, const glm::vec4& clear_color) {
    // The previous contents are not needed: UNDEFINED. The source stages cover the previous
    // frame's use of the same images (attachment writes, the readback copy).
    detail::transition(
        cmd, image.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
        VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT,
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
    detail::transition(
        cmd, image.depth, image.depth_aspect, VK_IMAGE_LAYOUT_UNDEFINED,
        VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
        VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
        VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    begin_rendering(cmd, frame, image.extent, image.depth_view, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                    image.color_view, clear_color);
  }

  // Begins rendering over `extent` into a depth attachment cleared to the far end and, when
  // `color_view` is given, a colour one cleared to `clear_color`; then sets the viewport and binds
  // the frame's descriptor set.
  void begin_rendering(VkCommandBuffer cmd, const FrameResources& frame, VkExtent2D extent,
                       VkImageView depth_view, VkAttachmentStoreOp depth_store,
                       VkImageView color_view = VK_NULL_HANDLE,
                       const glm::vec4& clear_color = glm::vec4(0.0f)) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = color_view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{clear_color.r, clear_color.g, clear_color.b, clear_color.a}};
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = depth_view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = depth_store;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = color_view ? 1 : 0;
    rendering.pColorAttachments = color_view ? &color : nullptr;
    rendering.pDepthAttachment = &depth;
    d.cmd_begin_rendering(cmd, &rendering);
    set_viewport(cmd, extent);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout, 0, 1, &frame.set,
                            0, nullptr);
  }

  static void set_viewport(VkCommandBuffer cmd, VkExtent2D extent) {
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
  }

  // Binds a mesh's vertex attributes (the skinned ones too when `skinned`) and its indices.
  static void bind_mesh(VkCommandBuffer cmd, const GpuMesh& mesh, bool skinned) {
    const VkBuffer b = mesh.buffer.buffer;
    const VkBuffer buffers[6] = {b, b, b, b, b, b};
    const VkDeviceSize offsets[6] = {mesh.positions, mesh.normals, mesh.uvs,
                                     mesh.colors,    mesh.joints,  mesh.weights};
    vkCmdBindVertexBuffers(cmd, 0, skinned ? 6 : 4, buffers, offsets);
    vkCmdBindIndexBuffer(cmd, b, mesh.indices, VK_INDEX_TYPE_UINT32);
  }

  // Calls draw(first, start, count, variant, lights) for each run of equal (variant, lights,
  // mesh, material) in `order`: instances [start, start + count) of the frame's instance buffer.
  template <class Draw>
  void for_each_run(std::span<const Scene::Instance> instances, Draw&& draw) const {
    for (std::size_t k = 0; k < order.size();) {
      const Scene::Instance& first = instances[order[k]];
      const int variant = variants[order[k]];
      const LightConfig lights = instance_lights[order[k]];
      std::size_t end = k + 1;
      while (end < order.size() && instances[order[end]].mesh == first.mesh &&
             instances[order[end]].material == first.material && variants[order[end]] == variant &&
             instance_lights[order[end]] == lights) {
        ++end;
      }
      draw(first, std::uint32_t(k), std::uint32_t(end - k), variant, lights);
      k = end;
    }
  }

  void bind_material(VkCommandBuffer cmd, const GpuMaterial& material) const {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout, 1, 1,
                            &material.set, 0, nullptr);
    vkCmdPushConstants(cmd, pipeline_layout, kMaterialStages, 0, sizeof(detail::MaterialConstants),
                       &material.constants);
  }

  // The casting instances into the shadow map from the sun (depth only), which then goes back to
  // being read by the main pass's fragment shaders.
  void draw_shadow_pass(VkCommandBuffer cmd, const FrameResources& frame,
                        std::span<const Scene::Instance> instances, FrameStats& stats) {
    // Old contents are cleared: UNDEFINED. The source stage waits for the previous frame's reads.
    detail::transition(
        cmd, shadow_map.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
        VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0,
        VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
        VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    begin_rendering(cmd, frame, shadow_map.extent, shadow_map.view, VK_ATTACHMENT_STORE_OP_STORE);
    int bound = -1;
    for_each_run(instances, [&](const Scene::Instance& first, std::uint32_t start,
                                std::uint32_t count, int variant, LightConfig) {
      const GpuMaterial& material = materials[first.material.index];
      if (!(variant & kVariantCasts)) return;
      const int shadow_variant = kVariantShadowPass | (variant & kVariantSkinned);
      if (shadow_variant != bound) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                          pipeline_for(VK_FORMAT_UNDEFINED, shadow_map.format, shadow_variant));
        bound = shadow_variant;
      }
      bind_material(cmd, material);
      const GpuMesh& mesh = meshes[first.mesh.index];
      bind_mesh(cmd, mesh, (variant & kVariantSkinned) != 0);
      vkCmdDrawIndexed(cmd, mesh.index_count, count, 0, 0, start);
      ++stats.shadow_draw_calls;
      stats.shadow_casters += count;
    });
    d.cmd_end_rendering(cmd);
    detail::transition(
        cmd, shadow_map.image, VK_IMAGE_ASPECT_DEPTH_BIT,
        VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
        VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
  }

  // One instanced draw per run of equal (variant, mesh, material). A shadowed run is drawn with
  // the shadow lookup only inside the screen rectangle where shadows can fall, and without it
  // around that (scissored draws of the same instances): on a CPU device every pixel of a draw
  // pays for the lookup, and a ground chunk reaches far beyond a creature's shadow.
  void draw_geometry(VkCommandBuffer cmd, std::span<const Scene::Instance> instances,
                     const detail::TargetImpl& target, VkExtent2D extent,
                     const glm::mat4& view_projection, FrameStats& stats) {
    const VkFormat color_format = target.color_format(), depth_format = target.depth_format();
    int bound_variant = -1;
    LightConfig bound_lights;
    const VkRect2D full{{0, 0}, extent};
    for_each_run(instances, [&](const Scene::Instance& first, std::uint32_t start,
                                std::uint32_t count, int variant, LightConfig lights) {
      const GpuMesh& mesh = meshes[first.mesh.index];
      bind_material(cmd, materials[first.material.index]);
      bind_mesh(cmd, mesh, (variant & kVariantSkinned) != 0);
      auto draw = [&](int v, const VkRect2D& scissor) {
        if (v != bound_variant || !(lights == bound_lights)) {
          vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                            pipeline_for(color_format, depth_format, v & ~kVariantCasts, lights));
          bound_variant = v;
          bound_lights = lights;
        }
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdDrawIndexed(cmd, mesh.index_count, count, 0, 0, start);
        ++stats.draw_calls;
      };
      stats.instances += count;
      stats.triangles += std::uint64_t(mesh.index_count / 3) * count;
      if (!(variant & kVariantShadowed)) {
        draw(variant, full);
        return;
      }
      glm::vec4 shaded(1.0f, 1.0f, -1.0f, -1.0f), whole = shaded;
      for (std::uint32_t k = start; k < start + count; ++k) {
        shaded = unite(shaded, receiver_rects[order[k]]);
        whole = unite(whole, screen_rect(world_boxes[order[k]], view_projection));
      }
      const VkRect2D outer = pixel_rect(whole, extent);
      const VkRect2D inner = intersect(pixel_rect(shaded, extent), outer);
      const int plain = variant & ~kVariantShadowed;
      if (inner.extent.width == 0 || inner.extent.height == 0) {
        draw(plain, full);
        return;
      }
      draw(variant, inner);
      stats.shadow_receivers += count;
      // The rest of `outer` in up to four bands: above, below, left and right of `inner`.
      const std::int32_t ox1 = outer.offset.x + std::int32_t(outer.extent.width);
      const std::int32_t oy1 = outer.offset.y + std::int32_t(outer.extent.height);
      const std::int32_t ix1 = inner.offset.x + std::int32_t(inner.extent.width);
      const std::int32_t iy1 = inner.offset.y + std::int32_t(inner.extent.height);
      const VkRect2D bands[4] = {band(outer.offset.x, outer.offset.y, ox1, inner.offset.y),
                                 band(outer.offset.x, iy1, ox1, oy1),
                                 band(outer.offset.x, inner.offset.y, inner.offset.x, iy1),
                                 band(ix1, inner.offset.y, ox1, iy1)};
      for (const VkRect2D& b : bands) {
        if (b.extent.width > 0 && b.extent.height > 0) draw(plain, b);
      }
    });
    vkCmdSetScissor(cmd, 0, 1, &full);
  }

  static VkRect2D band(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1) {
    return {{x0, y0}, {std::uint32_t(std::max(0, x1 - x0)), std::uint32_t(std::max(0, y1 - y0))}};
  }
  static VkRect2D intersect(const VkRect2D& a, const VkRect2D& b) {
    return band(std::max(a.offset.x, b.offset.x), std::max(a.offset.y, b.offset.y),
                std::min(a.offset.x + std::int32_t(a.extent.width),
                         b.offset.x + std::int32_t(b.extent.width)),
                std::min(a.offset.y + std::int32_t(a.extent.height),
                         b.offset.y + std::int32_t(b.extent.height)));
  }
  // The pixels an NDC rectangle touches, one pixel wider on each side for rounding, on screen.
  static VkRect2D pixel_rect(const glm::vec4& ndc, VkExtent2D extent) {
    const float w = float(extent.width), h = float(extent.height);
    auto clamp = [](float v, float hi) { return std::int32_t(std::clamp(v, 0.0f, hi)); };
    return band(clamp(std::floor((ndc.x * 0.5f + 0.5f) * w) - 1.0f, w),
                clamp(std::floor((ndc.y * 0.5f + 0.5f) * h) - 1.0f, h),
                clamp(std::ceil((ndc.z * 0.5f + 0.5f) * w) + 1.0f, w),
                clamp(std::ceil((ndc.w * 0.5f + 0.5f) * h) + 1.0f, h));
  }

  void draw_lines(VkCommandBuffer cmd, const FrameResources& frame, std::size_t vertex_count,
                  const detail::TargetImpl& target, FrameStats& stats) {
    if (vertex_count == 0) return;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pipeline_for(target.color_format(), target.depth_format(), kVariantLines));
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &frame.lines.buffer, &zero);
    vkCmdDraw(cmd, std::uint32_t(vertex_count), 1, 0, 0);
    ++stats.draw_calls;
    stats.lines = std::uint32_t(vertex_count / 2);
  }

  // The colour image into the target's final layout, the commands ended and submitted with the
  // target's semaphores and the frame's fence.
  void submit(VkCommandBuffer cmd, const FrameResources& frame, const detail::AcquiredImage& image,
              const detail::TargetImpl& target) {
    detail::transition(
        cmd, image.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
        target.final_layout(), VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, target.final_stage(), target.final_access());
    SKITTER_VK_CHECK(vkEndCommandBuffer(cmd));
    VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    if (image.wait_semaphore) {
      info.waitSemaphoreCount = 1;
      info.pWaitSemaphores = &image.wait_semaphore;
      info.pWaitDstStageMask = &wait_stage;
    }
    info.commandBufferCount = 1;
    info.pCommandBuffers = &cmd;
    if (image.signal_semaphore) {
      info.signalSemaphoreCount = 1;
      info.pSignalSemaphores = &image.signal_semaphore;
    }
    SKITTER_VK_CHECK(vkQueueSubmit(d.queue, 1, &info, frame.fence));
  }
};

Renderer::Renderer(Device& device) : impl_(std::make_unique<Impl>(detail::impl(device))) {
  impl_->create_layouts();
  impl_->create_shaders();
  impl_->create_samplers();
  impl_->create_shadow_map();
  impl_->create_frames();
  TextureData white;
  white.width = white.height = 1;
  white.rgba = {255, 255, 255, 255};
  impl_->white_texture = create_texture(white);
}

Renderer::~Renderer() = default;

MeshHandle Renderer::create_mesh(const MeshData& mesh) {
  mesh.validate();
  Impl& r = *impl_;
  GpuMesh gpu;
  gpu.vertex_count = std::uint32_t(mesh.positions.size());
  gpu.skinned = mesh.is_skinned();
  std::vector<std::uint32_t> generated;
  const std::vector<std::uint32_t>* indices = &mesh.indices;
  if (mesh.indices.empty()) {
    generated.resize(mesh.positions.size());
    for (std::uint32_t i = 0; i < generated.size(); ++i) generated[i] = i;
    indices = &generated;
  }
  gpu.index_count = std::uint32_t(indices->size());

  const std::size_t n = mesh.positions.size();
  VkDeviceSize offset = 0;
  auto place = [&](VkDeviceSize bytes) {
    const VkDeviceSize at = align_up(offset, kStorageAlignment);
    offset = at + bytes;
    return at;
  };
  gpu.positions = place(n * 12);
  gpu.normals = place(n * 12);
  gpu.uvs = place(n * 8);
  gpu.colors = place(n * 16);
  if (gpu.skinned) {
    gpu.joints = place(n * 8);
    gpu.weights = place(n * 16);
  }
  gpu.indices = place(indices->size() * 4);

  std::vector<std::uint8_t> bytes(offset, 0);
  std::memcpy(&bytes[gpu.positions], mesh.positions.data(), n * 12);
  std::memcpy(&bytes[gpu.normals], mesh.normals.data(), n * 12);
  if (!mesh.uvs.empty()) std::memcpy(&bytes[gpu.uvs], mesh.uvs.data(), n * 8);
  if (!mesh.colors.empty()) {
    std::memcpy(&bytes[gpu.colors], mesh.colors.data(), n * 16);
  } else {
    const glm::vec4 white(1.0f);
    for (std::size_t i = 0; i < n; ++i) std::memcpy(&bytes[gpu.colors + i * 16], &white, 16);
  }
  if (gpu.skinned) {
    std::memcpy(&bytes[gpu.joints], mesh.joints.data(), n * 8);
    std::memcpy(&bytes[gpu.weights], mesh.weights.data(), n * 16);
    for (const glm::u16vec4& j : mesh.joints) {
      gpu.joint_count = std::max<std::uint32_t>(
          gpu.joint_count, std::max(std::max(j.x, j.y), std::max(j.z, j.w)) + 1u);
    }
    // A skinned vertex is a weighted mean of its joints' transforms of it, so it lies in the
    // union of each weighted joint's transformed box of the vertices it moves.
    gpu.joint_bounds.resize(gpu.joint_count);
    for (std::size_t v = 0; v < n; ++v) {
      for (int k = 0; k < 4; ++k) {
        if (mesh.weights[v][k] > 0.0f) gpu.joint_bounds[mesh.joints[v][k]].add(mesh.positions[v]);
      }
    }
  }
  for (const glm::vec3& p : mesh.positions) gpu.bounds.add(p);
  std::memcpy(&bytes[gpu.indices], indices->data(), indices->size() * 4);
  gpu.buffer = detail::create_buffer_with_data(r.d, bytes.data(), bytes.size(),
                                               VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                                                   VK_BUFFER_USAGE_INDEX_BUFFER_BIT |
                                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  r.meshes.push_back(gpu);
  return MeshHandle{std::uint32_t(r.meshes.size() - 1)};
}

TextureHandle Renderer::create_texture(const TextureData& texture) {
  texture.validate();
  impl_->textures.push_back(detail::create_texture(impl_->d, texture));
  return TextureHandle{std::uint32_t(impl_->textures.size() - 1)};
}

MaterialHandle Renderer::create_material(const MaterialDesc& material) {
  material.validate();
  Impl& r = *impl_;
  const TextureHandle texture =
      material.base_color_texture.valid() ? material.base_color_texture : r.white_texture;
  if (texture.index >= r.textures.size()) {
    throw Error("Renderer::create_material: unknown texture handle " +
                std::to_string(texture.index));
  }
  GpuMaterial gpu;
  gpu.constants.base_color_factor = material.base_color_factor;
  gpu.constants.specular = glm::vec4(material.specular_color, material.shininess);
  gpu.double_sided = material.double_sided;
  gpu.textured = material.base_color_texture.valid();
  gpu.specular = material.specular_color != glm::vec3(0.0f);
  gpu.gouraud = material.shading == Shading::kGouraud;
  gpu.casts_shadows = material.casts_shadows;
  gpu.draw_order = material.draw_order;
  gpu.set = r.allocate_material_set();
  detail::DescriptorWriter()
      .image(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, r.samplers[int(material.filter)],
             r.textures[texture.index].view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
      .update(r.d.device, gpu.set);
  r.materials.push_back(gpu);
  return MaterialHandle{std::uint32_t(r.materials.size() - 1)};
}

Device::Impl& device_of(Renderer& renderer) {
  return detail::impl(renderer).d;
}

bool Renderer::draw(FrameTarget& target, const Scene& scene) {
  return draw(target, scene, nullptr);
}

bool Renderer::draw(FrameTarget& target, const Scene& scene, ImGuiLayer* overlay) {
  Impl& r = *impl_;
  r.validate(target, scene, overlay);
  stats_ = {};
  FrameResources& frame = r.frames[r.frame_index];
  SKITTER_VK_CHECK(vkWaitForFences(r.d.device, 1, &frame.fence, VK_TRUE, UINT64_MAX));
  detail::TargetImpl& t = detail::impl(target);
  detail::AcquiredImage image;
  if (!t.acquire(r.frame_index, image)) return false;
  SKITTER_VK_CHECK(vkResetFences(r.d.device, 1, &frame.fence));

  const LightConfig lights = r.upload_frame_data(frame, scene);
  r.classify_instances(scene, lights, stats_);
  const bool shadow_pass = r.fit_shadows(frame, scene, lights);
  r.sort_instances(frame, scene.instances());
  VkCommandBuffer cmd = r.begin_commands(frame);
  if (shadow_pass) r.draw_shadow_pass(cmd, frame, scene.instances(), stats_);
  r.begin_main_pass(cmd, frame, image, scene.clear_color);
  r.draw_geometry(cmd, scene.instances(), t, image.extent,
                  scene.camera.projection * scene.camera.view, stats_);
  r.draw_lines(cmd, frame, scene.line_vertices().size(), t, stats_);
  r.d.cmd_end_rendering(cmd);
  if (overlay) detail::impl(*overlay).record(cmd, image, t);
  r.submit(cmd, frame, image, t);
  t.present(image);
  r.frame_index = (r.frame_index + 1) % kFramesInFlight;
  stats_.drawn = true;
  return true;
}

ResourceCounts Renderer::resource_counts() const {
  return {impl_->meshes.size(), impl_->textures.size(), impl_->materials.size()};
}

void Renderer::wait_idle() {
  SKITTER_VK_CHECK(vkDeviceWaitIdle(impl_->d.device));
}

detail::SkinningCapture detail::capture_skinning(Renderer& renderer, MeshHandle handle,
                                                 std::span<const glm::mat4> joint_matrices) {
  Renderer::Impl& r = detail::impl(renderer);
  if (handle.index >= r.meshes.size()) throw Error("capture_skinning: unknown mesh handle");
  const GpuMesh& mesh = r.meshes[handle.index];
  if (!mesh.skinned) throw Error("capture_skinning: the mesh is not skinned");
  if (joint_matrices.size() < mesh.joint_count) {
    throw Error("capture_skinning: mesh uses " + std::to_string(mesh.joint_count) +
                " joints, got " + std::to_string(joint_matrices.size()));
  }
  for (const glm::mat4& joint : joint_matrices) {
    if (!is_affine(joint)) throw Error("capture_skinning: a joint matrix is not affine");
  }
  const VkDeviceSize output_size = VkDeviceSize(mesh.vertex_count) * 2 * sizeof(glm::vec4);
  GpuBuffer joints = GpuBuffer::create(r.d, joint_matrices.size() * kJointRowBytes,
                                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  GpuBuffer output = GpuBuffer::create(r.d, output_size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  write_joint_rows(joint_matrices, joints.mapped);
  VkDescriptorPool pool = VK_NULL_HANDLE;
  SkinningCapture capture;
  try {
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 6};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &size;
    SKITTER_VK_CHECK(vkCreateDescriptorPool(r.d.device, &pool_info, nullptr, &pool));
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &r.capture_layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    SKITTER_VK_CHECK(vkAllocateDescriptorSets(r.d.device, &alloc, &set));
    const VkDeviceSize n = mesh.vertex_count;
    constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    detail::DescriptorWriter()
        .buffer(0, kStorage, joints.buffer)
        .buffer(1, kStorage, mesh.buffer.buffer, mesh.positions, n * 12)
        .buffer(2, kStorage, mesh.buffer.buffer, mesh.normals, n * 12)
        .buffer(3, kStorage, mesh.buffer.buffer, mesh.joints, n * 8)
        .buffer(4, kStorage, mesh.buffer.buffer, mesh.weights, n * 16)
        .buffer(5, kStorage, output.buffer)
        .update(r.d.device, set);
    r.d.submit_and_wait([&](VkCommandBuffer cmd) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r.capture_pipeline);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r.capture_pipeline_layout, 0, 1,
                              &set, 0, nullptr);
      vkCmdPushConstants(cmd, r.capture_pipeline_layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4,
                         &mesh.vertex_count);
      vkCmdDispatch(cmd, (mesh.vertex_count + 63) / 64, 1, 1);
      VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
      barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
      barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0,
                           1, &barrier, 0, nullptr, 0, nullptr);
    });
    const auto* out = static_cast<const glm::vec4*>(output.mapped);
    capture.positions.resize(mesh.vertex_count);
    capture.normals.resize(mesh.vertex_count);
    for (std::uint32_t v = 0; v < mesh.vertex_count; ++v) {
      capture.positions[v] = out[2 * v];
      capture.normals[v] = out[2 * v + 1];
    }
  } catch (...) {
    if (pool) vkDestroyDescriptorPool(r.d.device, pool, nullptr);
    output.destroy(r.d.device);
    joints.destroy(r.d.device);
    throw;
  }
  vkDestroyDescriptorPool(r.d.device, pool, nullptr);
  output.destroy(r.d.device);
  joints.destroy(r.d.device);
  return capture;
}

}  // namespace skitter::render
