#version 450
#extension GL_GOOGLE_include_directive : require
#include "include/frame.glsl"

layout(set = 1, binding = 0) uniform sampler2D base_color_texture;

layout(push_constant) uniform MaterialConstants {
  vec4 base_color_factor;
  vec4 specular;  // rgb: specular colour Ks (0 turns specular off); a: Blinn-Phong shininess
} material;

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_world_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_color;

layout(location = 0) out vec4 out_color;

// The scene's light types as a specialisation constant, two bits per slot of frame.lights (0: no
// light, else kLight* + 1): the renderer builds one pipeline per light configuration. With the
// slot and its type constant, each light's data is a constant-offset uniform load and only its
// own type's code runs; a CPU device would otherwise run every type's code for every pixel and
// gather the light data lane by lane (the terrain-only benchmark frame went from about 38 to
// 21 ms on lavapipe).
layout(constant_id = 0) const uint kLightTypes = 0u;
// Whether the material has a base-colour texture; without one the fetch of the bound white
// texture is left out.
layout(constant_id = 1) const bool kTextured = true;
// Whether the material's specular colour is non-zero; without one the specular term is left out.
layout(constant_id = 2) const bool kSpecular = true;

void add_light(int slot, vec3 N, vec3 V, inout vec3 light_sum, inout vec3 specular_sum) {
  int type = int((kLightTypes >> uint(2 * slot)) & 3u) - 1;
  if (type < 0) return;
  Light light = frame.lights[slot];
  vec3 L;
  vec3 C = light.color.rgb;
  if (type == kLightDirectional) {
    L = -light.direction_exponent.xyz;
  } else {
    vec3 to_light = light.position.xyz - in_world_position;
    float d = length(to_light);
    L = to_light / max(d, 1e-12);
    vec3 k = light.attenuation.xyz;
    C /= (k.x + k.y * d + k.z * d * d);
    if (type == kLightSpot) {
      // max(-R.L, 0)^p; nothing reaches past 90 degrees from the axis, also for p = 0.
      float cos_axis = dot(-light.direction_exponent.xyz, L);
      C *= cos_axis > 0.0 ? pow(cos_axis, light.direction_exponent.w) : 0.0;
    }
  }
  float n_dot_l = max(dot(N, L), 0.0);
  light_sum += C * n_dot_l;
  if (kSpecular && n_dot_l > 0.0) {
    vec3 H = normalize(L + V);
    specular_sum += C * pow(max(dot(N, H), 0.0), material.specular.a);
  }
}

void main() {
  // Diffuse colour D: the material factor modulated by the texture and the vertex colour.
  vec4 base = material.base_color_factor * in_color;
  if (kTextured) base *= texture(base_color_texture, in_uv);
  vec3 D = base.rgb;
  vec3 N = normalize(in_world_normal);
  if (!gl_FrontFacing) N = -N;  // double-sided materials light their back faces too
  vec3 V = normalize(frame.camera_position.xyz - in_world_position);

  // K_diffuse = D*A + D * sum_i C_i * max(N.L_i, 0), plus Blinn-Phong specular per light.
  vec3 light_sum = vec3(0.0);
  vec3 specular_sum = vec3(0.0);
  // One call per slot with a literal index, not a loop: the driver need not unroll anything for
  // the slot to be constant. Empty slots fold away.
#define SKITTER_ADD_LIGHT(slot) add_light(slot, N, V, light_sum, specular_sum)
  SKITTER_ADD_LIGHT(0); SKITTER_ADD_LIGHT(1); SKITTER_ADD_LIGHT(2); SKITTER_ADD_LIGHT(3);
  SKITTER_ADD_LIGHT(4); SKITTER_ADD_LIGHT(5); SKITTER_ADD_LIGHT(6); SKITTER_ADD_LIGHT(7);
  SKITTER_ADD_LIGHT(8); SKITTER_ADD_LIGHT(9); SKITTER_ADD_LIGHT(10); SKITTER_ADD_LIGHT(11);
  SKITTER_ADD_LIGHT(12); SKITTER_ADD_LIGHT(13); SKITTER_ADD_LIGHT(14); SKITTER_ADD_LIGHT(15);
#undef SKITTER_ADD_LIGHT
  vec3 color = D * frame.ambient.rgb + D * light_sum + material.specular.rgb * specular_sum;

  // Linear distance fog: f = 1 up to the start distance, 0 from the end distance on.
  if (frame.fog_color.a > 0.0) {
    float distance_to_eye = length(frame.camera_position.xyz - in_world_position);
    float f = clamp((frame.fog_range.y - distance_to_eye) / (frame.fog_range.y - frame.fog_range.x),
                    0.0, 1.0);
    color = mix(frame.fog_color.rgb, color, f);
  }
  out_color = vec4(color, base.a);
}
