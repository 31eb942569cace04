#version 450
#extension GL_GOOGLE_include_directive : require
// Runs the vertex shader's skinning function on a mesh and writes the skinned positions and
// normals (model space, before the instance transform), so tests can compare GPU skinning with a
// CPU reference.
layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer JointRows { vec4 joint_rows[]; };
vec4 joint_row_at(uint index) { return joint_rows[index]; }
#include "include/skinning.glsl"

layout(std430, set = 0, binding = 1) readonly buffer Positions { float positions[]; };
layout(std430, set = 0, binding = 2) readonly buffer Normals { float normals[]; };
layout(std430, set = 0, binding = 3) readonly buffer Joints { uint joints_packed[]; };  // 2 x u16 per uint
layout(std430, set = 0, binding = 4) readonly buffer Weights { vec4 weights[]; };
layout(std430, set = 0, binding = 5) writeonly buffer Output { vec4 skinned[]; };  // position, normal

layout(push_constant) uniform Constants { uint vertex_count; } constants;

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= constants.vertex_count) return;
  uint lo = joints_packed[2 * v], hi = joints_packed[2 * v + 1];
  uvec4 joints = uvec4(lo & 0xffffu, lo >> 16, hi & 0xffffu, hi >> 16);
  mat4 skin = skin_matrix(joints, weights[v], 0u);
  vec3 p = vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
  vec3 n = vec3(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
  skinned[2 * v] = skin * vec4(p, 1.0);
  skinned[2 * v + 1] = vec4(skin_normal(skin, n), 0.0);
}
