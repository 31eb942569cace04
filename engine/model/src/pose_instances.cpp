#include "skitter/model/pose_instances.hpp"

#include <limits>
#include <string>

#include "skitter/assets/skinning.hpp"

namespace skitter::model {
namespace {

constexpr std::size_t kNotComputed = std::numeric_limits<std::size_t>::max();

}  // namespace

void pose_instances(const assets::Model& model, const ModelUpload& upload,
                    std::span<const glm::mat4> globals, const glm::mat4& placement,
                    PoseInstances& out) {
  if (globals.size() != model.nodes.size()) {
    throw Error("pose_instances: " + std::to_string(globals.size()) + " global transforms for " +
                std::to_string(model.nodes.size()) + " nodes");
  }
  out.instances.clear();
  out.joints.clear();
  out.skin_offset.assign(model.skins.size(), kNotComputed);
  for (std::size_t d = 0; d < upload.draws.size(); ++d) {
    const DrawUpload& draw = upload.draws[d];
    DrawInstance instance;
    instance.draw = d;
    if (draw.skin < 0) {
      instance.transform = placement * globals[static_cast<std::size_t>(draw.node)];
      out.instances.push_back(instance);
      continue;
    }
    const auto skin = static_cast<std::size_t>(draw.skin);
    const std::size_t count = model.skins.at(skin).joints.size();
    if (out.skin_offset[skin] == kNotComputed) {
      out.skin_offset[skin] = out.joints.size();
      out.joints.resize(out.joints.size() + count);
      assets::compute_joint_matrices(
          model, draw.skin, globals,
          std::span<glm::mat4>(out.joints).subspan(out.skin_offset[skin], count));
    }
    instance.transform = placement;
    instance.joint_offset = out.skin_offset[skin];
    instance.joint_count = count;
    out.instances.push_back(instance);
  }
}

void pose_instances_with_joints(const ModelUpload& upload,
                                std::span<const glm::mat4> joint_matrices,
                                const glm::mat4& placement, PoseInstances& out) {
  out.instances.clear();
  out.joints.assign(joint_matrices.begin(), joint_matrices.end());
  for (std::size_t d = 0; d < upload.draws.size(); ++d) {
    const DrawUpload& draw = upload.draws[d];
    DrawInstance instance;
    instance.draw = d;
    if (draw.skin < 0) {
      instance.transform = placement * upload.rest_globals.at(static_cast<std::size_t>(draw.node));
    } else {
      if (joint_matrices.size() < draw.joints_used) {
        throw Error("pose_instances_with_joints: the mesh reads joint " +
                    std::to_string(draw.joints_used - 1) + " of " +
                    std::to_string(joint_matrices.size()) + " joint matrices");
      }
      instance.transform = placement;
      instance.joint_count = joint_matrices.size();
    }
    out.instances.push_back(instance);
  }
}

}  // namespace skitter::model
