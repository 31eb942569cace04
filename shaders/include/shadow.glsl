// The sun's shadow map lookup (fragment shader only). Needs include/frame.glsl and
// include/shadow_coord.glsl first.

layout(set = 0, binding = 3) uniform sampler2DShadow shadow_map;

// The fraction of the sun that reaches a point, from its shadow_coord (interpolated from the
// vertices): 1 lit, 0 in shadow. Percentage-closer filtering over the 2 x 2 texels around the
// point: their four depth comparisons (one gather) weighted bilinearly, so an edge ramps over a
// texel instead of stepping. No device here filters depth comparisons linearly (lavapipe
// included), and on a CPU device every gather is paid by every pixel of a receiving draw (both
// sides of a branch run), so one it is: wider kernels cost about 10 ms a 1280 x 720 frame per
// extra gather on lavapipe.
float shadow_factor(vec3 coord) {
  // Past the far end of the map is behind every caster: compare against the far end (1). Outside
  // the map the border (far end) leaves the point lit.
  float depth = clamp(coord.z, 0.0, 1.0);
  vec2 b = floor(coord.xy);
  vec2 f = coord.xy - b;
  // The 2 x 2 block from texel b: gathered at its centre corner, in the order (x0, y1), (x1, y1),
  // (x1, y0), (x0, y0).
  vec4 g = textureGather(shadow_map, (b + 1.0) * frame.shadow_params.z, depth);
  return mix(mix(g.w, g.z, f.x), mix(g.x, g.y, f.x), f.y);
}
