#version 450
#extension GL_GOOGLE_include_directive : require
#include "include/frame.glsl"
#include "include/lighting.glsl"
#include "include/shadow_coord.glsl"
#include "include/mesh_vertex.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_color;

void main() {
  Instance instance = instances[gl_InstanceIndex];
  emit_vertex(instance.model * vec4(in_position, 1.0), mat3(instance.normal_matrix) * in_normal,
              in_uv, in_color);
}
