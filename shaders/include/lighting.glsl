// The light sum of include/../mesh.frag, shared by the fragment shader (Phong: per pixel) and the
// vertex shaders (Gouraud: per vertex), so both shading modes evaluate the same formula. Needs
// include/frame.glsl first.

// Specialisation constants: the renderer gives every stage of a mesh pipeline the same list.
// kLightTypes holds the scene's light types, two bits per slot of frame.lights (0: no light, else
// kLight* + 1): one pipeline per light configuration. With the slot and its type constant, each
// light's data is a constant-offset uniform load and only its own type's code runs; a CPU device
// would otherwise run every type's code for every pixel and gather the light data lane by lane
// (the terrain-only benchmark frame went from about 38 to 21 ms on lavapipe).
layout(constant_id = 0) const uint kLightTypes = 0u;
// Whether the material has a base-colour texture; without one the fetch of the bound white
// texture is left out.
layout(constant_id = 1) const bool kTextured = true;
// Whether the material's specular colour is non-zero; without one the specular term is left out.
layout(constant_id = 2) const bool kSpecular = true;
// The slot of the light whose term the shadow map darkens (the scene's first directional light),
// or -1 for none.
layout(constant_id = 3) const int kShadowSlot = -1;
// Gouraud: the vertex shader sums the lights and the fragment shader interpolates the sums.
layout(constant_id = 4) const bool kGouraud = false;
// The depth-only shadow pass: the vertex shader projects into the shadow map.
layout(constant_id = 5) const bool kShadowPass = false;
// A double-sided material: Gouraud lights the side facing the eye (as gl_FrontFacing does per
// pixel for Phong).
layout(constant_id = 6) const bool kDoubleSided = false;
// Whether the draw can reach into the scene's fog: an instance wholly nearer than the fog's start
// keeps its colour (f = 1), so its pixels need not compute the distance.
layout(constant_id = 7) const bool kFog = true;

layout(push_constant) uniform MaterialConstants {
  vec4 base_color_factor;
  vec4 specular;  // rgb: specular colour Ks (0 turns specular off); a: Blinn-Phong shininess
} material;

// sum_i C_i * max(N.L_i, 0) and the Blinn-Phong sum_i C_i * max(N.H_i, 0)^shininess (N.L_i > 0).
struct LightSum {
  vec3 diffuse;
  vec3 specular;
};

// Adds light `slot` seen from point P with unit normal N and unit eye direction V: the shadowed
// light (kShadowSlot) into `sun`, every other one into `rest`.
void add_light(int slot, vec3 P, vec3 N, vec3 V, inout LightSum rest, inout LightSum sun) {
  int type = int((kLightTypes >> uint(2 * slot)) & 3u) - 1;
  if (type < 0) return;
  Light light = frame.lights[slot];
  vec3 L;
  vec3 C = light.color.rgb;
  if (type == kLightDirectional) {
    L = -light.direction_exponent.xyz;
  } else {
    vec3 to_light = light.position.xyz - P;
    float d = length(to_light);
    L = to_light / max(d, 1e-12);
    vec3 k = light.attenuation.xyz;
    // The range window clamp(1 - (d/r)^4, 0, 1)^2; w = 1/r, 0 for an unlimited light (window 1).
    float r2 = d * light.attenuation.w;
    r2 *= r2;
    float window = clamp(1.0 - r2 * r2, 0.0, 1.0);
    C *= window * window / (k.x + k.y * d + k.z * d * d);
    if (type == kLightSpot) {
      // max(-R.L, 0)^p; nothing reaches past 90 degrees from the axis, also for p = 0.
      float cos_axis = dot(-light.direction_exponent.xyz, L);
      C *= cos_axis > 0.0 ? pow(cos_axis, light.direction_exponent.w) : 0.0;
    }
  }
  float n_dot_l = max(dot(N, L), 0.0);
  vec3 diffuse = C * n_dot_l;
  vec3 specular = vec3(0.0);
  if (kSpecular && n_dot_l > 0.0) {
    vec3 H = normalize(L + V);
    specular = C * pow(max(dot(N, H), 0.0), material.specular.a);
  }
  if (slot == kShadowSlot) {
    sun.diffuse += diffuse;
    sun.specular += specular;
  } else {
    rest.diffuse += diffuse;
    rest.specular += specular;
  }
}

void light_sums(vec3 P, vec3 N, vec3 V, out LightSum rest, out LightSum sun) {
  rest = LightSum(vec3(0.0), vec3(0.0));
  sun = LightSum(vec3(0.0), vec3(0.0));
  // One call per slot with a literal index, not a loop: the driver need not unroll anything for
  // the slot to be constant. Empty slots fold away.
#define SKITTER_ADD_LIGHT(slot) add_light(slot, P, N, V, rest, sun)
  SKITTER_ADD_LIGHT(0); SKITTER_ADD_LIGHT(1); SKITTER_ADD_LIGHT(2); SKITTER_ADD_LIGHT(3);
  SKITTER_ADD_LIGHT(4); SKITTER_ADD_LIGHT(5); SKITTER_ADD_LIGHT(6); SKITTER_ADD_LIGHT(7);
  SKITTER_ADD_LIGHT(8); SKITTER_ADD_LIGHT(9); SKITTER_ADD_LIGHT(10); SKITTER_ADD_LIGHT(11);
  SKITTER_ADD_LIGHT(12); SKITTER_ADD_LIGHT(13); SKITTER_ADD_LIGHT(14); SKITTER_ADD_LIGHT(15);
#undef SKITTER_ADD_LIGHT
}
