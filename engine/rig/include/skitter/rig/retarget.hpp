#pragma once
/// @file
/// Retargeting: the creature's procedural solution (body transform and solved leg joints) drives
/// the bound model's node local transforms, every fixed step.
///
/// The rule, with R, t the rigid motion that takes the bind body frame (BoundRig::body_origin,
/// body_orientation) onto the simulated body (x_sim = R x_bind + t):
///   - anchors follow the body rigidly: their world transform is (R, t) applied to their bind
///     world transform. Anchors are the body joint and every topmost skin joint outside the legs
///     (a skeleton root above the body, or a separate root such as a tail), so the whole rig
///     moves with the body also when legs or other bones are separate armature roots;
///   - each leg bone between two solved joints turns onto its solved direction by the minimal
///     rotation applied to its parent's solved frame (swing only: the bind twist about the bone
///     is kept). Joints merged away by the binding (chains over kMaxLegBones bones) keep their
///     bind rotation relative to the bone above, so the merged run turns rigidly and keeps its
///     bind bends, with its solved end exactly on the solved joint. A leg's first joint is also
///     placed where the solver put the hip (this matters for legs that are separate roots);
///   - a leg's leaf joint (the foot or hand, which has no solved bone below it) keeps its bind
///     orientation relative to the body instead of swinging with the shin: a paw skinned to it
///     then stays level and put while the leg is planted, as the solved tip does;
///   - every other node keeps its bind pose (idle clips are not played: a clip would move the
///     body and legs the solver owns and fight it).
/// Only rotation and translation are written; scales stay as bound.

#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/creature_components.hpp"
#include "skitter/assets/model.hpp"
#include "skitter/assets/scene_pose.hpp"
#include "skitter/rig/rig_binding.hpp"

namespace skitter::rig {

class Retargeter {
 public:
  /// Precomputes the bind pose of `model`'s default scene and each driven node's role. `model`
  /// must outlive the retargeter. Throws RigBindError when a driven node has a glTF matrix (glTF
  /// cannot animate it).
  Retargeter(const assets::Model& model, const BoundRig& rig);

  /// Poses the model from `pose` (a creature bound from the same rig). Allocates nothing.
  void apply(const anim::CreaturePose& pose);

  /// Node local transforms after the last apply() (the bind pose before the first).
  const assets::Pose& pose() const { return pose_; }
  /// Scene-space world transforms of every node, like assets::compute_global_transforms of pose().
  std::span<const glm::mat4> globals() const { return globals_; }
  int scene() const { return scene_; }

  /// The nodes apply() writes: rotation for all of them, translation for the anchors and the
  /// legs' first joints (in node order, parents first).
  std::span<const int> rotated_nodes() const { return rotated_; }
  std::span<const int> translated_nodes() const { return translated_; }

 private:
  struct Driven {
    bool anchor = false;  ///< follows the body rigidly
    bool level = false;   ///< a leg's leaf: turns with the body only
    bool place = false;   ///< a leg's first joint: translated onto the solved hip
    int leg = -1;
    int solved = -1;        ///< >= 0: the bone from this solved joint to the next turns
    glm::vec3 chord{0.0f};  ///< that bone's unit bind direction in the node's frame
  };

  const assets::Model* model_;
  const BoundRig* rig_;
  int scene_ = 0;
  assets::Pose bind_;
  assets::Pose pose_;
  std::vector<glm::quat> bind_local_rotation_;  // also for matrix nodes
  std::vector<glm::mat4> bind_globals_;
  std::vector<glm::quat> bind_global_rotation_;
  std::vector<Driven> driven_;
  std::vector<glm::mat4> globals_;
  std::vector<glm::quat> global_rotation_;
  std::vector<int> rotated_;
  std::vector<int> translated_;
};

}  // namespace skitter::rig
