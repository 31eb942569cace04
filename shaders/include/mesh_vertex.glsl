// What both mesh vertex shaders (static and skinned) write once they have the world position and
// normal: the interpolants, the clip position (the camera's, or the sun's in the shadow pass) and,
// for Gouraud, the light sums at the vertex; where it receives the sun's shadow, its shadow map
// position. Needs include/frame.glsl, include/lighting.glsl and include/shadow_coord.glsl.

layout(location = 0) out vec3 out_world_position;
layout(location = 1) out vec3 out_world_normal;
layout(location = 2) out vec2 out_uv;
layout(location = 3) out vec4 out_color;
// Gouraud's per-vertex light sums (zero for Phong): the sun's apart, so the fragment shader can
// shadow it per pixel.
layout(location = 4) out vec3 out_rest_diffuse;
layout(location = 5) out vec3 out_rest_specular;
layout(location = 6) out vec3 out_sun_diffuse;
layout(location = 7) out vec3 out_sun_specular;
// The shadow map position (include/shadow_coord.glsl) where this draw receives the sun's shadow.
layout(location = 8) out vec3 out_shadow_coord;

void emit_vertex(vec4 world, vec3 normal, vec2 uv, vec4 color) {
  out_world_position = world.xyz;
  out_world_normal = normal;
  out_uv = uv;
  out_color = color;
  LightSum rest = LightSum(vec3(0.0), vec3(0.0));
  LightSum sun = LightSum(vec3(0.0), vec3(0.0));
  out_shadow_coord = vec3(0.0);
  if (kShadowPass) {
    gl_Position = frame.shadow_view_projection * world;
  } else {
    gl_Position = frame.projection * frame.view * world;
    vec3 N = normalize(normal);
    vec3 V = normalize(frame.camera_position.xyz - world.xyz);
    // A double-sided surface seen from behind is lit, and offset, along its back normal.
    if (kDoubleSided && dot(N, V) < 0.0) N = -N;
    if (kGouraud) light_sums(world.xyz, N, V, rest, sun);
    if (kShadowSlot >= 0) out_shadow_coord = shadow_coord(world.xyz, N);
  }
  out_rest_diffuse = rest.diffuse;
  out_rest_specular = rest.specular;
  out_sun_diffuse = sun.diffuse;
  out_sun_specular = sun.specular;
}
