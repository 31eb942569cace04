#include "skitter/anim/gait.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "skitter/anim/error.hpp"

namespace skitter::anim {

namespace {

// A leg's direction from the body centre in the ground plane, as (x, z) of body space. Doubles
// hold the products of two floats exactly, so the comparisons below are exact.
struct Direction {
  double x = 0.0;
  double z = 1.0;
};

[[noreturn]] void fail(const char* function, const std::string& what) {
  throw Error(std::string("skitter::anim::") + function + ": " + what);
}

Direction direction_of(const LegLayout& leg, int index) {
  const auto finite = [](float v) { return std::isfinite(v); };
  if (!finite(leg.hip_local.x) || !finite(leg.hip_local.z)) {
    fail("make_gait_topology", "leg " + std::to_string(index) + " has a non-finite hip");
  }
  if (leg.hip_local.x != 0.0f || leg.hip_local.z != 0.0f) {
    return {leg.hip_local.x, leg.hip_local.z};
  }
  // A hip on the up axis has no direction of its own: its home point gives it one.
  if (!finite(leg.home_local.x) || !finite(leg.home_local.z)) {
    fail("make_gait_topology",
         "leg " + std::to_string(index) + " has its hip at the body centre and a non-finite home");
  }
  if (leg.home_local.x != 0.0f || leg.home_local.z != 0.0f) {
    return {leg.home_local.x, leg.home_local.z};
  }
  return {};  // hip and home both on the up axis: straight ahead
}

// 0 for angles atan2(x, z) in [0, pi) (straight ahead and the left side), 1 for [pi, 2 pi).
int half_of(const Direction& d) {
  return (d.x > 0.0 || (d.x == 0.0 && d.z > 0.0)) ? 0 : 1;
}

// True when a's angle atan2(x, z), taken in [0, 2 pi), is smaller than b's. Within one half the
// sign of the cross product decides; it is exact (see Direction), so equal directions compare
// equal however far from the centre they are.
bool angle_less(const Direction& a, const Direction& b) {
  const int half_a = half_of(a);
  const int half_b = half_of(b);
  if (half_a != half_b) return half_a < half_b;
  return a.z * b.x - a.x * b.z > 0.0;
}

void check_topology(const GaitTopology& topology, const char* function) {
  if (topology.leg_count < kMinLegs || topology.leg_count > kMaxLegs || topology.group_count < 2 ||
      topology.group_count > GaitTopology::kMaxGroups) {
    fail(function, "the topology has " + std::to_string(topology.leg_count) + " legs in " +
                       std::to_string(topology.group_count) +
                       " groups; build it with make_gait_topology()");
  }
}

void check_leg(const GaitTopology& topology, int leg, const char* function) {
  if (leg < 0 || leg >= topology.leg_count) {
    fail(function, "leg index " + std::to_string(leg) + " outside [0, " +
                       std::to_string(topology.leg_count) + ")");
  }
}

// may_lift() without the argument checks; `airborne` holds at least leg_count flags.
bool lift_allowed(const GaitTopology& topology, int leg, const bool* airborne) {
  if (airborne[leg]) return false;
  const int group = topology.group[static_cast<std::size_t>(leg)];
  int in_air = 0;
  for (int other = 0; other < topology.leg_count; ++other) {
    if (!airborne[other]) continue;
    ++in_air;
    if (topology.group[static_cast<std::size_t>(other)] != group) return false;
  }
  if (in_air + 1 > topology.max_airborne) return false;
  // Implied by the group rule (groups colour the ring); kept so the promise holds on its own.
  for (const int n : topology.neighbours_of(leg)) {
    if (airborne[n]) return false;
  }
  return true;
}

}  // namespace

bool GaitTopology::are_neighbours(int leg_a, int leg_b) const {
  check_leg(*this, leg_a, "GaitTopology::are_neighbours");
  check_leg(*this, leg_b, "GaitTopology::are_neighbours");
  for (const int n : neighbours_of(leg_a)) {
    if (n == leg_b) return true;
  }
  return false;
}

GaitTopology make_gait_topology(const SpiderConfig& config) {
  const int n = config.leg_count;
  if (n < kMinLegs || n > kMaxLegs) {
    fail("make_gait_topology", "leg_count must be in [" + std::to_string(kMinLegs) + ", " +
                                   std::to_string(kMaxLegs) + "], got " + std::to_string(n));
  }
  const float fraction = config.gait.max_airborne_fraction;
  if (!(fraction > 0.0f && fraction <= 0.5f)) {  // written so that NaN fails
    fail("make_gait_topology",
         "gait.max_airborne_fraction must be in (0, 0.5], got " + std::to_string(fraction));
  }

  GaitTopology topology;
  topology.leg_count = n;
  topology.max_airborne =
      std::max(1, static_cast<int>(std::floor(static_cast<double>(n) * fraction)));  // exact

  std::array<Direction, kMaxLegs> direction{};
  for (int leg = 0; leg < n; ++leg) {
    direction[static_cast<std::size_t>(leg)] =
        direction_of(config.legs[static_cast<std::size_t>(leg)], leg);
  }

  // Ring: legs by angle, equal angles by index (an insertion sort over legs taken in index order
  // is stable, so equal angles keep index order).
  for (int leg = 0; leg < n; ++leg) {
    int at = leg;
    const Direction& d = direction[static_cast<std::size_t>(leg)];
    while (at > 0 && angle_less(d, direction[static_cast<std::size_t>(topology.ring[at - 1])])) {
      topology.ring[static_cast<std::size_t>(at)] = topology.ring[static_cast<std::size_t>(at - 1)];
      --at;
    }
    topology.ring[static_cast<std::size_t>(at)] = leg;
  }

  std::array<int, kMaxLegs> position{};  // of each leg on the ring
  for (int p = 0; p < n; ++p) position[static_cast<std::size_t>(topology.ring[p])] = p;

  for (int p = 0; p < n; ++p) {
    const auto leg = static_cast<std::size_t>(topology.ring[static_cast<std::size_t>(p)]);
    const int before = topology.ring[static_cast<std::size_t>((p + n - 1) % n)];
    const int after = topology.ring[static_cast<std::size_t>((p + 1) % n)];
    topology.neighbours[leg][0] = before;
    topology.neighbours[leg][1] = after;
    topology.neighbour_count[leg] = before == after ? 1 : 2;  // a biped's one other leg
  }

  // Colours along the ring: alternating; an odd ring's last leg, between two legs of different
  // colours, takes a third. Shifted cyclically so that leg 0 is in group 0.
  const bool odd = n % 2 != 0;
  topology.group_count = odd ? 3 : 2;
  const auto colour = [&](int p) { return odd && p == n - 1 ? 2 : p % 2; };
  const int shift = colour(position[0]);
  for (int leg = 0; leg < n; ++leg) {
    topology.group[static_cast<std::size_t>(leg)] =
        (colour(position[static_cast<std::size_t>(leg)]) - shift + topology.group_count) %
        topology.group_count;
  }
  return topology;
}

bool may_lift(const GaitTopology& topology, int leg, std::span<const bool> airborne) {
  check_topology(topology, "may_lift");
  check_leg(topology, leg, "may_lift");
  if (airborne.size() != static_cast<std::size_t>(topology.leg_count)) {
    fail("may_lift", "airborne.size() must equal leg_count (" + std::to_string(topology.leg_count) +
                         "), got " + std::to_string(airborne.size()));
  }
  return lift_allowed(topology, leg, airborne.data());
}

int select_steps(const GaitTopology& topology, GaitState& state, std::span<const float> urgency,
                 std::span<const bool> airborne, std::span<bool> out_lift) {
  check_topology(topology, "select_steps");
  const int n = topology.leg_count;
  const auto size = static_cast<std::size_t>(n);
  if (urgency.size() != size || airborne.size() != size || out_lift.size() != size) {
    fail("select_steps", "urgency, airborne and out_lift must each have leg_count (" +
                             std::to_string(n) + ") elements");
  }
  if (state.priority_group < 0 || state.priority_group >= topology.group_count) {
    fail("select_steps", "state.priority_group " + std::to_string(state.priority_group) +
                             " outside [0, " + std::to_string(topology.group_count) + ")");
  }
  const auto wants = [&](int leg) { return !airborne[leg] && urgency[leg] > 0.0f; };  // NaN: no
  const auto group_of = [&](int leg) { return topology.group[static_cast<std::size_t>(leg)]; };

  // Working copy of who is in the air, growing as legs are chosen.
  std::array<bool, kMaxLegs> in_air{};
  for (int leg = 0; leg < n; ++leg) {
    in_air[static_cast<std::size_t>(leg)] = airborne[leg];
    out_lift[leg] = false;
  }

  // The first group around from the priority group that has a leg waiting is the only one that
  // may start steps now, even if its legs cannot lift yet.
  int group = -1;
  for (int k = 0; k < topology.group_count && group < 0; ++k) {
    const int candidate = (state.priority_group + k) % topology.group_count;
    for (int leg = 0; leg < n; ++leg) {
      if (group_of(leg) == candidate && wants(leg)) {
        group = candidate;
        break;
      }
    }
  }
  if (group < 0) return 0;

  // Most urgent first, ties to the lower index: repeated selection over at most kMaxLegs legs.
  int chosen = 0;
  while (true) {
    int best = -1;
    for (int leg = 0; leg < n; ++leg) {
      if (group_of(leg) != group || !wants(leg) || out_lift[leg]) continue;
      if (!lift_allowed(topology, leg, in_air.data())) continue;
      if (best < 0 || urgency[leg] > urgency[best]) best = leg;
    }
    if (best < 0) break;
    out_lift[best] = true;
    in_air[static_cast<std::size_t>(best)] = true;
    ++chosen;
  }
  if (chosen > 0) state.priority_group = (group + 1) % topology.group_count;
  return chosen;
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
