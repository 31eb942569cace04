// Linear blend skinning, shared by the skinned vertex shader and the skinning capture compute shader
// so that the capture checks exactly what the vertex shader runs.

// The blended skin matrix: sum of weight_i * joint_matrix[joint_i]. The weights are used as given
// (normalised at load); the matrices come from `joint_matrix_at`, defined by the including shader.
mat4 skin_matrix(uvec4 joints, vec4 weights, uint joint_offset) {
  return weights.x * joint_matrix_at(joint_offset + joints.x) +
         weights.y * joint_matrix_at(joint_offset + joints.y) +
         weights.z * joint_matrix_at(joint_offset + joints.z) +
         weights.w * joint_matrix_at(joint_offset + joints.w);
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
