#pragma once
/// @file
/// The draws of a converted model (ModelUpload) for one pose, still without a device: a model
/// matrix per draw and, for skinned draws, a range of joint matrices. ModelView hands these to a
/// render::Scene; the fuzzer checks them.

#include <cstddef>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "skitter/assets/model.hpp"
#include "skitter/model/model_upload.hpp"

namespace skitter::model {

struct DrawInstance {
  std::size_t draw = 0;  // into ModelUpload::draws
  glm::mat4 transform{1.0f};
  std::size_t joint_offset = 0;  // into PoseInstances::joints
  std::size_t joint_count = 0;   // 0: a static draw
};

// Reused from pose to pose: filling it allocates only until its vectors have grown.
struct PoseInstances {
  std::vector<DrawInstance> instances;
  std::vector<glm::mat4> joints;
  std::vector<std::size_t> skin_offset;  // scratch: each skin's joints are computed once a pose

  std::span<const glm::mat4> joints_of(const DrawInstance& instance) const {
    return std::span<const glm::mat4>(joints).subspan(instance.joint_offset, instance.joint_count);
  }
};

// The pose whose node global transforms are `globals` (assets::compute_global_transforms of the
// model `upload` was converted from). Static draws get placement * global(node); skinned draws
// get `placement` and their skin's joint matrices global(joint) * IBM (the skinned node's own
// transform is ignored, as glTF says). Throws model::Error when globals does not have one
// matrix per node.
void pose_instances(const assets::Model& model, const ModelUpload& upload,
                    std::span<const glm::mat4> globals, const glm::mat4& placement,
                    PoseInstances& out);

// Skinning driven from outside (e.g. a procedural rig whose joint j is the skin's joint j):
// skinned draws get `joint_matrices` and `placement`; static ones placement * their rest-pose
// global transform. Throws model::Error when a skinned draw reads a joint beyond
// joint_matrices (the GPU would read another instance's matrices).
void pose_instances_with_joints(const ModelUpload& upload,
                                std::span<const glm::mat4> joint_matrices,
                                const glm::mat4& placement, PoseInstances& out);

}  // namespace skitter::model
