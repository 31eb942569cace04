#version 450
#extension GL_GOOGLE_include_directive : require
#include "include/frame.glsl"
#include "include/lighting.glsl"
#include "include/shadow_coord.glsl"
#include "include/shadow.glsl"

layout(set = 1, binding = 0) uniform sampler2D base_color_texture;

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_world_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_color;
layout(location = 4) in vec3 in_rest_diffuse;  // Gouraud only: the vertex shader's light sums
layout(location = 5) in vec3 in_rest_specular;
layout(location = 6) in vec3 in_sun_diffuse;
layout(location = 7) in vec3 in_sun_specular;
layout(location = 8) in vec3 in_shadow_coord;

layout(location = 0) out vec4 out_color;

void main() {
  // Diffuse colour D: the material factor modulated by the texture and the vertex colour.
  vec4 base = material.base_color_factor * in_color;
  if (kTextured) base *= texture(base_color_texture, in_uv);
  vec3 D = base.rgb;
  vec3 N = normalize(in_world_normal);
  if (!gl_FrontFacing) N = -N;  // double-sided materials light their back faces too

  // K = D*A + D * sum_i C_i * max(N.L_i, 0) + Ks * Blinn-Phong sum; per pixel (Phong) or
  // interpolated from the vertices (Gouraud).
  LightSum rest, sun;
  if (kGouraud) {
    rest = LightSum(in_rest_diffuse, in_rest_specular);
    sun = LightSum(in_sun_diffuse, in_sun_specular);
  } else {
    vec3 V = normalize(frame.camera_position.xyz - in_world_position);
    light_sums(in_world_position, N, V, rest, sun);
  }
  // The shadow darkens the sun's term per pixel in both modes; unlit by the sun, no lookup.
  float lit = 1.0;
  if (kShadowSlot >= 0 && frame.shadow_params.x > 0.0 && sun.diffuse != vec3(0.0)) {
    lit = shadow_factor(in_shadow_coord);
  }
  vec3 color = D * frame.ambient.rgb + D * (rest.diffuse + lit * sun.diffuse);
  // Without specular the Gouraud specular sums are not even interpolated.
  if (kSpecular) color += material.specular.rgb * (rest.specular + lit * sun.specular);

  // Linear distance fog: f = 1 up to the start distance, 0 from the end distance on.
  if (kFog && frame.fog_color.a > 0.0) {
    float distance_to_eye = length(frame.camera_position.xyz - in_world_position);
    float f = clamp((frame.fog_range.y - distance_to_eye) / (frame.fog_range.y - frame.fog_range.x),
                    0.0, 1.0);
    color = mix(frame.fog_color.rgb, color, f);
  }
  out_color = vec4(color, base.a);
}
