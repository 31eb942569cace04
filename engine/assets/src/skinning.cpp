#include "skitter/assets/skinning.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "skitter/assets/error.hpp"

namespace skitter::assets {

void compute_joint_matrices(const Model& model, int skin_index,
                            std::span<const glm::mat4> global_transforms,
                            std::span<glm::mat4> out_joint_matrices) {
  if (skin_index < 0 || static_cast<std::size_t>(skin_index) >= model.skins.size())
    throw Error("compute_joint_matrices: skin " + std::to_string(skin_index) + " does not exist");
  const Skin& skin = model.skins[static_cast<std::size_t>(skin_index)];
  if (global_transforms.size() != model.nodes.size() ||
      out_joint_matrices.size() != skin.joints.size() ||
      skin.inverse_bind_matrices.size() != skin.joints.size())
    throw Error("compute_joint_matrices: expected " + std::to_string(model.nodes.size()) +
                " global transforms and " + std::to_string(skin.joints.size()) + " outputs");
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    const int node = skin.joints[j];
    if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size())
      throw Error("compute_joint_matrices: joint node out of range");
    out_joint_matrices[j] =
        global_transforms[static_cast<std::size_t>(node)] * skin.inverse_bind_matrices[j];
  }
}

std::vector<glm::mat4> compute_joint_matrices(const Model& model, int skin_index,
                                              std::span<const glm::mat4> global_transforms) {
  if (skin_index < 0 || static_cast<std::size_t>(skin_index) >= model.skins.size())
    throw Error("compute_joint_matrices: skin " + std::to_string(skin_index) + " does not exist");
  std::vector<glm::mat4> out(model.skins[static_cast<std::size_t>(skin_index)].joints.size());
  compute_joint_matrices(model, skin_index, global_transforms, out);
  return out;
}

void skin_vertices_cpu(const Primitive& primitive, std::span<const glm::mat4> joint_matrices,
                       std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals) {
  const std::size_t n = primitive.positions.size();
  if (!primitive.is_skinned() || primitive.joints.size() != n || primitive.weights.size() != n)
    throw Error("skin_vertices_cpu: the primitive has no JOINTS_0/WEIGHTS_0");
  if (out_positions.size() != n)
    throw Error("skin_vertices_cpu: out_positions needs " + std::to_string(n) + " elements");
  const bool with_normals = !out_normals.empty();
  if (with_normals && (primitive.normals.size() != n || out_normals.size() != n))
    throw Error("skin_vertices_cpu: out_normals needs " + std::to_string(n) +
                " elements and the primitive normals");
  for (std::size_t i = 0; i < n; ++i) {
    glm::mat4 blended(0.0f);
    for (int k = 0; k < 4; ++k) {
      const float w = primitive.weights[i][k];
      if (w == 0.0f) continue;
      const std::size_t joint = primitive.joints[i][k];
      if (joint >= joint_matrices.size())
        throw Error("skin_vertices_cpu: vertex " + std::to_string(i) + " uses joint " +
                    std::to_string(joint) + " of " + std::to_string(joint_matrices.size()));
      blended += w * joint_matrices[joint];
    }
    out_positions[i] = glm::vec3(blended * glm::vec4(primitive.positions[i], 1.0f));
    if (with_normals) {
      // Normals use the inverse transpose, so non-uniform scale in a joint keeps them
      // perpendicular.
      const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(blended)));
      const glm::vec3 nrm = normal_matrix * primitive.normals[i];
      const float len = glm::length(nrm);
      out_normals[i] = len > 1e-20f && std::isfinite(len) ? nrm / len : primitive.normals[i];
    }
  }
}

}  // namespace skitter::assets
