#pragma once
// Skinning: joint matrices and the CPU reference skinning that GPU skinning is compared against.
//
// Joint matrix j = global(skin.joints[j]) * inverse_bind_matrices[j]. As the glTF spec requires,
// the transform of the node that references the skinned mesh is ignored: skinned vertices come out
// directly in model (scene) space, so draw them with an identity model matrix.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "skitter/assets/error.hpp"
#include "skitter/assets/model.hpp"

namespace skitter::assets {

// out_joint_matrices.size() must equal skin.joints.size(); global_transforms is indexed like
// Model::nodes (see compute_global_transforms). Throws assets::Error on bad sizes/indices.
void compute_joint_matrices(const Model& model, int skin_index,
                            std::span<const glm::mat4> global_transforms,
                            std::span<glm::mat4> out_joint_matrices);

std::vector<glm::mat4> compute_joint_matrices(const Model& model, int skin_index,
                                              std::span<const glm::mat4> global_transforms);

// CPU reference linear blend skinning of one primitive:
//   M = sum_k weights[k] * joint_matrices[joints[k]]
//   position' = M * (position, 1); normal' = normalize(inverse(transpose(mat3(M))) * normal).
// out_normals may be empty when the primitive has no normals (then it is not written); otherwise
// every output has positions.size() elements. Throws assets::Error when the primitive is
// not skinned, a size is wrong or a joint index is out of range. Allocates nothing.
void skin_vertices_cpu(const Primitive& primitive, std::span<const glm::mat4> joint_matrices,
                       std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals);

}  // namespace skitter::assets
