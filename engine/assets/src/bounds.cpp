#include "skitter/assets/bounds.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "skitter/assets/error.hpp"
#include "skitter/assets/skinning.hpp"

namespace skitter::assets {

void Aabb::extend(const glm::vec3& point) {
  if (empty) {
    min = max = point;
    empty = false;
    return;
  }
  min = glm::min(min, point);
  max = glm::max(max, point);
}

Aabb compute_bounds(const Model& model, int scene_index,
                    std::span<const glm::mat4> global_transforms) {
  if (scene_index < 0 || static_cast<std::size_t>(scene_index) >= model.scenes.size())
    throw Error("compute_bounds: scene " + std::to_string(scene_index) + " does not exist");
  if (global_transforms.size() != model.nodes.size())
    throw Error("compute_bounds: expected " + std::to_string(model.nodes.size()) +
                " global transforms");
  Aabb box;
  std::vector<glm::mat4> joints;
  std::vector<glm::vec3> skinned;
  for (const int node_index : model.scenes[static_cast<std::size_t>(scene_index)].node_order) {
    const Node& node = model.nodes[static_cast<std::size_t>(node_index)];
    if (node.mesh < 0) continue;
    const bool has_skin = node.skin >= 0;
    if (has_skin) joints = compute_joint_matrices(model, node.skin, global_transforms);
    const glm::mat4& global = global_transforms[static_cast<std::size_t>(node_index)];
    for (const Primitive& p : model.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
      if (has_skin && p.is_skinned()) {
        // Skinned vertices are in model space already: the node's own transform is ignored.
        skinned.resize(p.positions.size());
        skin_vertices_cpu(p, joints, skinned, {});
        for (const glm::vec3& v : skinned) box.extend(v);
      } else {
        for (const glm::vec3& v : p.positions) box.extend(glm::vec3(global * glm::vec4(v, 1.0f)));
      }
    }
  }
  return box;
}

}  // namespace skitter::assets
