#include "skitter/anim/gait.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace skitter::anim {

GaitCoordinator::GaitCoordinator(int leg_count) : leg_count_(leg_count) {
  if (leg_count < kMinLegs || leg_count > kMaxLegs || leg_count % 2 != 0) {
    throw std::invalid_argument(
        "skitter::anim::GaitCoordinator: leg_count must be 4, 6 or 8, got " +
        std::to_string(leg_count));
  }
  for (int leg = 0; leg < leg_count_; ++leg) {
    int count = 0;
    if (leg - 2 >= 0) neighbours_[leg][count++] = leg - 2;
    if (leg + 2 < leg_count_) neighbours_[leg][count++] = leg + 2;
    neighbours_[leg][count++] = leg ^ 1;
    neighbour_count_[leg] = count;
  }
}

void GaitCoordinator::check_leg(int leg) const {
  if (leg < 0 || leg >= leg_count_) {
    throw std::invalid_argument("skitter::anim::GaitCoordinator: leg index " + std::to_string(leg) +
                                " outside [0, " + std::to_string(leg_count_) + ")");
  }
}

int GaitCoordinator::group_of(int leg) const {
  check_leg(leg);
  return (pair_of(leg) + side_of(leg)) % 2;
}

std::span<const int> GaitCoordinator::neighbours(int leg) const {
  check_leg(leg);
  return std::span<const int>(neighbours_[leg].data(), neighbour_count_[leg]);
}

bool GaitCoordinator::are_neighbours(int leg_a, int leg_b) const {
  check_leg(leg_b);
  for (int n : neighbours(leg_a)) {
    if (n == leg_b) return true;
  }
  return false;
}

bool GaitCoordinator::may_lift(int leg, std::span<const bool> airborne) const {
  check_leg(leg);
  if (static_cast<int>(airborne.size()) != leg_count_) {
    throw std::invalid_argument(
        "skitter::anim::GaitCoordinator::may_lift: airborne.size() must equal leg_count");
  }
  if (airborne[leg]) return false;
  int in_air = 0;
  const int group = group_of(leg);
  for (int other = 0; other < leg_count_; ++other) {
    if (!airborne[other]) continue;
    ++in_air;
    if (group_of(other) != group) return false;  // the other group is mid-step
  }
  // Implied by the group rule (a group is half the legs) unless the caller's airborne state is
  // already inconsistent; kept so the promise holds on its own.
  if (in_air + 1 > max_airborne()) return false;
  for (int n : neighbours(leg)) {
    if (airborne[n]) return false;
  }
  return true;
}

int GaitCoordinator::select_steps(std::span<const float> urgency, std::span<const bool> airborne,
                                  std::span<bool> out_lift) {
  const auto n = static_cast<std::size_t>(leg_count_);
  if (urgency.size() != n || airborne.size() != n || out_lift.size() != n) {
    throw std::invalid_argument(
        "skitter::anim::GaitCoordinator::select_steps: urgency, airborne and out_lift must each "
        "have leg_count elements");
  }
  const auto wants = [&](int leg) { return !airborne[leg] && urgency[leg] > 0.0f; };  // NaN: no

  // Working copy of who is in the air, growing as legs are chosen.
  std::array<bool, kMaxLegs> in_air{};
  for (int leg = 0; leg < leg_count_; ++leg) {
    in_air[leg] = airborne[leg];
    out_lift[leg] = false;
  }
  const std::span<const bool> in_air_view(in_air.data(), n);

  bool priority_waiting = false;
  for (int leg = 0; leg < leg_count_; ++leg) {
    if (group_of(leg) == priority_group_ && wants(leg)) priority_waiting = true;
  }

  int chosen = 0;
  int lifted_group = -1;
  for (int pass = 0; pass < 2; ++pass) {
    const int group = pass == 0 ? priority_group_ : 1 - priority_group_;
    if (pass == 1 && priority_waiting) break;  // the other group waits for the priority group
    // Most urgent first, ties to the lower index: repeated selection over at most 4 legs.
    while (true) {
      int best = -1;
      for (int leg = 0; leg < leg_count_; ++leg) {
        if (group_of(leg) != group || !wants(leg) || out_lift[leg]) continue;
        if (!may_lift(leg, in_air_view)) continue;
        if (best < 0 || urgency[leg] > urgency[best]) best = leg;
      }
      if (best < 0) break;
      out_lift[best] = true;
      in_air[best] = true;
      ++chosen;
      lifted_group = group;
    }
    if (chosen > 0) break;
  }
  if (lifted_group >= 0) priority_group_ = 1 - lifted_group;
  return chosen;
}

void GaitCoordinator::set_priority_group(int group) {
  if (group != 0 && group != 1) {
    throw std::invalid_argument(
        "skitter::anim::GaitCoordinator::set_priority_group: group must "
        "be 0 or 1, got " +
        std::to_string(group));
  }
  priority_group_ = group;
}

bool GaitRestPolicy::valid() const {
  return std::isfinite(max_linear_speed) && max_linear_speed >= 0.0f &&
         std::isfinite(max_angular_speed) && max_angular_speed >= 0.0f &&
         std::isfinite(rest_tolerance) && rest_tolerance >= 0.0f;
}

bool GaitRestPolicy::body_stopped(float linear_speed, float angular_speed) const {
  // Written so that NaN compares false: a NaN speed never counts as stopped.
  return std::abs(linear_speed) <= max_linear_speed && std::abs(angular_speed) <= max_angular_speed;
}

float GaitRestPolicy::rest_urgency(float linear_speed, float angular_speed,
                                   float foot_offset_from_home) const {
  if (!valid() || !std::isfinite(foot_offset_from_home)) return 0.0f;
  if (!body_stopped(linear_speed, angular_speed)) return 0.0f;
  const float beyond = foot_offset_from_home - rest_tolerance;
  return beyond > 0.0f ? beyond : 0.0f;
}

}  // namespace skitter::anim
