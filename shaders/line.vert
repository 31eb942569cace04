#version 450
#extension GL_GOOGLE_include_directive : require
#include "include/frame.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 out_color;

void main() {
  out_color = in_color;
  gl_Position = frame.projection * frame.view * vec4(in_position, 1.0);
}
