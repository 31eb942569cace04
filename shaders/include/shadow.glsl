// The sun's shadow map lookup (fragment shader only). Needs include/frame.glsl first.

layout(set = 0, binding = 3) uniform sampler2DShadow shadow_map;

// How far the lookup point moves along the normal, in shadow map texels: keeps surfaces that face
// away from the sun at a grazing angle out of their own shadow (acne) without the constant depth
// offset that would detach the shadow from its caster (peter-panning).
const float kNormalOffsetTexels = 1.5;

// The fraction of the sun that reaches P (unit normal N): 1 lit, 0 in shadow. Percentage-closer
// filtering over 4 x 4 texels: the mean of three by three bilinearly weighted depth comparisons a
// texel apart, which is weights (1 - f, 1, 1, f) / 3 on the four texel columns (and rows) around
// the point, f its fraction past the texel centre. Four gathers of four comparisons each (no
// device here filters depth comparisons linearly, lavapipe included).
float shadow_factor(vec3 P, vec3 N) {
  vec3 lookup = P + N * (kNormalOffsetTexels * frame.shadow_params.y);
  vec4 clip = frame.shadow_view_projection * vec4(lookup, 1.0);
  vec2 uv = clip.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;  // no caster
  // Past the far end of the map is behind every caster: compare against the far end (1).
  float depth = clamp(clip.z, 0.0, 1.0);
  float texel = frame.shadow_params.z;
  vec2 st = uv / texel - 0.5;  // in texels, texel centres at integers
  vec2 b = floor(st);
  vec2 f = st - b;
  vec4 wx = vec4(1.0 - f.x, 1.0, 1.0, f.x);  // columns b-1, b, b+1, b+2
  vec4 wy = vec4(1.0 - f.y, 1.0, 1.0, f.y);
  float lit = 0.0;
  for (int by = 0; by < 2; ++by) {
    for (int bx = 0; bx < 2; ++bx) {
      // The 2 x 2 block from texel (b.x - 1 + 2 bx, b.y - 1 + 2 by): gather at its centre corner.
      // Gather order: (x0, y1), (x1, y1), (x1, y0), (x0, y0).
      vec2 corner = (b + vec2(2 * bx, 2 * by)) * texel;
      vec4 g = textureGather(shadow_map, corner, depth);
      float x0 = wx[2 * bx], x1 = wx[2 * bx + 1], y0 = wy[2 * by], y1 = wy[2 * by + 1];
      lit += g.x * x0 * y1 + g.y * x1 * y1 + g.z * x1 * y0 + g.w * x0 * y0;
    }
  }
  return lit / 9.0;
}
