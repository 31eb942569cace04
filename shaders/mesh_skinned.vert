#version 450
#extension GL_GOOGLE_include_directive : require
#include "include/frame.glsl"
#include "include/lighting.glsl"
#include "include/shadow_coord.glsl"
#include "include/mesh_vertex.glsl"

layout(std430, set = 0, binding = 2) readonly buffer JointRows {
  vec4 joint_rows[];  // three rows per joint matrix
};
vec4 joint_row_at(uint index) { return joint_rows[index]; }
#include "include/skinning.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_color;
layout(location = 4) in uvec4 in_joints;
layout(location = 5) in vec4 in_weights;

void main() {
  Instance instance = instances[gl_InstanceIndex];
  mat4 skin = skin_matrix(in_joints, in_weights, instance.joint_offset.x);
  emit_vertex(instance.model * (skin * vec4(in_position, 1.0)),
              mat3(instance.normal_matrix) * skin_normal(skin, in_normal), in_uv, in_color);
}
