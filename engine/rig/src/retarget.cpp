#include "skitter/rig/retarget.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "skitter/core/math.hpp"
#include "skitter/rig/rig_bind_error.hpp"

namespace skitter::rig {

namespace {

// The rotation of a transform that may carry a (uniform) scale: columns normalised.
glm::quat rotation_of(const glm::mat4& m) {
  glm::mat3 r(m);
  for (int c = 0; c < 3; ++c) r[c] = glm::normalize(r[c]);
  return glm::normalize(glm::quat_cast(r));
}

bool is_skin_joint(const assets::Skin& skin, int node) {
  for (const int j : skin.joints)
    if (j == node) return true;
  return false;
}

}  // namespace

Retargeter::Retargeter(const assets::Model& model, const BoundRig& rig)
    : model_(&model), rig_(&rig) {
  scene_ = model.default_scene >= 0 ? model.default_scene : 0;
  bind_ = assets::make_rest_pose(model);
  pose_ = bind_;
  const std::size_t n = model.nodes.size();
  bind_globals_ = assets::compute_global_transforms(model, scene_, bind_);
  globals_ = bind_globals_;
  bind_local_rotation_.resize(n);
  bind_global_rotation_.assign(n, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  driven_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const assets::Node& node = model.nodes[i];
    bind_local_rotation_[i] = node.has_matrix ? rotation_of(node.matrix) : node.trs.rotation;
  }
  const std::vector<int>& order = model.scenes[static_cast<std::size_t>(scene_)].node_order;
  for (const int i : order) {
    const int p = model.nodes[static_cast<std::size_t>(i)].parent;
    const glm::quat parent = p >= 0 ? bind_global_rotation_[static_cast<std::size_t>(p)]
                                    : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    bind_global_rotation_[static_cast<std::size_t>(i)] =
        parent * bind_local_rotation_[static_cast<std::size_t>(i)];
  }
  global_rotation_ = bind_global_rotation_;

  auto position = [&](int node) {
    return glm::vec3(bind_globals_[static_cast<std::size_t>(node)][3]);
  };
  std::vector<bool> in_leg(n, false);
  for (std::size_t l = 0; l < rig.legs.size(); ++l) {
    const BoundLeg& leg = rig.legs[l];
    for (const int node : leg.nodes) in_leg[static_cast<std::size_t>(node)] = true;
    driven_[static_cast<std::size_t>(leg.nodes.back())].level = true;
    Driven& first = driven_[static_cast<std::size_t>(leg.nodes.front())];
    first.place = true;
    first.leg = static_cast<int>(l);
    for (std::size_t k = 0; k + 1 < leg.solved.size(); ++k) {
      const int node = leg.nodes[static_cast<std::size_t>(leg.solved[k])];
      const int next = leg.nodes[static_cast<std::size_t>(leg.solved[k + 1])];
      Driven& d = driven_[static_cast<std::size_t>(node)];
      d.leg = static_cast<int>(l);
      d.solved = static_cast<int>(k);
      d.chord = glm::conjugate(bind_global_rotation_[static_cast<std::size_t>(node)]) *
                glm::normalize(position(next) - position(node));
    }
  }
  // Anchors: the body joint, and each topmost skin joint that is not part of a leg.
  const assets::Skin& skin = model.skins[static_cast<std::size_t>(rig.skin)];
  driven_[static_cast<std::size_t>(rig.body_node)].anchor = true;
  for (const int j : skin.joints) {
    if (in_leg[static_cast<std::size_t>(j)]) continue;
    bool topmost = true;
    for (int p = model.nodes[static_cast<std::size_t>(j)].parent; p >= 0 && topmost;
         p = model.nodes[static_cast<std::size_t>(p)].parent) {
      if (is_skin_joint(skin, p)) topmost = false;
    }
    if (topmost) driven_[static_cast<std::size_t>(j)].anchor = true;
  }
  for (const int i : order) {
    const Driven& d = driven_[static_cast<std::size_t>(i)];
    if (!d.anchor && !d.level && d.solved < 0 && !d.place) continue;
    const assets::Node& node = model.nodes[static_cast<std::size_t>(i)];
    if (node.has_matrix) {
      throw RigBindError(model.source_name, "the joint \"" + node.name +
                                                "\" has a matrix transform, which glTF cannot "
                                                "animate (give it translation/rotation/scale)");
    }
    if (d.anchor || d.level || d.solved >= 0) rotated_.push_back(i);
    if (d.anchor || d.place) translated_.push_back(i);
  }
}

void Retargeter::apply(const anim::CreaturePose& pose) {
  const assets::Model& model = *model_;
  const glm::quat identity(1.0f, 0.0f, 0.0f, 0.0f);
  // The rigid motion from the bind body frame onto the simulated body.
  const glm::quat body = core::normalize_or_identity(pose.body_orientation);
  const glm::quat r = glm::normalize(body * glm::conjugate(rig_->body_orientation));
  const glm::vec3 t = pose.body_position - r * rig_->body_origin;
  for (const int i : model.scenes[static_cast<std::size_t>(scene_)].node_order) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model.nodes[k].parent;
    const glm::mat4 parent = p >= 0 ? globals_[static_cast<std::size_t>(p)] : glm::mat4(1.0f);
    const glm::quat parent_rotation =
        p >= 0 ? global_rotation_[static_cast<std::size_t>(p)] : identity;
    const Driven& d = driven_[k];
    assets::Trs& local = pose_.local[k];
    if (d.anchor || d.level) {
      local.rotation =
          glm::normalize(glm::conjugate(parent_rotation) * r * bind_global_rotation_[k]);
    } else if (d.solved >= 0) {
      // Swing: the bone as its bind local rotation would carry it under the solved parent,
      // turned along the shortest arc onto the solved direction.
      const anim::LegChainPose& leg = pose.legs[static_cast<std::size_t>(d.leg)];
      const glm::quat carried = parent_rotation * bind_local_rotation_[k];
      const glm::vec3 from = carried * d.chord;
      const glm::vec3 to = leg.joints[static_cast<std::size_t>(d.solved) + 1] -
                           leg.joints[static_cast<std::size_t>(d.solved)];
      const float length = glm::length(to);
      const glm::quat swing =
          length > 0.0f ? core::rotation_between(glm::normalize(from), to / length) : identity;
      local.rotation = glm::normalize(glm::conjugate(parent_rotation) * swing * carried);
    }
    if (d.anchor || d.place) {
      const glm::vec3 target =
          d.place && rig_->legs[static_cast<std::size_t>(d.leg)].solved.front() == 0
              ? pose.legs[static_cast<std::size_t>(d.leg)].joints[0]
              : r * glm::vec3(bind_globals_[k][3]) + t;
      local.translation = glm::vec3(glm::inverse(parent) * glm::vec4(target, 1.0f));
    }
    globals_[k] = parent * assets::local_matrix(model, pose_, i);
    global_rotation_[k] =
        parent_rotation * (model.nodes[k].has_matrix ? bind_local_rotation_[k] : local.rotation);
  }
}

}  // namespace skitter::rig
