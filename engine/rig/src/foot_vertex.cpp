#include "skitter/rig/foot_vertex.hpp"

#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

#include "skitter/assets/scene_pose.hpp"
#include "skitter/assets/skinning.hpp"

namespace skitter::rig {

std::vector<FootVertex> find_foot_vertices(const assets::Model& model, const BoundRig& rig) {
  std::vector<FootVertex> out(rig.legs.size());
  const int scene = model.default_scene >= 0 ? model.default_scene : 0;
  const std::vector<glm::mat4> globals =
      assets::compute_global_transforms(model, scene, assets::make_rest_pose(model));
  const std::vector<glm::mat4> joints = assets::compute_joint_matrices(model, rig.skin, globals);
  const assets::Skin& skin = model.skins[static_cast<std::size_t>(rig.skin)];
  std::vector<float> best(rig.legs.size(), std::numeric_limits<float>::infinity());
  // Per leg, whether each skin joint belongs to its last solved bone.
  std::vector<std::vector<bool>> foot_joint(rig.legs.size(),
                                            std::vector<bool>(skin.joints.size(), false));
  for (std::size_t l = 0; l < rig.legs.size(); ++l) {
    const BoundLeg& leg = rig.legs[l];
    const int from = leg.solved[leg.solved.size() - 2];
    for (std::size_t k = static_cast<std::size_t>(from); k < leg.nodes.size(); ++k) {
      const auto it = std::find(skin.joints.begin(), skin.joints.end(), leg.nodes[k]);
      if (it != skin.joints.end())
        foot_joint[l][static_cast<std::size_t>(it - skin.joints.begin())] = true;
    }
  }
  // Where each foot touches: its leaf joint, or the paw below it.
  std::vector<glm::vec3> contact(rig.legs.size());
  for (std::size_t l = 0; l < rig.legs.size(); ++l)
    contact[l] = rig.legs[l].foot_world - glm::vec3(0.0f, rig.legs[l].layout.tip_clearance, 0.0f);
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const assets::Node& node = model.nodes[n];
    if (node.mesh < 0 || node.skin != rig.skin) continue;
    const assets::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const assets::Primitive& prim = mesh.primitives[p];
      if (!prim.is_skinned()) continue;
      std::vector<glm::vec3> skinned(prim.positions.size());
      assets::skin_vertices_cpu(prim, joints, skinned, {});
      for (std::size_t v = 0; v < prim.positions.size(); ++v) {
        for (std::size_t l = 0; l < rig.legs.size(); ++l) {
          float weight = 0.0f;
          for (int c = 0; c < 4; ++c) {
            const std::size_t j = prim.joints[v][c];
            if (j < skin.joints.size() && foot_joint[l][j]) weight += prim.weights[v][c];
          }
          if (weight < 0.5f) continue;
          const float d = glm::distance(skinned[v], contact[l]);
          if (d < best[l]) {
            best[l] = d;
            out[l] = {static_cast<int>(n), node.mesh, static_cast<int>(p), static_cast<int>(v),
                      skinned[v]};
          }
        }
      }
    }
  }
  return out;
}

}  // namespace skitter::rig
