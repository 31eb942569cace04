#pragma once
/// @file
/// Gait coordination for a walker with 4, 6 or 8 legs: which legs may start a step now.
///
/// Leg order: legs come in left/right pairs from front to back. Leg i is in pair i / 2 (0 = front)
/// on side i % 2 (0 = left, 1 = right):
///
///        front
///     0 (L) - 1 (R)      pair 0
///       |       |
///     2 (L) - 3 (R)      pair 1
///       |       |
///     4 (L) - 5 (R)      pair 2 (6 and 8 legs)
///        back
///
/// Neighbours are the adjacent legs on one side (i - 2, i + 2) and the other leg of the pair
/// (i ^ 1). The two diagonal groups alternate colours on that ladder: leg (pair p, side s) is in
/// group (p + s) % 2, so a group never holds two neighbours (4 legs: {0, 3} and {1, 2}; 6 legs: the
/// tripods {0, 3, 4} and {1, 2, 5}).
///
/// Rules kept by may_lift() and select_steps(), whatever the airborne state given:
///   - never more than half the legs in the air;
///   - no leg lifts while one of its neighbours is in the air;
///   - no leg lifts while a leg of the other group is in the air (groups alternate, a group may
///     lift together).
/// Priority: after a group lifts, the other group has priority. A group without priority only
/// starts new steps while the priority group has no leg waiting (urgency > 0 and grounded), so a
/// group can never starve the other by lifting its legs one after another.
/// Within a group, the most urgent legs go first; ties go to the lower index. Deterministic.

#include <array>
#include <span>

namespace skitter::anim {

/// Decides which legs may start a step now.
class GaitCoordinator {
 public:
  static constexpr int kMinLegs = 4;
  static constexpr int kMaxLegs = 8;

  /// Throws std::invalid_argument unless leg_count is even and in [kMinLegs, kMaxLegs].
  explicit GaitCoordinator(int leg_count = 4);

  int leg_count() const { return leg_count_; }
  int max_airborne() const { return leg_count_ / 2; }
  static int pair_of(int leg) { return leg / 2; }
  static int side_of(int leg) { return leg % 2; }

  /// These throw std::invalid_argument for a leg outside [0, leg_count).
  int group_of(int leg) const;
  /// Same-side front/back neighbours first (front one first), then the pair partner.
  std::span<const int> neighbours(int leg) const;
  bool are_neighbours(int leg_a, int leg_b) const;

  /// True when `leg` is grounded and lifting it would keep every rule above, given which legs are
  /// airborne now. Throws std::invalid_argument when airborne.size() != leg_count().
  bool may_lift(int leg, std::span<const bool> airborne) const;

  /// One step of coordination. urgency[i] > 0 means leg i wants to step (larger = more urgent;
  /// NaN counts as no need); airborne[i] says whether leg i is mid-step. Writes out_lift[i] = true
  /// for each leg that should start a step now and returns how many. Updates the group priority.
  /// Throws std::invalid_argument when a span's size is not leg_count(). Allocates nothing.
  int select_steps(std::span<const float> urgency, std::span<const bool> airborne,
                   std::span<bool> out_lift);

  /// The group (0 or 1) that goes first when both want to step. Starts at 0.
  int priority_group() const { return priority_group_; }
  /// Throws std::invalid_argument for anything but 0 or 1.
  void set_priority_group(int group);

 private:
  void check_leg(int leg) const;

  int leg_count_;
  int priority_group_ = 0;
  std::array<std::array<int, 3>, kMaxLegs> neighbours_{};
  std::array<int, kMaxLegs> neighbour_count_{};
};

/// When the body stops, feet left off their home points would stay there: this policy asks for a
/// "rest step" that brings them home. The leg code feeds rest_urgency() into select_steps() (e.g.
/// as max(normal urgency, rest urgency)), so rest steps obey the same gait rules.
struct GaitRestPolicy {
  float max_linear_speed = 0.05f;   ///< m/s: the body counts as stopped below this...
  float max_angular_speed = 0.10f;  ///< rad/s: ...and below this
  float rest_tolerance = 0.02f;     ///< m: a foot this close to home is at rest

  /// Finite, non-negative thresholds.
  bool valid() const;
  /// True when the body counts as stopped (NaN speeds count as moving).
  bool body_stopped(float linear_speed, float angular_speed) const;
  /// Metres beyond rest_tolerance that the foot is off home while the body is stopped, else 0.
  /// Returns 0 for NaN input or an invalid policy.
  float rest_urgency(float linear_speed, float angular_speed, float foot_offset_from_home) const;
};

}  // namespace skitter::anim
