#pragma once
// The slide and penetration of the skinned foot tips of a --model walk: each leg's foot vertex
// (rig::find_foot_vertices), skinned on the CPU (assets::skin_vertices_cpu) from the retargeted
// pose after every fixed step, and measured like the solved tips in walk_metrics: its drift from
// where it stood when the leg touched down, while the leg stays planted, and how far it is below
// the ground straight above or below it.

#include <array>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/spider.hpp"
#include "skitter/assets/model.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/rig/retarget.hpp"
#include "skitter/rig/rig_binding.hpp"

namespace skitter::sim {

class SkinnedFeetRecorder {
 public:
  // `retargeter` already applied to the spider's starting pose. `model` must outlive this.
  SkinnedFeetRecorder(const assets::Model& model, const rig::BoundRig& rig,
                      const anim::Spider& spider, const rig::Retargeter& retargeter,
                      const physics::MeshCollider& ground);

  // Call after every fixed step, once the retargeter has applied the new pose. Allocates nothing.
  void record(const anim::Spider& spider, const rig::Retargeter& retargeter);
  // m, the largest drift of a skinned foot vertex while its leg was planted.
  float max_planted_slide() const { return max_slide_; }
  // m, the deepest a planted leg's skinned foot vertex was below the ground.
  float max_planted_penetration() const { return max_penetration_; }

 private:
  void skin(const rig::Retargeter& retargeter);

  const assets::Model* model_;
  const physics::MeshCollider* ground_;
  int skin_ = -1;
  std::vector<assets::Primitive> feet_;  // one single-vertex primitive per leg with a foot vertex
  std::vector<int> leg_of_;              // the leg of each entry of feet_
  std::vector<glm::mat4> joint_matrices_;
  std::vector<glm::vec3> tips_;
  std::array<bool, anim::kMaxLegs> was_planted_{};
  std::array<glm::vec3, anim::kMaxLegs> touchdown_{};
  float max_slide_ = 0.0f;
  float max_penetration_ = 0.0f;
};

}  // namespace skitter::sim
