#pragma once
// C++ mirrors of the shader blocks in shaders/include/frame.glsl (std140 uniform, std430 storage).
// The static_asserts pin the sizes and offsets the GLSL rules give.

#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace skitter::render::detail {

constexpr int kMaxLights = 16;

struct GpuLight {
  glm::vec4 position;
  glm::vec4 direction_exponent;
  glm::vec4 color;
  glm::vec4 attenuation;  // x: kc, y: kl, z: kq; w: 1 / range (0: unlimited)
};
static_assert(sizeof(GpuLight) == 64);

struct FrameUniforms {
  glm::mat4 view;
  glm::mat4 projection;
  glm::vec4 camera_position;
  glm::vec4 ambient;
  glm::vec4 fog_color;
  glm::vec4 fog_range;
  glm::mat4 shadow_view_projection;
  glm::vec4 shadow_params;  // x: shadow map drawn this frame; y: texel in metres; z: texel in uv
  GpuLight lights[kMaxLights];  // how many and of which types: the shader's kLightTypes
};
static_assert(offsetof(FrameUniforms, camera_position) == 128);
static_assert(offsetof(FrameUniforms, shadow_view_projection) == 192);
static_assert(offsetof(FrameUniforms, lights) == 272);
static_assert(sizeof(FrameUniforms) == 272 + 64 * kMaxLights);

struct GpuInstance {
  glm::mat4 model;
  glm::mat4 normal_matrix;
  glm::uvec4 joint_offset;
};
static_assert(sizeof(GpuInstance) == 144);

struct MaterialConstants {
  glm::vec4 base_color_factor;
  glm::vec4 specular;
};
static_assert(sizeof(MaterialConstants) == 32);  // push constants: 128 bytes on lavapipe

}  // namespace skitter::render::detail
