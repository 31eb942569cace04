// Where a point lies in the sun's shadow map (vertex shaders). Needs include/frame.glsl first.

// How far the lookup point moves along the normal, in shadow map texels: keeps surfaces that face
// away from the sun at a grazing angle out of their own shadow (acne) without the constant depth
// offset that would detach the shadow from its caster (peter-panning).
const float kNormalOffsetTexels = 1.5;

// The shadow map position of P (unit normal N), moved along N: xy in texels (texel centres at
// integers), z the depth to compare (0..1 over the casters, unclamped). It is affine in P and N,
// so the vertex shader computes it and interpolation gives every pixel its own, sparing each pixel
// the matrix product; the offset then follows the interpolated normal unnormalised, a fraction of
// a texel shorter where the vertex normals differ.
vec3 shadow_coord(vec3 P, vec3 N) {
  vec3 lookup = P + N * (kNormalOffsetTexels * frame.shadow_params.y);
  vec4 clip = frame.shadow_view_projection * vec4(lookup, 1.0);
  return vec3((clip.xy * 0.5 + 0.5) / frame.shadow_params.z - 0.5, clip.z);
}
