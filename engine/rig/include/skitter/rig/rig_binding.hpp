#pragma once
/// @file
/// Rig binding: which joints of a skinned glTF model are the creature's body and legs, found from
/// the bind pose (or named by patterns), with each leg's measurements in the creature's body frame.
///
/// Detection works from joint positions in the bind pose (the nodes' rest transforms, world space,
/// glTF +Y up), never from bone axes, so any bone axis convention, unit scale and armature rotation
/// gives the same result:
///   1. Bones are the skin's joints that some vertex of a skinned primitive weighs above
///      kWeightEpsilon, plus unweighted leaf joints whose parent is a bone (exported bone tips).
///      Other joints (IK targets, poles, control roots) are ignored.
///   2. Chains are the unbranched runs of bones that end at a leaf, from just below the nearest
///      branch (or a root) down to the leaf. A branching joint is a foot when it has 2 or more
///      bone children, each an unbranched chain to a leaf (a toe) shorter than kMaxToeFraction of
///      the run above the joint (from just below the next branch up, down to the joint) and
///      falling no more than kMaxToeSlope of its length (nearly level). A foot gives one chain:
///      that run, the joint, then the toe whose leaf is lowest (ties within 0.1% of the run: the
///      longest toe, then the first in skin order). Its other toes are not chains; they stay
///      unbound (BoundLeg::toes) and follow the foot's joint in its bind pose.
///   3. A chain is a leg when it has 2 or more bones, goes down (its hip at least a quarter of its
///      length above its leaf), ends on the ground (within kGroundTolerance of its length above the
///      lowest such leaf) and is not tiny (kMinLegFraction of the rig's size).
///   4. The body joint is the deepest non-leg bone that is an ancestor of the most legs; when legs
///      are separate roots, the non-leg bone nearest the hips' centre.
///   5. The body frame: up is +Y; the left axis is the horizontal direction across which the hips
///      mirror best (ties go to the longer axis of the skeleton for forward); forward is chosen
///      towards +Z, glTF's "front" (then +X). Legs pair with their mirror images and are ordered
///      front to back, left before right.

#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/creature.hpp"
#include "skitter/anim/spider_config.hpp"
#include "skitter/assets/model.hpp"

namespace skitter::rig {

/// A joint with no vertex weighted above this is not a bone of the creature.
inline constexpr float kWeightEpsilon = 1e-4f;
/// A leaf counts as on the ground up to this fraction of its chain's length above the ground.
inline constexpr float kGroundTolerance = 0.10f;
/// A leg's hip is at least this fraction of its length above its leaf (the leg goes down).
inline constexpr float kMinDrop = 0.25f;
/// A foot's toes are each shorter than this fraction of the run above the branching joint.
inline constexpr float kMaxToeFraction = 0.5f;
/// A toe's leaf is at most this fraction of the toe's length above or below its branching joint.
inline constexpr float kMaxToeSlope = 0.5f;
/// Chains shorter than this fraction of the rig's size (its bones' bounding-box diagonal) are
/// too short to be legs.
inline constexpr float kMinLegFraction = 0.05f;

/// One bound leg.
struct BoundLeg {
  std::vector<std::string> joints;  ///< hip to leaf, as in the model
  std::vector<int> nodes;           ///< node indices, like joints
  /// Indices into joints of the joints the solver uses: all of them, unless the chain had more
  /// than kMaxLegBones bones (then the straightest interior joints are merged away) or coincident
  /// joints (zero-length bones are dropped).
  std::vector<int> solved;
  int side = 0;   ///< +1 left (+X of the body), -1 right, 0 on the midline
  int pair = -1;  ///< index of its mirrored leg in BoundRig::legs, -1 for none
  int row = 0;    ///< front-to-back rank of its pair (or of itself when unpaired), 0 frontmost
  float length = 0.0f;       ///< sum of the solved bone lengths, metres
  float rest_height = 0.0f;  ///< hip above the ground in the bind pose, metres
  glm::vec3 hip_world{0.0f};
  glm::vec3 foot_world{0.0f};
  anim::LegLayout layout;  ///< body space; knee_direction from the bind pose's bend
  std::string why;         ///< how it was found (auto-detected or which patterns)
  /// A foot's other toes (first joint to leaf), unbound: they keep their bind pose under the
  /// leg's branching joint. Empty for a leg without a branched foot.
  std::vector<std::vector<std::string>> toes;
};

/// A chain that is not a leg, and why.
struct RejectedChain {
  std::vector<std::string> joints;  ///< top to leaf
  std::string reason;
};

/// The binding of one model.
struct BoundRig {
  std::string model;  ///< Model::source_name
  int skin = -1;
  int body_node = -1;
  std::string body_joint;
  std::string body_why;
  /// Body frame in the bind pose: origin at the hips' centre, axes x = left, y = up, z = forward.
  glm::vec3 body_origin{0.0f};
  glm::quat body_orientation{1.0f, 0.0f, 0.0f, 0.0f};  ///< body space to world
  glm::vec3 body_joint_local{0.0f};                    ///< the body joint's position in body space
  float ground_y = 0.0f;                               ///< height of the ground the feet stand on
  float lowest_skinned_y = 0.0f;                       ///< lowest skinned vertex in the bind pose
  float size = 0.0f;         ///< diagonal of the bones' bounding box, metres
  float rest_height = 0.0f;  ///< body origin above the ground
  float leg_length_mean = 0.0f;
  std::vector<BoundLeg> legs;  ///< pairs front to back, left then right
  std::vector<RejectedChain> rejected;
  std::vector<std::string> ignored_joints;  ///< skin joints no vertex is weighted to
};

/// Binds `model`. `names` (a creature file's `rig` section) may name the body joint and each
/// leg's joints, hip to tip, by exact names or glob patterns (glob.hpp); each pattern of a leg
/// matches one or more joints of one chain, which are taken in hierarchy order. Empty parts are
/// detected. Throws RigBindError naming the model and what is missing.
BoundRig bind_rig(const assets::Model& model, const anim::RigBinding& names = {});

/// What was bound and why, for `--explain`: the body joint, each leg (joints, side, order,
/// length, rest height, knee direction, unbound toes) and every rejected chain with its reason.
std::string explain(const BoundRig& rig);

}  // namespace skitter::rig
