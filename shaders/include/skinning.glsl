// Linear blend skinning, shared by the skinned vertex shader and the skinning capture compute shader
// so that the capture checks exactly what the vertex shader runs.

// Joint matrices are affine: the buffer holds only their top three rows, three vec4 per joint
// (12 floats instead of 16; the loads dominate skinning on a CPU driver). `joint_row_at(i)` reads
// vec4 number i of that buffer and is defined by the including shader.
void add_joint_rows(inout vec4 r0, inout vec4 r1, inout vec4 r2, uint joint, float weight) {
  r0 += weight * joint_row_at(3u * joint);
  r1 += weight * joint_row_at(3u * joint + 1u);
  r2 += weight * joint_row_at(3u * joint + 2u);
}

// The blended skin matrix: sum of weight_i * joint_matrix[joint_i]. The weights are used as given
// (normalised at load).
mat4 skin_matrix(uvec4 joints, vec4 weights, uint joint_offset) {
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
  add_joint_rows(r0, r1, r2, joint_offset + joints.x, weights.x);
  add_joint_rows(r0, r1, r2, joint_offset + joints.y, weights.y);
  add_joint_rows(r0, r1, r2, joint_offset + joints.z, weights.z);
  add_joint_rows(r0, r1, r2, joint_offset + joints.w, weights.w);
  return transpose(mat4(r0, r1, r2, vec4(0.0, 0.0, 0.0, 1.0)));
}

// Normals go through the inverse transpose so they stay perpendicular under non-uniform scale.
// The cofactor matrix is det * inverse transpose; multiplied by sign(det) it points the same way
// (the caller normalises) and, unlike inverse(), stays finite for a singular (zero-scale) matrix.
vec3 skin_normal(mat4 skin, vec3 normal) {
  vec3 a = skin[0].xyz, b = skin[1].xyz, c = skin[2].xyz;
  mat3 cofactor = mat3(cross(b, c), cross(c, a), cross(a, b));
  float det = dot(a, cross(b, c));
  return (det < 0.0 ? -1.0 : 1.0) * (cofactor * normal);
}
