#pragma once
/// @file
/// Gait coordination for a walker with any number of legs (kMinLegs to kMaxLegs) in any layout:
/// which legs may start a step now.
///
/// The legs form a ring in the angular order of their hips around the body's up axis (angle
/// atan2(x, z) of hip_local in [0, 2 pi), so the ring starts straight ahead and runs down the left
/// side (+X) first; a hip at the body centre, x = z = 0, uses its home point's direction, and one
/// whose home is there too counts as straight ahead; equal angles, i.e. hips in the same
/// direction however far out, go by leg index). A leg's neighbours are the legs before and after
/// it on that ring. The built-in spiders' legs 0..7 (left/right pairs, front to back) give the
/// ring 0, 2, 4, 6, 7, 5, 3, 1:
///
///              front
///          0 (L) - 1 (R)
///          |          |
///          2          3
///          |          |
///          4          5
///          |          |
///          6 (L) - 7 (R)
///              back
///
/// Groups colour the ring so that no two neighbours share a group: with an even ring the colours
/// alternate (two groups: the tripods of a hexapod, the diagonals of a quadruped); with an odd ring
/// of five or more they alternate and the last leg of the ring takes a third group; with 3 legs
/// every leg is its own group. A biped (2 legs) has one leg per group. The colours are numbered so
/// that leg 0 is in group 0 (a cyclic shift of the colours in ring order), which gives the
/// built-in spiders the old diagonal groups (pair + side) % 2.
///
/// Rules kept by may_lift() and select_steps(), whatever the airborne state given:
///   - never more than max_airborne legs in the air (half the legs by default, at least one);
///   - no leg lifts while one of its neighbours is in the air;
///   - no leg lifts while a leg of another group is in the air (groups take turns; a group may
///     lift together).
/// Priority: after a group lifts, the next group around (group + 1, wrapping) has priority. Only
/// one group may start steps in a call: the first one, going around from the priority group, that
/// has a leg waiting (urgency > 0 and grounded), even when that leg cannot lift yet. With two
/// groups this is "a group without priority only starts new steps while the priority group has no
/// leg waiting"; with three it also keeps a group that lifts its legs one after another from
/// starving the third. So no group can starve another. Within a group, the most urgent legs go
/// first; ties go to the lower index (this only decides anything when max_airborne is below the
/// group's size, i.e. with max_airborne_fraction under one half; a waiting foot's urgency keeps
/// growing as the body moves on, so it goes once it is the most urgent). Deterministic; nothing
/// allocates (only the exceptions do).

#include <array>
#include <span>

#include <glm/vec3.hpp>

#include "skitter/anim/error.hpp"
#include "skitter/anim/spider_config.hpp"

namespace skitter::anim {

/// The fixed part of a gait: ring, neighbours and groups. Immutable, shared by every creature of
/// one definition.
struct GaitTopology {
  static constexpr int kMaxGroups = 3;
  static constexpr int kMaxNeighbours = 2;

  int leg_count = 0;
  int group_count = 0;
  int max_airborne = 0;
  std::array<int, kMaxLegs> ring{};   ///< leg indices in angular order
  std::array<int, kMaxLegs> group{};  ///< group of each leg, in [0, group_count)
  std::array<std::array<int, kMaxNeighbours>, kMaxLegs> neighbours{};  ///< before, after on ring
  std::array<int, kMaxLegs> neighbour_count{};                         ///< 1 for a biped, else 2

  std::span<const int> neighbours_of(int leg) const {
    return {neighbours[static_cast<std::size_t>(leg)].data(),
            static_cast<std::size_t>(neighbour_count[static_cast<std::size_t>(leg)])};
  }
  /// Throws anim::Error for a leg outside [0, leg_count).
  bool are_neighbours(int leg_a, int leg_b) const;
};

/// Builds the topology of the config's legs (hips, and homes for hips at the centre) with
/// max_airborne = max(1, floor(leg_count * config.gait.max_airborne_fraction)). Throws
/// anim::Error for a leg count outside [kMinLegs, kMaxLegs], a max_airborne_fraction
/// outside (0, 0.5] or a non-finite hip (or home, where it gives the direction).
GaitTopology make_gait_topology(const SpiderConfig& config);

/// The changing part of a gait, per creature.
struct GaitState {
  int priority_group = 0;  ///< the group that goes first when several want to step
};

/// True when `leg` is grounded and lifting it would keep every rule above, given which legs are
/// airborne now. airborne.size() must be topology.leg_count and leg in [0, leg_count)
/// (anim::Error otherwise, as for a topology not made by make_gait_topology()).
bool may_lift(const GaitTopology& topology, int leg, std::span<const bool> airborne);

/// One step of coordination. urgency[i] > 0 means leg i wants to step (larger = more urgent; NaN
/// counts as no need); airborne[i] says whether leg i is mid-step. Writes out_lift[i] = true for
/// each leg that should start a step now (false for the others) and returns how many; updates
/// state.priority_group.
/// Throws anim::Error when a span's size is not topology.leg_count or
/// state.priority_group is outside [0, topology.group_count).
int select_steps(const GaitTopology& topology, GaitState& state, std::span<const float> urgency,
                 std::span<const bool> airborne, std::span<bool> out_lift);

/// When the body stops, feet left off their home points would stay there: this policy asks for a
/// "rest step" that brings them home. The leg code feeds rest_urgency() into select_steps() (as
/// max(normal urgency, rest urgency)), so rest steps obey the same gait rules.
struct GaitRestPolicy {
  float max_linear_speed = 0.05f;   ///< m/s: the body counts as stopped below this...
  float max_angular_speed = 0.10f;  ///< rad/s: ...and below this
  float rest_tolerance = 0.02f;     ///< m: a foot this close to home is at rest

  /// The policy of a creature's gait settings.
  static GaitRestPolicy from(const GaitSettings& gait) {
    return {gait.rest_speed, gait.rest_angular_speed, gait.rest_tolerance};
  }
  /// Finite, non-negative thresholds.
  bool valid() const;
  /// True when the body counts as stopped (NaN speeds count as moving).
  bool body_stopped(float linear_speed, float angular_speed) const;
  /// Metres beyond rest_tolerance that the foot is off home while the body is stopped, else 0.
  /// Returns 0 for NaN input or an invalid policy.
  float rest_urgency(float linear_speed, float angular_speed, float foot_offset_from_home) const;
};

}  // namespace skitter::anim
