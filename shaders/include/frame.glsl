// The per-frame uniform block and per-instance storage, shared by every mesh shader. Layouts mirror
// engine/render/src/gpu_layout.hpp (std140 / std430); change both together.

const int kLightDirectional = 0;
const int kLightPoint = 1;
const int kLightSpot = 2;
const int kMaxLights = 16;

struct Light {
  vec4 position;            // xyz: position (point, spot); the type is in mesh.frag's kLightTypes
  vec4 direction_exponent;  // xyz: direction the light travels (directional, spot); w: spot exponent p
  vec4 color;               // rgb: C0
  vec4 attenuation;         // x: kc, y: kl, z: kq; w: 1 / range (0: unlimited)
};

layout(std140, set = 0, binding = 0) uniform FrameUniforms {
  mat4 view;
  mat4 projection;
  vec4 camera_position;  // xyz
  vec4 ambient;          // rgb: A
  vec4 fog_color;        // rgb; a: 1 when fog is on
  vec4 fog_range;        // x: start distance, y: end distance
  mat4 shadow_view_projection;  // world -> the sun's shadow map clip space (xy -1..1, depth 0..1)
  vec4 shadow_params;  // x: 1 when this frame has a shadow map; y: its texel in metres; z: in uv
  Light lights[kMaxLights];  // how many and of which types: mesh.frag's kLightTypes
} frame;

struct Instance {
  mat4 model;
  mat4 normal_matrix;  // inverse transpose of the model matrix's upper 3x3, in a mat4 for layout
  uvec4 joint_offset;  // x: first joint matrix of this instance in the joint buffer
};

layout(std430, set = 0, binding = 1) readonly buffer Instances {
  Instance instances[];
};
