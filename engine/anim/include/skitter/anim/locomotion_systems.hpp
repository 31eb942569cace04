#pragma once
/// @file
/// The locomotion systems: free functions over views of the creature components
/// (creature_components.hpp), run once per fixed step in this order:
///
///   control  CreatureControl            input moves the target; the planar dynamics follow it
///   body     SpiderBody                 height and tilt aim at the plane of the legs' support
///                                       points; a batched cast finds the ground under bodies
///   legs     CreatureLegs               three rounds of batched casts: ground probes under the
///                                       home points of planted legs, then (after the gait picked
///                                       who lifts) landing probes of swinging feet, then
///                                       clearance probes that keep swinging feet above the ground
///   ik       CreaturePose               every leg chain solved for its foot target
///
/// Each system is a data-parallel pass over all creatures: with a WorkerPool in the context it
/// splits them across threads. The body and legs systems go block by block (up to 64 creatures):
/// each phase walks the block, then the block's rays are cast as one batch, so a block's data stays
/// in cache from phase to phase. No creature reads another's state and every ray is cast by the
/// same code whichever block or thread casts it, so the results are bit-identical for any thread
/// count.
/// Steps allocate nothing once the scratch buffers have grown to the crowd's size.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "skitter/anim/creature_components.hpp"
#include "skitter/anim/error.hpp"
#include "skitter/core/registry.hpp"
#include "skitter/core/state_hash.hpp"
#include "skitter/core/system_schedule.hpp"
#include "skitter/core/worker_pool.hpp"
#include "skitter/physics/mesh_collider.hpp"

namespace skitter::anim {

inline constexpr const char* kLocomotionSystemNames[] = {"locomotion.control", "locomotion.body",
                                                         "locomotion.legs", "locomotion.ik"};

/// Buffers the batched casts reuse from step to step; they grow with the crowd, never shrink.
struct LocomotionScratch {
  std::vector<std::uint32_t> first_ray;  ///< per candidate creature: its first slot in rays
  std::vector<physics::Ray> rays;
  std::vector<std::optional<physics::RayHit>> hits;
};

/// What the systems share: the ground every creature walks on, the threads, the scratch buffers.
struct LocomotionContext {
  const physics::MeshCollider* ground = nullptr;  ///< must outlive the context's use
  core::WorkerPool* pool = nullptr;               ///< null: everything runs on the caller's thread
  LocomotionScratch scratch;
};

/// The four systems; in each, dt <= 0 or NaN does nothing. They throw std::logic_error when the
/// context has no ground.
void control_system(core::Registry& registry, LocomotionContext& context, float dt);
void body_system(core::Registry& registry, LocomotionContext& context, float dt);
void legs_system(core::Registry& registry, LocomotionContext& context, float dt);
void ik_system(core::Registry& registry, LocomotionContext& context);

/// Appends the four systems, in order, to schedule; the context must outlive the schedule's runs.
void add_locomotion_systems(core::SystemSchedule& schedule, LocomotionContext& context);

/// Creates a creature standing on the ground under position (x and z; y is used only where there
/// is no ground) facing yaw, every foot planted under its home point, legs solved. Throws
/// anim::Error for a null definition or a non-finite position or yaw.
core::Entity spawn_creature(core::Registry& registry, const CreatureHandle& definition,
                            const physics::MeshCollider& ground, const glm::vec3& position,
                            float yaw = 0.0f);

/// Gives a creature a new definition (e.g. an edited creature file) where it stands. With the same
/// leg count the walk carries on (feet stay planted, dynamics keep their state); otherwise it is
/// spawned afresh at its body's position and heading. Throws anim::Error for a null
/// definition or an entity that is not a creature.
void redefine_creature(core::Registry& registry, core::Entity creature,
                       const CreatureHandle& definition, const physics::MeshCollider& ground);

/// World-space linear velocity of a creature's body centre.
glm::vec3 body_velocity(const CreatureControl& control, const SpiderBody& body);
/// Legs in the air.
int airborne_count(const CreatureDefinition& definition, const CreatureLegs& legs);
/// Feeds every piece of a creature's simulation state into the hash (for determinism checks).
void hash_creature(const core::Registry& registry, core::Entity creature, core::StateHash& hash);
/// True when every piece of a creature's state is finite.
[[nodiscard]] bool creature_finite(const core::Registry& registry, core::Entity creature);

}  // namespace skitter::anim
