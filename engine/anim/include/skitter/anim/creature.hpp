#pragma once
/// @file
/// A creature definition: everything that is the same for every creature of one kind (its config,
/// the gait's ring and groups, the rig binding), built once, immutable, and shared by handle
/// between all the entities that walk with it.

#include <memory>
#include <string>
#include <vector>

#include "skitter/anim/gait.hpp"
#include "skitter/anim/spider_config.hpp"

namespace skitter::anim {

/// Which joints of a rigged model drive the creature. Read and checked from creature files now;
/// the rig binding (the next phase) uses it. Empty means "find them automatically".
struct RigBinding {
  std::string model;       ///< glTF file, relative to the creature file
  std::string body_joint;  ///< exact joint name or glob pattern
  /// Per leg, hip to tip: exact joint names or glob patterns.
  std::vector<std::vector<std::string>> leg_joints;

  bool empty() const { return model.empty() && body_joint.empty() && leg_joints.empty(); }
};

/// The shared, immutable part of every creature of one kind.
struct CreatureDefinition {
  std::string name;
  SpiderConfig config;
  GaitTopology gait;
  RigBinding rig;
};

using CreatureHandle = std::shared_ptr<const CreatureDefinition>;

/// Validates the config (throws ConfigError) and builds its gait topology.
CreatureHandle make_creature(const SpiderConfig& config, std::string name = {},
                             RigBinding rig = {});

}  // namespace skitter::anim
