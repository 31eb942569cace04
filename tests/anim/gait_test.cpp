#include "skitter/anim/gait.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

using skitter::anim::GaitCoordinator;
using skitter::anim::GaitRestPolicy;
using ::testing::ElementsAre;

// The test's own model of the leg layout, from the spec: leg i is pair i/2, side i%2; neighbours
// are adjacent legs on one side and the two legs of a pair; group (pair + side) % 2.
bool model_neighbours(int a, int b) {
  const int pa = a / 2, sa = a % 2, pb = b / 2, sb = b % 2;
  return (sa == sb && std::abs(pa - pb) == 1) || (pa == pb && sa != sb);
}
int model_group(int leg) {
  return (leg / 2 + leg % 2) % 2;
}

std::vector<int> as_vector(std::span<const int> s) {
  return {s.begin(), s.end()};
}

//   0 - 1
//   |   |
//   2 - 3
TEST(GaitCoordinator, NeighboursFourLegsHandWorked) {
  const GaitCoordinator gait(4);
  EXPECT_THAT(as_vector(gait.neighbours(0)), ElementsAre(2, 1));
  EXPECT_THAT(as_vector(gait.neighbours(1)), ElementsAre(3, 0));
  EXPECT_THAT(as_vector(gait.neighbours(2)), ElementsAre(0, 3));
  EXPECT_THAT(as_vector(gait.neighbours(3)), ElementsAre(1, 2));
  // Diagonals: front-left with back-right, front-right with back-left.
  EXPECT_EQ(gait.group_of(0), 0);
  EXPECT_EQ(gait.group_of(3), 0);
  EXPECT_EQ(gait.group_of(1), 1);
  EXPECT_EQ(gait.group_of(2), 1);
  EXPECT_FALSE(gait.are_neighbours(0, 3));
  EXPECT_TRUE(gait.are_neighbours(0, 1));
}

//   0 - 1
//   |   |
//   2 - 3
//   |   |
//   4 - 5
TEST(GaitCoordinator, NeighboursSixLegsHandWorked) {
  const GaitCoordinator gait(6);
  EXPECT_THAT(as_vector(gait.neighbours(0)), ElementsAre(2, 1));
  EXPECT_THAT(as_vector(gait.neighbours(1)), ElementsAre(3, 0));
  EXPECT_THAT(as_vector(gait.neighbours(2)), ElementsAre(0, 4, 3));
  EXPECT_THAT(as_vector(gait.neighbours(3)), ElementsAre(1, 5, 2));
  EXPECT_THAT(as_vector(gait.neighbours(4)), ElementsAre(2, 5));
  EXPECT_THAT(as_vector(gait.neighbours(5)), ElementsAre(3, 4));
  // Tripods: {front-left, middle-right, back-left} and the mirror.
  const std::array<int, 6> expected_group = {0, 1, 1, 0, 0, 1};
  for (int leg = 0; leg < 6; ++leg) {
    EXPECT_EQ(gait.group_of(leg), expected_group[leg]) << leg;
  }
}

TEST(GaitCoordinator, NeighboursAndGroupsMatchModelForAllCounts) {
  for (int n : {4, 6, 8}) {
    const GaitCoordinator gait(n);
    EXPECT_EQ(gait.max_airborne(), n / 2);
    for (int a = 0; a < n; ++a) {
      EXPECT_EQ(gait.group_of(a), model_group(a));
      int count = 0;
      for (int b = 0; b < n; ++b) {
        EXPECT_EQ(gait.are_neighbours(a, b), model_neighbours(a, b)) << n << ": " << a << "," << b;
        count += model_neighbours(a, b) ? 1 : 0;
      }
      EXPECT_EQ(static_cast<int>(gait.neighbours(a).size()), count);
    }
  }
}

TEST(GaitCoordinator, InvalidLegCountsThrow) {
  for (int n : {0, 3, 10, -4, 2, 5, 7, 9}) {
    EXPECT_THROW(GaitCoordinator{n}, std::invalid_argument) << n;
  }
  EXPECT_NO_THROW(GaitCoordinator{});
  EXPECT_EQ(GaitCoordinator{}.leg_count(), 4);
}

TEST(GaitCoordinator, InvalidArgumentsThrow) {
  GaitCoordinator gait(4);
  std::array<bool, 4> airborne{};
  std::array<bool, 3> short_airborne{};
  std::array<float, 4> urgency{};
  std::array<float, 5> long_urgency{};
  std::array<bool, 4> lift{};
  std::array<bool, 2> short_lift{};
  EXPECT_THROW((void)gait.group_of(-1), std::invalid_argument);
  EXPECT_THROW((void)gait.group_of(4), std::invalid_argument);
  EXPECT_THROW((void)gait.neighbours(9), std::invalid_argument);
  EXPECT_THROW((void)gait.are_neighbours(0, 4), std::invalid_argument);
  EXPECT_THROW((void)gait.may_lift(4, airborne), std::invalid_argument);
  EXPECT_THROW((void)gait.may_lift(0, short_airborne), std::invalid_argument);
  EXPECT_THROW(gait.select_steps(long_urgency, airborne, lift), std::invalid_argument);
  EXPECT_THROW(gait.select_steps(urgency, short_airborne, lift), std::invalid_argument);
  EXPECT_THROW(gait.select_steps(urgency, airborne, short_lift), std::invalid_argument);
  EXPECT_THROW(gait.set_priority_group(2), std::invalid_argument);
  EXPECT_THROW(gait.set_priority_group(-1), std::invalid_argument);
}

// Every airborne combination, several urgency patterns and both priorities: whatever comes in,
// the selection never breaks a rule, and never stalls when nothing is in the air.
TEST(GaitCoordinator, ExhaustiveSelectionsKeepTheRules) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> positive(0.01f, 1.0f);
  for (int n : {4, 6, 8}) {
    // Urgency patterns: all urgent and equal, none, each leg alone, random mixes (some <= 0, NaN).
    std::vector<std::vector<float>> patterns;
    patterns.emplace_back(n, 1.0f);
    patterns.emplace_back(n, 0.0f);
    for (int leg = 0; leg < n; ++leg) {
      std::vector<float> u(n, -1.0f);
      u[leg] = 0.5f;
      patterns.push_back(u);
    }
    for (int r = 0; r < 6; ++r) {
      std::vector<float> u(n);
      for (int leg = 0; leg < n; ++leg) {
        const int kind = static_cast<int>(rng() % 4);
        u[leg] = kind == 0   ? 0.0f
                 : kind == 1 ? std::numeric_limits<float>::quiet_NaN()
                             : positive(rng);
      }
      patterns.push_back(u);
    }

    for (int mask = 0; mask < (1 << n); ++mask) {
      std::array<bool, 8> airborne{};
      int in_air = 0;
      for (int leg = 0; leg < n; ++leg) {
        airborne[leg] = (mask >> leg) & 1;
        in_air += airborne[leg] ? 1 : 0;
      }
      const std::span<const bool> airborne_view(airborne.data(), n);
      for (const std::vector<float>& urgency : patterns) {
        for (int priority : {0, 1}) {
          GaitCoordinator gait(n);
          gait.set_priority_group(priority);
          std::array<bool, 8> lift{};
          const int chosen = gait.select_steps(urgency, airborne_view, std::span(lift.data(), n));

          std::array<bool, 8> after = airborne;
          int lifted = 0, lifted_group = -1;
          bool mixed_groups = false;
          for (int leg = 0; leg < n; ++leg) {
            if (!lift[leg]) continue;
            ++lifted;
            after[leg] = true;
            EXPECT_FALSE(airborne[leg]);
            EXPECT_GT(urgency[leg], 0.0f);
            EXPECT_TRUE(gait.may_lift(leg, airborne_view));
            if (lifted_group >= 0 && lifted_group != model_group(leg)) mixed_groups = true;
            lifted_group = model_group(leg);
          }
          ASSERT_EQ(chosen, lifted);
          if (lifted == 0) {
            EXPECT_EQ(gait.priority_group(), priority);
            // Liveness: with everyone grounded, some urgent leg always goes.
            const bool any_urgent =
                std::any_of(urgency.begin(), urgency.end(), [](float u) { return u > 0.0f; });
            if (in_air == 0) {
              EXPECT_FALSE(any_urgent) << "stalled, n=" << n;
            }
            continue;
          }
          EXPECT_FALSE(mixed_groups);
          EXPECT_LE(in_air + lifted, n / 2);
          for (int leg = 0; leg < n; ++leg) {
            if (!lift[leg]) continue;
            for (int other = 0; other < n; ++other) {
              if (other != leg && after[other]) {
                EXPECT_FALSE(model_neighbours(leg, other));
              }
              // The other group may not be in the air when a group lifts.
              if (airborne[other]) {
                EXPECT_EQ(model_group(other), lifted_group);
              }
            }
          }
          // A group without priority goes only when no priority leg is waiting.
          if (lifted_group != priority) {
            for (int leg = 0; leg < n; ++leg) {
              if (model_group(leg) == priority) {
                EXPECT_FALSE(!airborne[leg] && urgency[leg] > 0.0f) << "priority leg " << leg;
              }
            }
          }
          EXPECT_EQ(gait.priority_group(), 1 - lifted_group);
        }
      }
    }
  }
}

// All legs always urgent; a step takes 3 coordination steps in the air. Every non-empty selection
// is a whole diagonal group, and the groups alternate.
TEST(GaitCoordinator, AllUrgentSelectionsAlternateGroups) {
  for (int n : {4, 6, 8}) {
    GaitCoordinator gait(n);
    const std::vector<float> urgency(n, 1.0f);
    std::array<int, 8> air_left{};
    std::vector<int> groups;
    for (int step = 0; step < 60; ++step) {
      std::array<bool, 8> airborne{};
      for (int leg = 0; leg < n; ++leg) airborne[leg] = air_left[leg] > 0;
      std::array<bool, 8> lift{};
      const int chosen =
          gait.select_steps(urgency, std::span(airborne.data(), n), std::span(lift.data(), n));
      if (chosen > 0) {
        EXPECT_EQ(chosen, n / 2);
        int group = -1;
        for (int leg = 0; leg < n; ++leg) {
          if (lift[leg]) {
            if (group < 0) group = model_group(leg);
            EXPECT_EQ(model_group(leg), group);
            air_left[leg] = 3;
          }
        }
        groups.push_back(group);
      }
      for (int leg = 0; leg < n; ++leg) {
        if (!lift[leg] && air_left[leg] > 0) --air_left[leg];
      }
    }
    ASSERT_GE(groups.size(), 10u);
    EXPECT_EQ(groups[0], 0);  // priority starts with group 0
    for (std::size_t i = 1; i < groups.size(); ++i) {
      EXPECT_NE(groups[i], groups[i - 1]) << i;
    }
  }
}

// 4 legs, priority 0. Hand-worked sequence:
//  1. only leg 1 (group 1) wants to step: group 0 has nobody waiting, so leg 1 goes; priority -> 0.
//  2. leg 1 in the air, leg 3 (group 0) wants to: blocked, the other group is in flight.
//  3. leg 1 landed; legs 3 and 2 want to: group 0 has priority, leg 3 goes (2 is its neighbour).
//  4. leg 3 in the air, leg 0 (group 0) and leg 2 (group 1) want to: priority is now 1, so leg 0
//     may not join group 0's flight while leg 2 waits; and leg 2 waits for group 0 to land.
TEST(GaitCoordinator, PriorityHandWorkedSequence) {
  GaitCoordinator gait(4);
  std::array<bool, 4> lift{};

  std::array<float, 4> urgency = {0, 1, 0, 0};
  std::array<bool, 4> airborne = {false, false, false, false};
  EXPECT_EQ(gait.select_steps(urgency, airborne, lift), 1);
  EXPECT_TRUE(lift[1]);
  EXPECT_EQ(gait.priority_group(), 0);

  urgency = {0, 0, 0, 1};
  airborne = {false, true, false, false};
  EXPECT_EQ(gait.select_steps(urgency, airborne, lift), 0);
  EXPECT_FALSE(gait.may_lift(3, airborne));

  urgency = {0, 0, 1, 2};
  airborne = {false, false, false, false};
  EXPECT_EQ(gait.select_steps(urgency, airborne, lift), 1);
  EXPECT_TRUE(lift[3]);
  EXPECT_EQ(gait.priority_group(), 1);

  urgency = {1, 0, 1, 0};
  airborne = {false, false, false, true};
  EXPECT_TRUE(gait.may_lift(0, airborne));  // the hard rules alone would allow it
  EXPECT_EQ(gait.select_steps(urgency, airborne, lift), 0);
  EXPECT_EQ(lift, (std::array<bool, 4>{false, false, false, false}));
}

TEST(GaitRestPolicy, AsksForRestStepOnlyWhenStoppedAndOffHome) {
  const GaitRestPolicy policy{
      .max_linear_speed = 0.05f, .max_angular_speed = 0.1f, .rest_tolerance = 0.02f};
  ASSERT_TRUE(policy.valid());
  EXPECT_NEAR(policy.rest_urgency(0.0f, 0.0f, 0.07f), 0.05f, 1e-7f);
  EXPECT_NEAR(policy.rest_urgency(-0.04f, 0.09f, 0.03f), 0.01f, 1e-7f);
  EXPECT_EQ(policy.rest_urgency(0.0f, 0.0f, 0.015f), 0.0f);  // within tolerance: at rest
  EXPECT_EQ(policy.rest_urgency(0.2f, 0.0f, 0.5f), 0.0f);    // walking: normal steps handle it
  EXPECT_EQ(policy.rest_urgency(0.0f, 0.5f, 0.5f), 0.0f);    // turning
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(policy.rest_urgency(nan, 0.0f, 0.5f), 0.0f);
  EXPECT_EQ(policy.rest_urgency(0.0f, nan, 0.5f), 0.0f);
  EXPECT_EQ(policy.rest_urgency(0.0f, 0.0f, nan), 0.0f);
  EXPECT_FALSE(policy.body_stopped(nan, 0.0f));
}

TEST(GaitRestPolicy, InvalidPolicyNeverAsks) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (GaitRestPolicy bad :
       {GaitRestPolicy{.max_linear_speed = -1.0f}, GaitRestPolicy{.max_angular_speed = nan},
        GaitRestPolicy{.rest_tolerance = -0.01f},
        GaitRestPolicy{.rest_tolerance = std::numeric_limits<float>::infinity()}}) {
    EXPECT_FALSE(bad.valid());
    EXPECT_EQ(bad.rest_urgency(0.0f, 0.0f, 1.0f), 0.0f);
  }
}

// The body has stopped with every foot off home. Rest urgencies go through the coordinator; a
// lifted foot lands at home two steps later. All feet come home, and the rules hold throughout.
TEST(GaitRestPolicy, FeetReturnHomeWhenTheBodyStops) {
  const GaitRestPolicy policy;
  for (int n : {4, 6, 8}) {
    GaitCoordinator gait(n);
    std::vector<float> offset(n);
    for (int leg = 0; leg < n; ++leg) offset[leg] = 0.05f + 0.01f * leg;
    std::array<int, 8> air_left{};
    int step = 0;
    for (; step < 100; ++step) {
      std::array<bool, 8> airborne{};
      bool all_home = true;
      for (int leg = 0; leg < n; ++leg) {
        airborne[leg] = air_left[leg] > 0;
        all_home = all_home && !airborne[leg] && offset[leg] <= policy.rest_tolerance;
      }
      if (all_home) break;
      std::vector<float> urgency(n);
      for (int leg = 0; leg < n; ++leg) urgency[leg] = policy.rest_urgency(0.0f, 0.0f, offset[leg]);
      std::array<bool, 8> lift{};
      gait.select_steps(urgency, std::span(airborne.data(), n), std::span(lift.data(), n));
      int in_air = 0;
      for (int leg = 0; leg < n; ++leg) {
        if (lift[leg]) air_left[leg] = 3;
        if (air_left[leg] > 0) {
          ++in_air;
          if (--air_left[leg] == 0) offset[leg] = 0.0f;  // landed on its home point
        }
      }
      EXPECT_LE(in_air, n / 2);
    }
    EXPECT_LT(step, 100) << "feet never came home, n=" << n;
    for (int leg = 0; leg < n; ++leg) {
      EXPECT_EQ(offset[leg], 0.0f);
    }
  }
}

}  // namespace
