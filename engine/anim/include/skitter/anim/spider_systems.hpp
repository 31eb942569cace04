#pragma once
/// @file
/// The spider as ECS systems: every entity with a Spider component is advanced by four systems, run
/// in this fixed order each fixed step (control, body, legs, ik), so that with many spiders each
/// phase walks all of them before the next phase starts.

#include "skitter/anim/spider.hpp"
#include "skitter/core/registry.hpp"
#include "skitter/core/system_schedule.hpp"

namespace skitter::anim {

inline constexpr const char* kSpiderSystemNames[] = {"spider.control", "spider.body", "spider.legs",
                                                     "spider.ik"};

/// Appends the four spider systems to schedule.
void add_spider_systems(core::SystemSchedule& schedule);

/// Creates an entity with a Spider component.
core::Entity spawn_spider(core::Registry& registry, const SpiderConfig& config,
                          const physics::MeshCollider& ground, const glm::vec3& position,
                          float yaw = 0.0f);

}  // namespace skitter::anim
