#pragma once
// An independent statement of the gait rules the built-in spiders walked by before the ring
// topology (the old GaitCoordinator): 4, 6 or 8 legs in left/right pairs, leg i in pair i / 2 on
// side i % 2; neighbours are the adjacent legs on one side and the two legs of a pair (a ladder);
// two diagonal groups (pair + side) % 2; at most half the legs in the air; no leg lifts while a
// neighbour or a leg of the other group is in the air; the group without priority only starts
// steps while the priority group has no leg waiting; most urgent first, ties to the lower index;
// after a group lifts the other one has priority. The ring topology must give the same selections
// for these spiders. Shares no code with the implementation under test.

#include <array>
#include <cstdlib>
#include <span>

namespace skitter::anim::testing {

class LadderGait {
 public:
  explicit LadderGait(int leg_count) : n_(leg_count) {}

  int leg_count() const { return n_; }
  int group_of(int leg) const { return (leg / 2 + leg % 2) % 2; }
  bool neighbours(int a, int b) const {
    const int pa = a / 2, sa = a % 2, pb = b / 2, sb = b % 2;
    return (sa == sb && std::abs(pa - pb) == 1) || (pa == pb && sa != sb);
  }

  bool may_lift(int leg, std::span<const bool> airborne) const {
    if (airborne[leg]) return false;
    int up = 0;
    for (int other = 0; other < n_; ++other) {
      if (!airborne[other]) continue;
      ++up;
      if (group_of(other) != group_of(leg) || neighbours(leg, other)) return false;
    }
    return up + 1 <= n_ / 2;
  }

  // Writes lift[i] and returns how many legs lift; updates priority.
  int select(std::span<const float> urgency, std::span<const bool> airborne, std::span<bool> lift) {
    std::array<bool, 8> up{};
    for (int leg = 0; leg < n_; ++leg) up[leg] = airborne[leg];
    const auto wants = [&](int leg) { return !airborne[leg] && urgency[leg] > 0.0f; };
    for (int leg = 0; leg < n_; ++leg) lift[leg] = false;
    bool priority_waits = false;
    for (int leg = 0; leg < n_; ++leg) {
      priority_waits = priority_waits || (group_of(leg) == priority && wants(leg));
    }
    const int group = priority_waits ? priority : 1 - priority;
    int count = 0;
    for (;;) {
      int best = -1;
      for (int leg = 0; leg < n_; ++leg) {
        if (group_of(leg) != group || lift[leg] || !wants(leg)) continue;
        if (!may_lift(leg, std::span<const bool>(up.data(), n_))) continue;
        if (best < 0 || urgency[leg] > urgency[best]) best = leg;
      }
      if (best < 0) break;
      lift[best] = true;
      up[best] = true;
      ++count;
    }
    if (count > 0) priority = 1 - group;
    return count;
  }

  int priority = 0;

 private:
  int n_;
};

}  // namespace skitter::anim::testing
