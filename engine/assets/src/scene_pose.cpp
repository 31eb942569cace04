#include "skitter/assets/scene_pose.hpp"

#include <stdexcept>
#include <string>

#include "skitter/assets/error.hpp"

namespace skitter::assets {

Pose make_rest_pose(const Model& model) {
  Pose pose;
  pose.local.reserve(model.nodes.size());
  for (const Node& node : model.nodes) pose.local.push_back(node.trs);
  return pose;
}

glm::mat4 local_matrix(const Model& model, const Pose& pose, int node_index) {
  if (node_index < 0 || static_cast<std::size_t>(node_index) >= model.nodes.size() ||
      pose.local.size() != model.nodes.size())
    throw Error("local_matrix: node index " + std::to_string(node_index) + " or pose size " +
                std::to_string(pose.local.size()) + " does not fit the model");
  const Node& node = model.nodes[static_cast<std::size_t>(node_index)];
  return node.has_matrix ? node.matrix
                         : pose.local[static_cast<std::size_t>(node_index)].to_matrix();
}

void order_scene_nodes(Model& model) {
  const std::size_t n = model.nodes.size();
  std::vector<int> stack;
  for (Scene& scene : model.scenes) {
    scene.node_order.clear();
    std::vector<bool> seen(n, false);
    for (auto it = scene.root_nodes.rbegin(); it != scene.root_nodes.rend(); ++it)
      stack.push_back(*it);
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      if (node < 0 || static_cast<std::size_t>(node) >= n || seen[static_cast<std::size_t>(node)])
        throw Error("order_scene_nodes: node " + std::to_string(node) +
                    " is out of range or reached twice");
      seen[static_cast<std::size_t>(node)] = true;
      scene.node_order.push_back(node);
      const auto& children = model.nodes[static_cast<std::size_t>(node)].children;
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
    }
  }
}

void compute_global_transforms(const Model& model, int scene_index, const Pose& pose,
                               std::span<glm::mat4> out_global) {
  if (scene_index < 0 || static_cast<std::size_t>(scene_index) >= model.scenes.size())
    throw Error("compute_global_transforms: scene " + std::to_string(scene_index) +
                " does not exist");
  if (pose.local.size() != model.nodes.size() || out_global.size() != model.nodes.size())
    throw Error("compute_global_transforms: pose and output need " +
                std::to_string(model.nodes.size()) + " entries");
  for (auto& m : out_global) m = glm::mat4(1.0f);
  // node_order lists parents before children, so one linear pass suffices (as in ozz's
  // local-to-model job).
  for (const int node : model.scenes[static_cast<std::size_t>(scene_index)].node_order) {
    const int parent = model.nodes[static_cast<std::size_t>(node)].parent;
    const glm::mat4 local = local_matrix(model, pose, node);
    out_global[static_cast<std::size_t>(node)] =
        parent < 0 ? local : out_global[static_cast<std::size_t>(parent)] * local;
  }
}

std::vector<glm::mat4> compute_global_transforms(const Model& model, int scene_index,
                                                 const Pose& pose) {
  std::vector<glm::mat4> out(model.nodes.size());
  compute_global_transforms(model, scene_index, pose, out);
  return out;
}

}  // namespace skitter::assets
