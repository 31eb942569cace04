#pragma once
/// @file
/// The skinned vertex that stands for each leg's foot tip: what the mesh puts on the ground.

#include <vector>

#include <glm/vec3.hpp>

#include "skitter/assets/model.hpp"
#include "skitter/rig/rig_binding.hpp"

namespace skitter::rig {

/// A vertex of a primitive skinned to the rig.
struct FootVertex {
  int node = -1;  ///< the mesh node that skins it
  int mesh = -1;
  int primitive = -1;
  int vertex = -1;
  glm::vec3 bind{0.0f};  ///< skinned position in the bind pose, scene space
};

/// For each leg of `rig` (in its order): among the vertices of the primitives skinned to the
/// rig's skin that are weighted at least half to the leg's last solved bone (its joints from the
/// last solved bone's head down to the leaf), the one nearest where the foot touches in the bind
/// pose: the leaf joint, or tip_clearance below it for a leaf that carries a paw.
/// A leg with no such vertex gets vertex -1.
std::vector<FootVertex> find_foot_vertices(const assets::Model& model, const BoundRig& rig);

}  // namespace skitter::rig
