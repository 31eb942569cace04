#include "skitter/anim/creature.hpp"

#include <utility>

namespace skitter::anim {

CreatureHandle make_creature(const SpiderConfig& config, std::string name, RigBinding rig) {
  config.validate();
  auto creature = std::make_shared<CreatureDefinition>();
  creature->name = std::move(name);
  creature->config = config;
  creature->gait = make_gait_topology(config);
  creature->rig = std::move(rig);
  return creature;
}

}  // namespace skitter::anim
