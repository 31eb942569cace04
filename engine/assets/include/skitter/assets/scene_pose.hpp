#pragma once
// Poses and scene evaluation: node local transforms (animatable TRS) to global transforms.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "skitter/assets/error.hpp"
#include "skitter/assets/model.hpp"

namespace skitter::assets {

// Local TRS of every node, indexed like Model::nodes. Nodes with a glTF matrix ignore their entry.
struct Pose {
  std::vector<Trs> local;
};

// The rest pose: each node's TRS from the file.
Pose make_rest_pose(const Model& model);

// Local matrix of node `node_index` in `pose`: its glTF matrix if it has one, else T * R * S.
glm::mat4 local_matrix(const Model& model, const Pose& pose, int node_index);

// Fills scene.node_order of every scene from root_nodes and children (depth first). The node
// hierarchy must be a forest (the loader checks that). Throws assets::Error otherwise.
void order_scene_nodes(Model& model);

// Writes global (model-space) transforms of every node reachable from the roots of scene
// `scene_index` into out_global (size = model.nodes.size()), parent before child, depth first;
// nodes outside the scene get identity. Throws assets::Error on a bad scene index, a pose
// of the wrong size or a wrong output size. Allocates nothing.
void compute_global_transforms(const Model& model, int scene_index, const Pose& pose,
                               std::span<glm::mat4> out_global);

// Convenience: the same into a new vector.
std::vector<glm::mat4> compute_global_transforms(const Model& model, int scene_index,
                                                 const Pose& pose);

}  // namespace skitter::assets
