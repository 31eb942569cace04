#pragma once
// Axis-aligned bounds of a posed model, e.g. to frame a camera on it.

#include <span>

#include <glm/glm.hpp>

#include "skitter/assets/model.hpp"

namespace skitter::assets {

struct Aabb {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  bool empty = true;  // true when no vertex was seen

  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 extent() const { return max - min; }
  void extend(const glm::vec3& point);
};

// Bounds over all mesh vertices of the nodes of scene `scene_index`, in model space.
// Static meshes use global(node) * position. Skinned meshes (node with a skin and a skinned
// primitive) are skinned on the CPU with their joint matrices, computed from global_transforms, so
// an animated pose is framed correctly. global_transforms comes from compute_global_transforms.
Aabb compute_bounds(const Model& model, int scene_index,
                    std::span<const glm::mat4> global_transforms);

}  // namespace skitter::assets
