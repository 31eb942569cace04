#include "skinned_feet.hpp"

#include <algorithm>
#include <span>

#include <glm/geometric.hpp>

#include "skitter/assets/skinning.hpp"
#include "skitter/rig/foot_vertex.hpp"

namespace skitter::sim {

SkinnedFeetRecorder::SkinnedFeetRecorder(const assets::Model& model, const rig::BoundRig& rig,
                                         const anim::Spider& spider,
                                         const rig::Retargeter& retargeter,
                                         const physics::MeshCollider& ground)
    : model_(&model), ground_(&ground), skin_(rig.skin) {
  const std::vector<rig::FootVertex> feet = rig::find_foot_vertices(model, rig);
  for (std::size_t l = 0; l < feet.size(); ++l) {
    const rig::FootVertex& f = feet[l];
    if (f.vertex < 0) continue;
    // The vertex alone, so that each step skins one vertex per leg, not the whole mesh.
    const assets::Primitive& source = model.meshes[static_cast<std::size_t>(f.mesh)]
                                          .primitives[static_cast<std::size_t>(f.primitive)];
    const auto v = static_cast<std::size_t>(f.vertex);
    assets::Primitive one;
    one.positions = {source.positions[v]};
    one.joints = {source.joints[v]};
    one.weights = {source.weights[v]};
    one.indices = {0};
    one.mode = assets::PrimitiveMode::kPoints;
    feet_.push_back(std::move(one));
    leg_of_.push_back(static_cast<int>(l));
  }
  joint_matrices_.resize(model.skins[static_cast<std::size_t>(skin_)].joints.size());
  tips_.resize(feet_.size());
  skin(retargeter);
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    const auto k = static_cast<std::size_t>(leg_of_[i]);
    was_planted_[k] = !spider.legs()[k].airborne();
    touchdown_[k] = tips_[i];
  }
}

void SkinnedFeetRecorder::skin(const rig::Retargeter& retargeter) {
  assets::compute_joint_matrices(*model_, skin_, retargeter.globals(), joint_matrices_);
  for (std::size_t i = 0; i < feet_.size(); ++i)
    assets::skin_vertices_cpu(feet_[i], joint_matrices_, std::span<glm::vec3>(&tips_[i], 1), {});
}

void SkinnedFeetRecorder::record(const anim::Spider& spider, const rig::Retargeter& retargeter) {
  skin(retargeter);
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    const auto k = static_cast<std::size_t>(leg_of_[i]);
    if (spider.legs()[k].airborne()) {
      was_planted_[k] = false;
      continue;
    }
    if (!was_planted_[k]) touchdown_[k] = tips_[i];  // touched down this step
    was_planted_[k] = true;
    max_slide_ = std::max(max_slide_, glm::length(tips_[i] - touchdown_[k]));
    const physics::Ray down{tips_[i] + glm::vec3(0, 5, 0), glm::vec3(0, -1, 0), 10.0f};
    if (const auto hit = ground_->closest_hit(down))
      max_penetration_ = std::max(max_penetration_, hit->point.y - tips_[i].y);
  }
}

}  // namespace skitter::sim
