#include "skitter/anim/gait.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gait_reference.hpp"
#include "skitter/anim/spider_config.hpp"

namespace skitter::anim {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::StartsWith;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// ---------------------------------------------------------------------------------------------
// Layouts

// Body space: +Z forward, +X left. The point `radius` out at `degrees` from straight ahead,
// counted towards the left (the angle atan2(x, z) of the spec).
glm::vec3 toward(double degrees, double radius) {
  const double a = degrees * std::numbers::pi / 180.0;
  return glm::vec3(static_cast<float>(radius * std::sin(a)), 0.0f,
                   static_cast<float>(radius * std::cos(a)));
}

// Leg i has its hip at hips[i] and its home twice as far out, on the ground.
SpiderConfig config_with_hips(const std::vector<glm::vec3>& hips) {
  SpiderConfig config;
  config.leg_count = static_cast<int>(hips.size());
  for (std::size_t i = 0; i < hips.size(); ++i) {
    config.legs[i].hip_local = hips[i];
    config.legs[i].home_local = 2.0f * hips[i] - glm::vec3(0.0f, config.rest_height, 0.0f);
  }
  return config;
}

// Leg i at degrees[i], radius[i] (or 0.2 m).
SpiderConfig config_with_angles(const std::vector<double>& degrees,
                                const std::vector<double>& radius = {}) {
  std::vector<glm::vec3> hips;
  for (std::size_t i = 0; i < degrees.size(); ++i) {
    hips.push_back(toward(degrees[i], i < radius.size() ? radius[i] : 0.2));
  }
  return config_with_hips(hips);
}

// Left/right pairs front to back (leg 2p + side, side 0 = left), pair p at degrees[p].
SpiderConfig paired_config(const std::vector<double>& degrees) {
  std::vector<double> all;
  for (const double d : degrees) {
    all.push_back(d);
    all.push_back(360.0 - d);
  }
  return config_with_angles(all);
}

std::vector<int> ring_of(const GaitTopology& t) {
  return {t.ring.begin(), t.ring.begin() + t.leg_count};
}
std::vector<int> groups_of(const GaitTopology& t) {
  return {t.group.begin(), t.group.begin() + t.leg_count};
}
std::vector<int> neighbours_of(const GaitTopology& t, int leg) {
  const std::span<const int> n = t.neighbours_of(leg);
  return {n.begin(), n.end()};
}

// ---------------------------------------------------------------------------------------------
// The test's own model of the spec, computed from the config with atan2 (the implementation
// compares directions exactly instead), used as the oracle for random layouts.

struct Model {
  int n = 0;
  int group_count = 0;
  int max_airborne = 0;
  std::vector<int> ring;
  std::vector<int> group;
  std::array<std::array<bool, kMaxLegs>, kMaxLegs> adjacent{};
};

double model_angle(const LegLayout& leg) {
  glm::vec3 d = leg.hip_local;
  if (d.x == 0.0f && d.z == 0.0f) d = leg.home_local;
  if (d.x == 0.0f && d.z == 0.0f) return 0.0;
  double a = std::atan2(static_cast<double>(d.x), static_cast<double>(d.z));
  if (a < 0.0) a += 2.0 * std::numbers::pi;
  return a;
}

Model model_of(const SpiderConfig& config) {
  Model m;
  m.n = config.leg_count;
  m.group_count = m.n % 2 == 0 ? 2 : 3;
  m.max_airborne = std::max(
      1,
      static_cast<int>(std::floor(m.n * static_cast<double>(config.gait.max_airborne_fraction))));
  std::vector<double> angle;
  for (int i = 0; i < m.n; ++i) {
    m.ring.push_back(i);
    angle.push_back(model_angle(config.legs[static_cast<std::size_t>(i)]));
  }
  std::stable_sort(m.ring.begin(), m.ring.end(), [&](int a, int b) { return angle[a] < angle[b]; });
  std::vector<int> colour(m.n);
  for (int p = 0; p < m.n; ++p) {
    const int leg = m.ring[p];
    const int next = m.ring[(p + 1) % m.n];
    if (leg != next) m.adjacent[leg][next] = m.adjacent[next][leg] = true;
    colour[leg] = (m.n % 2 == 1 && p == m.n - 1) ? 2 : p % 2;
  }
  for (int leg = 0; leg < m.n; ++leg) {
    m.group.push_back((colour[leg] - colour[0] + m.group_count) % m.group_count);
  }
  return m;
}

// The hard rules, straight from the spec.
bool model_may_lift(const Model& m, int leg, std::span<const bool> up) {
  if (up[leg]) return false;
  int in_air = 0;
  for (int other = 0; other < m.n; ++other) {
    if (!up[other]) continue;
    ++in_air;
    if (m.group[other] != m.group[leg] || m.adjacent[leg][other]) return false;
  }
  return in_air + 1 <= m.max_airborne;
}

// "" when the state keeps every rule, else what it breaks.
std::string broken_rule(const Model& m, std::span<const bool> up) {
  int in_air = 0;
  int group = -1;
  for (int leg = 0; leg < m.n; ++leg) {
    if (!up[leg]) continue;
    ++in_air;
    if (group >= 0 && m.group[leg] != group) return "two groups in the air";
    group = m.group[leg];
    for (int other = 0; other < m.n; ++other) {
      if (up[other] && m.adjacent[leg][other]) return "two neighbours in the air";
    }
  }
  if (in_air > m.max_airborne) return "more than max_airborne in the air";
  return "";
}

std::string leg_list(std::span<const bool> flags) {
  std::string s;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) s += (s.empty() ? "" : ",") + std::to_string(i);
  }
  return "{" + s + "}";
}

// Checks one select_steps() call against the spec; "" when it keeps every rule. `priority` is
// the state's priority group before the call, `priority_after` after it.
std::string check_selection(const Model& m, int priority, int priority_after,
                            std::span<const float> urgency, std::span<const bool> airborne,
                            std::span<const bool> lift, int chosen) {
  const auto wants = [&](int leg) { return !airborne[leg] && urgency[leg] > 0.0f; };
  const auto where = [&] {
    return " (airborne " + leg_list(airborne) + ", lift " + leg_list(lift) + ", priority " +
           std::to_string(priority) + ")";
  };
  std::array<bool, kMaxLegs> after{};
  std::copy(airborne.begin(), airborne.end(), after.begin());
  const std::span<const bool> after_view(after.data(), airborne.size());
  int lifted = 0;
  int lifted_group = -1;
  for (int leg = 0; leg < m.n; ++leg) {
    if (!lift[leg]) continue;
    if (!wants(leg)) return "leg " + std::to_string(leg) + " lifts without wanting to" + where();
    if (lifted_group >= 0 && m.group[leg] != lifted_group) return "two groups lift" + where();
    lifted_group = m.group[leg];
    after[leg] = true;
    ++lifted;
  }
  if (lifted != chosen) return "returned " + std::to_string(chosen) + where();
  if (lifted > 0) {
    const std::string rule = broken_rule(m, after_view);
    if (!rule.empty()) return rule + " after the lift" + where();
  }
  // Only the first group around from the priority group with a leg waiting may lift.
  int expected_group = -1;
  for (int k = 0; k < m.group_count && expected_group < 0; ++k) {
    const int g = (priority + k) % m.group_count;
    for (int leg = 0; leg < m.n; ++leg) {
      if (m.group[leg] == g && wants(leg)) expected_group = g;
    }
  }
  if (lifted > 0 && lifted_group != expected_group) {
    return "group " + std::to_string(lifted_group) + " lifts instead of group " +
           std::to_string(expected_group) + where();
  }
  const int expected_priority = lifted > 0 ? (lifted_group + 1) % m.group_count : priority;
  if (priority_after != expected_priority) {
    return "priority became " + std::to_string(priority_after) + where();
  }
  if (expected_group < 0) return "";
  for (int b = 0; b < m.n; ++b) {
    if (m.group[b] != expected_group || !wants(b) || lift[b]) continue;
    // Nothing that may still go is left behind (this includes: some leg always goes when
    // nothing is in the air)...
    if (model_may_lift(m, b, after_view)) {
      return "leg " + std::to_string(b) + " could still lift" + where();
    }
    // ...and a leg left behind for want of room is less urgent (or, as urgent, of a higher
    // index) than every leg that went.
    for (int a = 0; a < m.n; ++a) {
      if (!lift[a] || !(urgency[b] > urgency[a] || (urgency[b] == urgency[a] && b < a))) continue;
      std::array<bool, kMaxLegs> without_a = after;
      without_a[a] = false;
      if (model_may_lift(m, b, without_a)) {
        return "leg " + std::to_string(a) + " went before the more urgent leg " +
               std::to_string(b) + where();
      }
    }
  }
  return "";
}

void expect_matches_model(const GaitTopology& t, const Model& m) {
  ASSERT_EQ(t.leg_count, m.n);
  EXPECT_EQ(t.group_count, m.group_count);
  EXPECT_EQ(t.max_airborne, m.max_airborne);
  EXPECT_THAT(ring_of(t), ElementsAreArray(m.ring));
  EXPECT_THAT(groups_of(t), ElementsAreArray(m.group));
  for (int a = 0; a < m.n; ++a) {
    EXPECT_EQ(t.neighbour_count[a], m.n == 2 ? 1 : 2) << a;
    for (int b = 0; b < m.n; ++b) {
      EXPECT_EQ(t.are_neighbours(a, b), m.adjacent[a][b]) << a << "," << b;
    }
  }
  // What the model's colouring promises, spelled out.
  EXPECT_EQ(t.group[0], 0);
  std::vector<int> group_size(GaitTopology::kMaxGroups, 0);
  for (int leg = 0; leg < m.n; ++leg) {
    ASSERT_GE(t.group[leg], 0);
    ASSERT_LT(t.group[leg], t.group_count);
    ++group_size[t.group[leg]];
    for (const int n : t.neighbours_of(leg)) EXPECT_NE(t.group[leg], t.group[n]) << leg << "," << n;
  }
  for (int g = 0; g < t.group_count; ++g) EXPECT_GT(group_size[g], 0) << g;
  if (m.n % 2 == 1) {
    EXPECT_EQ(group_size[t.group[t.ring[m.n - 1]]], 1) << "the last ring leg is a group alone";
  }
}

// ---------------------------------------------------------------------------------------------
// Random layouts and walks

struct Layout {
  std::string name;
  SpiderConfig config;
};

// Pairs at random angles, left/right, listed pair by pair; an odd leg sits on the axis, ahead or
// behind.
SpiderConfig random_symmetric(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(5.0, 175.0), radius(0.05, 0.4);
  std::vector<double> pair_angles(static_cast<std::size_t>(n / 2));
  for (double& a : pair_angles) a = angle(rng);
  std::sort(pair_angles.begin(), pair_angles.end());
  std::vector<glm::vec3> hips;
  for (const double a : pair_angles) {
    const double r = radius(rng);
    hips.push_back(toward(a, r));
    hips.push_back(toward(360.0 - a, r));
  }
  if (n % 2 == 1) {
    hips.push_back(glm::vec3(0.0f, 0.0f, (rng() % 2 == 0 ? 1.0f : -1.0f) * 0.2f));
  }
  return config_with_hips(hips);
}

// Any angles and radii in any order; now and then a hip at the body centre (the home gives the
// direction) or a leg in exactly the direction of another.
SpiderConfig random_asymmetric(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(0.0, 360.0), radius(0.05, 0.4);
  std::vector<glm::vec3> hips;
  for (int i = 0; i < n; ++i) {
    const int kind = static_cast<int>(rng() % 10);
    if (kind == 0 && i > 0) {
      hips.push_back(hips[rng() % hips.size()] * (rng() % 2 == 0 ? 2.0f : 0.5f));
    } else {
      hips.push_back(toward(angle(rng), radius(rng)));
    }
  }
  SpiderConfig config = config_with_hips(hips);
  for (int i = 0; i < n; ++i) {
    if (rng() % 8 != 0) continue;
    LegLayout& leg = config.legs[static_cast<std::size_t>(i)];
    leg.home_local = toward(angle(rng), 0.5) - glm::vec3(0.0f, 0.26f, 0.0f);
    leg.hip_local = glm::vec3(0.0f, 0.05f, 0.0f);
  }
  return config;
}

std::vector<Layout> random_layouts(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> fraction(0.05f, 0.5f);
  std::vector<Layout> layouts;
  for (int i = 0; i < 3; ++i) {
    const bool symmetric = i == 0;
    Layout layout{(symmetric ? "symmetric " : "asymmetric ") + std::to_string(i),
                  symmetric ? random_symmetric(n, rng) : random_asymmetric(n, rng)};
    // The default share of legs in the air for the first two, a random one for the third.
    if (i == 2) layout.config.gait.max_airborne_fraction = fraction(rng);
    layouts.push_back(layout);
  }
  return layouts;
}

struct WalkResult {
  std::string violation;  // the first broken rule, "" if none
  std::array<int, kMaxLegs> steps{};
  int longest_wait = 0;                 // calls a leg spent grounded and wanting to step, at most
  std::vector<std::uint32_t> lift_log;  // per call: lift bits, then the priority after
};

// Planted feet drift off their targets at random speeds and want to step once past a threshold
// (so a leg that wants keeps wanting until it steps); airborne legs report random urgencies,
// which must be ignored; grounded legs below the threshold report 0, a negative number or NaN.
// A step lasts 1 to max_air calls.
WalkResult random_walk(const GaitTopology& t, const Model& m, std::uint32_t seed, int calls,
                       int max_air = 4) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const int n = t.leg_count;
  GaitState state;
  std::array<int, kMaxLegs> air_left{};
  std::array<float, kMaxLegs> drift{};
  std::array<float, kMaxLegs> speed{};
  std::array<int, kMaxLegs> waited{};
  for (int i = 0; i < n; ++i) {
    speed[i] = 0.05f + 0.3f * unit(rng);
    drift[i] = unit(rng);
  }
  WalkResult result;
  for (int call = 0; call < calls; ++call) {
    std::array<float, kMaxLegs> urgency{};
    std::array<bool, kMaxLegs> airborne{};
    for (int i = 0; i < n; ++i) {
      airborne[i] = air_left[i] > 0;
      if (airborne[i]) {
        urgency[i] = unit(rng) - 0.3f;
        continue;
      }
      drift[i] += speed[i] * (0.5f + unit(rng));
      urgency[i] = drift[i] - 1.0f;
      if (urgency[i] <= 0.0f) {
        const int r = static_cast<int>(rng() % 3);
        urgency[i] = r == 0 ? 0.0f : r == 1 ? kNaN : urgency[i];
      }
    }
    std::array<bool, kMaxLegs> lift{};
    lift.fill(true);  // select_steps must clear what it does not set
    const int priority = state.priority_group;
    const int chosen =
        select_steps(t, state, std::span<const float>(urgency.data(), n),
                     std::span<const bool>(airborne.data(), n), std::span<bool>(lift.data(), n));
    if (result.violation.empty()) {
      const std::string v = check_selection(
          m, priority, state.priority_group, std::span<const float>(urgency.data(), n),
          std::span<const bool>(airborne.data(), n), std::span<const bool>(lift.data(), n), chosen);
      if (!v.empty()) result.violation = "call " + std::to_string(call) + ": " + v;
    }
    std::uint32_t bits = 0;
    for (int i = 0; i < n; ++i) {
      if (lift[i]) {
        bits |= 1u << i;
        air_left[i] = 1 + static_cast<int>(rng() % static_cast<unsigned>(max_air));
        drift[i] = 0.0f;
        waited[i] = 0;
        ++result.steps[i];
      } else if (air_left[i] > 0) {
        --air_left[i];
      } else if (urgency[i] > 0.0f) {
        result.longest_wait = std::max(result.longest_wait, ++waited[i]);
      } else {
        waited[i] = 0;
      }
    }
    result.lift_log.push_back(bits);
    result.lift_log.push_back(static_cast<std::uint32_t>(state.priority_group));
  }
  return result;
}

// Expects `f` to throw anim::Error with a message naming the library.
void expect_invalid(const std::function<void()>& f, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << what << ": no exception";
  } catch (const anim::Error& e) {
    EXPECT_THAT(e.what(), StartsWith("skitter::anim::")) << what;
  } catch (...) {
    ADD_FAILURE() << what << ": not anim::Error";
  }
}

// ---------------------------------------------------------------------------------------------
// GaitTopology: hand-worked layouts

// The built-in quadruped: hips at 45 and 135 degrees, mirrored. Seen from above, front up:
//
//         front
//      0 ------ 1         ring 0, 2, 3, 1 (down the left, across the back, up the right);
//      |        |         each leg's neighbours are the ones before and after it on the ring:
//      |        |         the ring edges are the old ladder's edges.
//      2 ------ 3         groups: the diagonals {0, 3} = 0, {1, 2} = 1
//         back
TEST(GaitTopology, BuiltInFourLegsHandWorked) {
  const GaitTopology t = make_gait_topology(default_spider_config(4));
  EXPECT_EQ(t.leg_count, 4);
  EXPECT_EQ(t.group_count, 2);
  EXPECT_EQ(t.max_airborne, 2);
  EXPECT_THAT(ring_of(t), ElementsAre(0, 2, 3, 1));
  EXPECT_THAT(neighbours_of(t, 0), ElementsAre(1, 2));
  EXPECT_THAT(neighbours_of(t, 2), ElementsAre(0, 3));
  EXPECT_THAT(neighbours_of(t, 3), ElementsAre(2, 1));
  EXPECT_THAT(neighbours_of(t, 1), ElementsAre(3, 0));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 1, 1, 0));
  EXPECT_TRUE(t.are_neighbours(0, 1));
  EXPECT_TRUE(t.are_neighbours(1, 0));
  EXPECT_FALSE(t.are_neighbours(0, 3));
  EXPECT_FALSE(t.are_neighbours(0, 0));
}

// The built-in hexapod: pairs at 40, 90 and 140 degrees.
//
//         front
//      0 ------ 1         ring 0, 2, 4, 5, 3, 1
//      |        |
//      2        3         2 and 3 are no longer neighbours (they were pair partners), but they
//      |        |         are in different groups, so they never were in the air together
//      4 ------ 5         groups: the tripods {0, 3, 4} = 0, {1, 2, 5} = 1
//         back
TEST(GaitTopology, BuiltInSixLegsHandWorked) {
  const GaitTopology t = make_gait_topology(default_spider_config(6));
  EXPECT_EQ(t.group_count, 2);
  EXPECT_EQ(t.max_airborne, 3);
  EXPECT_THAT(ring_of(t), ElementsAre(0, 2, 4, 5, 3, 1));
  EXPECT_THAT(neighbours_of(t, 0), ElementsAre(1, 2));
  EXPECT_THAT(neighbours_of(t, 2), ElementsAre(0, 4));
  EXPECT_THAT(neighbours_of(t, 4), ElementsAre(2, 5));
  EXPECT_THAT(neighbours_of(t, 5), ElementsAre(4, 3));
  EXPECT_THAT(neighbours_of(t, 3), ElementsAre(5, 1));
  EXPECT_THAT(neighbours_of(t, 1), ElementsAre(3, 0));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 1, 1, 0, 0, 1));
  EXPECT_FALSE(t.are_neighbours(2, 3));
}

// The built-in octopod: pairs at 35, 72, 108 and 145 degrees.
//
//         front
//      0 ------ 1         ring 0, 2, 4, 6, 7, 5, 3, 1
//      |        |
//      2        3         groups alternate around the ring:
//      |        |           {0, 3, 4, 7} = 0, {1, 2, 5, 6} = 1
//      4        5
//      |        |
//      6 ------ 7
//         back
TEST(GaitTopology, BuiltInEightLegsHandWorked) {
  const GaitTopology t = make_gait_topology(default_spider_config(8));
  EXPECT_EQ(t.group_count, 2);
  EXPECT_EQ(t.max_airborne, 4);
  EXPECT_THAT(ring_of(t), ElementsAre(0, 2, 4, 6, 7, 5, 3, 1));
  EXPECT_THAT(neighbours_of(t, 0), ElementsAre(1, 2));
  EXPECT_THAT(neighbours_of(t, 2), ElementsAre(0, 4));
  EXPECT_THAT(neighbours_of(t, 4), ElementsAre(2, 6));
  EXPECT_THAT(neighbours_of(t, 6), ElementsAre(4, 7));
  EXPECT_THAT(neighbours_of(t, 7), ElementsAre(6, 5));
  EXPECT_THAT(neighbours_of(t, 5), ElementsAre(7, 3));
  EXPECT_THAT(neighbours_of(t, 3), ElementsAre(5, 1));
  EXPECT_THAT(neighbours_of(t, 1), ElementsAre(3, 0));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 1, 1, 0, 0, 1, 1, 0));
}

// The groups the built-in spiders walked with before: leg (pair p, side s) in group (p + s) % 2.
TEST(GaitTopology, BuiltInSpidersKeepTheOldDiagonalGroups) {
  for (const int n : {4, 6, 8}) {
    const GaitTopology t = make_gait_topology(default_spider_config(n));
    const testing::LadderGait old(n);
    for (int leg = 0; leg < n; ++leg) {
      EXPECT_EQ(t.group[leg], old.group_of(leg)) << n << " legs, leg " << leg;
      EXPECT_EQ(t.group[leg], (leg / 2 + leg % 2) % 2) << n << " legs, leg " << leg;
      // Every ring edge is an edge of the old ladder.
      for (const int other : t.neighbours_of(leg)) EXPECT_TRUE(old.neighbours(leg, other));
    }
    expect_matches_model(t, model_of(default_spider_config(n)));
  }
}

// A biped, right leg listed first: each leg's one neighbour is the other; one foot at a time.
TEST(GaitTopology, TwoLegs) {
  const GaitTopology t = make_gait_topology(config_with_angles({270.0, 90.0}));
  EXPECT_EQ(t.leg_count, 2);
  EXPECT_EQ(t.group_count, 2);
  EXPECT_EQ(t.max_airborne, 1);
  EXPECT_THAT(ring_of(t), ElementsAre(1, 0));  // the left leg (90 degrees) comes first
  EXPECT_THAT(neighbours_of(t, 0), ElementsAre(1));
  EXPECT_THAT(neighbours_of(t, 1), ElementsAre(0));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 1));
  EXPECT_TRUE(t.are_neighbours(0, 1));
}

// Three legs at 240, 0 and 120 degrees: ring 1, 2, 0 (by angle from straight ahead); every leg
// is its own group and the neighbour of both others. Colours in ring order 0, 1, 2 (legs 1, 2,
// 0), shifted so that leg 0 is group 0: legs 0, 1, 2 get groups 0, 1, 2, and priority walks
// around the ring: 0 (240) -> 1 (0) -> 2 (120).
TEST(GaitTopology, ThreeLegs) {
  const GaitTopology t = make_gait_topology(config_with_angles({240.0, 0.0, 120.0}));
  EXPECT_EQ(t.group_count, 3);
  EXPECT_EQ(t.max_airborne, 1);
  EXPECT_THAT(ring_of(t), ElementsAre(1, 2, 0));
  EXPECT_THAT(neighbours_of(t, 1), ElementsAre(0, 2));
  EXPECT_THAT(neighbours_of(t, 2), ElementsAre(1, 0));
  EXPECT_THAT(neighbours_of(t, 0), ElementsAre(2, 1));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 1, 2));
}

// A regular pentagon with leg 0 straight ahead, listed counter-clockwise (seen from above):
//
//              0
//          1       4      ring 0, 1, 2, 3, 4; colours alternate 0, 1, 0, 1 and the last ring
//           2     3       leg (4) takes the third: groups {0, 2}, {1, 3}, {4}
TEST(GaitTopology, FiveLegsSymmetric) {
  const GaitTopology t = make_gait_topology(config_with_angles({0.0, 72.0, 144.0, 216.0, 288.0}));
  EXPECT_EQ(t.group_count, 3);
  EXPECT_EQ(t.max_airborne, 2);
  EXPECT_THAT(ring_of(t), ElementsAre(0, 1, 2, 3, 4));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 1, 0, 1, 2));
  EXPECT_THAT(neighbours_of(t, 0), ElementsAre(4, 1));
  EXPECT_THAT(neighbours_of(t, 4), ElementsAre(3, 0));
}

// Three legs on the left, two on the right, uneven angles and radii, listed in scrambled order:
//
//   leg   0    1    2    3    4         seen from above:         2     3
//   deg  100  200   20  300  150                             0
//   side  L    R    L    R    L                                4      1
//
// Ring by angle: 2 (20), 0 (100), 4 (150), 1 (200), 3 (300). Colours along it 0, 1, 0, 1 and 2
// for the last, leg 3. Leg 0 has colour 1, so the colours shift by one (c - 1 mod 3):
// legs 0..4 get groups 0, 0, 2, 1, 2.
TEST(GaitTopology, FiveLegsAsymmetricScrambled) {
  const SpiderConfig config =
      config_with_angles({100.0, 200.0, 20.0, 300.0, 150.0}, {0.2, 0.35, 0.12, 0.3, 0.25});
  const GaitTopology t = make_gait_topology(config);
  EXPECT_EQ(t.group_count, 3);
  EXPECT_EQ(t.max_airborne, 2);
  EXPECT_THAT(ring_of(t), ElementsAre(2, 0, 4, 1, 3));
  EXPECT_THAT(neighbours_of(t, 2), ElementsAre(3, 0));
  EXPECT_THAT(neighbours_of(t, 0), ElementsAre(2, 4));
  EXPECT_THAT(neighbours_of(t, 4), ElementsAre(0, 1));
  EXPECT_THAT(neighbours_of(t, 1), ElementsAre(4, 3));
  EXPECT_THAT(neighbours_of(t, 3), ElementsAre(1, 2));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 0, 2, 1, 2));
  expect_matches_model(t, model_of(config));
}

// Six pairs, listed like the built-in spiders: ring 0, 2, ..., 10, 11, 9, ..., 1 and the
// diagonal groups (p + s) % 2, as for any even number of pairs.
TEST(GaitTopology, TwelveLegsSymmetric) {
  const SpiderConfig config = paired_config({20.0, 45.0, 70.0, 110.0, 135.0, 160.0});
  const GaitTopology t = make_gait_topology(config);
  EXPECT_EQ(t.max_airborne, 6);
  EXPECT_THAT(ring_of(t), ElementsAre(0, 2, 4, 6, 8, 10, 11, 9, 7, 5, 3, 1));
  for (int leg = 0; leg < 12; ++leg) EXPECT_EQ(t.group[leg], (leg / 2 + leg % 2) % 2) << leg;
  expect_matches_model(t, model_of(config));
}

// Seven legs on the left, five on the right, scrambled:
//
//   leg   0    1    2    3    4    5    6    7    8    9   10   11
//   deg  105  340   10  235   55  170  300   80  200   35  260  140
//
// Ring: 2 (10), 9 (35), 4 (55), 7 (80), 0 (105), 11 (140), 5 (170), 8 (200), 3 (235),
// 10 (260), 6 (300), 1 (340); leg 0 is at an even place, so groups alternate 0, 1 from leg 2.
TEST(GaitTopology, TwelveLegsAsymmetricScrambled) {
  const SpiderConfig config = config_with_angles(
      {105.0, 340.0, 10.0, 235.0, 55.0, 170.0, 300.0, 80.0, 200.0, 35.0, 260.0, 140.0},
      {0.2, 0.3, 0.1, 0.25, 0.15, 0.35, 0.2, 0.3, 0.1, 0.25, 0.15, 0.35});
  const GaitTopology t = make_gait_topology(config);
  EXPECT_EQ(t.group_count, 2);
  EXPECT_EQ(t.max_airborne, 6);
  EXPECT_THAT(ring_of(t), ElementsAre(2, 9, 4, 7, 0, 11, 5, 8, 3, 10, 6, 1));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 1, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1));
  EXPECT_THAT(neighbours_of(t, 0), ElementsAre(7, 11));
  EXPECT_THAT(neighbours_of(t, 2), ElementsAre(1, 9));
  EXPECT_THAT(neighbours_of(t, 1), ElementsAre(6, 2));
  expect_matches_model(t, model_of(config));
}

TEST(GaitTopology, SixteenLegsSymmetric) {
  const SpiderConfig config = paired_config({15.0, 35.0, 55.0, 75.0, 105.0, 125.0, 145.0, 165.0});
  const GaitTopology t = make_gait_topology(config);
  EXPECT_EQ(t.max_airborne, 8);
  EXPECT_THAT(ring_of(t), ElementsAre(0, 2, 4, 6, 8, 10, 12, 14, 15, 13, 11, 9, 7, 5, 3, 1));
  for (int leg = 0; leg < 16; ++leg) EXPECT_EQ(t.group[leg], (leg / 2 + leg % 2) % 2) << leg;
  expect_matches_model(t, model_of(config));
}

// Nine legs on the left, seven on the right, at uneven angles; the leg at the k-th smallest
// angle is ring[k] below, so that is the ring. Leg 0 is at an odd place (3): the colours swap,
// so that leg 0 is group 0.
TEST(GaitTopology, SixteenLegsAsymmetricScrambled) {
  const std::vector<double> sorted_degrees = {8.0,   20.0,  33.0,  51.0,  70.0,  94.0,
                                              118.0, 141.0, 166.0, 190.0, 215.0, 243.0,
                                              262.0, 288.0, 316.0, 349.0};
  const std::vector<int> ring = {5, 12, 9, 0, 14, 3, 7, 1, 15, 10, 2, 6, 13, 4, 11, 8};
  std::vector<double> degrees(16);
  std::vector<double> radius(16);
  for (std::size_t k = 0; k < 16; ++k) {
    degrees[ring[k]] = sorted_degrees[k];
    radius[ring[k]] = 0.1 + 0.02 * static_cast<double>((k * 7) % 11);
  }
  const SpiderConfig config = config_with_angles(degrees, radius);
  const GaitTopology t = make_gait_topology(config);
  EXPECT_EQ(t.group_count, 2);
  EXPECT_EQ(t.max_airborne, 8);
  EXPECT_THAT(ring_of(t), ElementsAreArray(ring));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 0, 1, 0, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 1, 1));
  EXPECT_THAT(neighbours_of(t, 0), ElementsAre(9, 14));
  EXPECT_THAT(neighbours_of(t, 5), ElementsAre(8, 12));
  expect_matches_model(t, model_of(config));
}

// Hips at the body centre have no direction of their own: the home point gives it. Here every
// hip is on the up axis and the homes sit where the built-in quadruped's are.
TEST(GaitTopology, HipAtTheBodyCentreUsesTheHomeDirection) {
  SpiderConfig config = default_spider_config(4);
  for (int leg = 0; leg < 4; ++leg) config.legs[leg].hip_local = glm::vec3(0.0f, 0.05f, 0.0f);
  GaitTopology t = make_gait_topology(config);
  EXPECT_THAT(ring_of(t), ElementsAre(0, 2, 3, 1));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 1, 1, 0));

  // One centred hip among others: leg 1's home at 200 degrees puts it between 2 (150) and 3 (300).
  config = config_with_angles({30.0, 90.0, 150.0, 300.0});
  config.legs[1].hip_local = glm::vec3(0.0f);
  config.legs[1].home_local = toward(200.0, 0.5) - glm::vec3(0.0f, 0.26f, 0.0f);
  t = make_gait_topology(config);
  EXPECT_THAT(ring_of(t), ElementsAre(0, 2, 1, 3));
  expect_matches_model(t, model_of(config));

  // Hip and home both on the axis: straight ahead, first on the ring.
  config.legs[2].hip_local = glm::vec3(0.0f, 0.1f, 0.0f);
  config.legs[2].home_local = glm::vec3(0.0f, -0.26f, 0.0f);
  t = make_gait_topology(config);
  EXPECT_THAT(ring_of(t), ElementsAre(2, 0, 1, 3));
}

// The ring starts straight ahead and runs down the left side (+X) first; a hip a hair to the
// right of straight ahead is last. Heights do not matter.
TEST(GaitTopology, RingStartsStraightAheadAndRunsDownTheLeft) {
  const SpiderConfig config = config_with_hips({
      glm::vec3(-0.2f, 0.0f, 0.0f),    // 0: right
      glm::vec3(-1e-6f, 0.3f, 0.2f),   // 1: just right of straight ahead
      glm::vec3(0.0f, 0.0f, -0.2f),    // 2: straight behind
      glm::vec3(0.2f, -0.1f, 0.0f),    // 3: left
      glm::vec3(0.0f, 0.0f, 0.2f),     // 4: straight ahead
      glm::vec3(-1e-6f, 0.0f, -0.2f),  // 5: just right of straight behind
  });
  const GaitTopology t = make_gait_topology(config);
  EXPECT_THAT(ring_of(t), ElementsAre(4, 3, 2, 5, 0, 1));
  expect_matches_model(t, model_of(config));
}

// Legs in exactly the same direction go by index, however far out each is.
TEST(GaitTopology, EqualAnglesGoByLegIndex) {
  const glm::vec3 left_front(0.1f, 0.0f, 0.3f);
  for (const float near : {1.0f, 4.0f}) {
    const SpiderConfig config = config_with_hips({
        glm::vec3(-0.2f, 0.0f, 0.0f),  // 0: right
        left_front * near,             // 1
        glm::vec3(0.0f, 0.0f, -0.2f),  // 2: behind
        left_front * (5.0f - near),    // 3: same direction as 1
        left_front * 0.5f,             // 4: and again
    });
    const GaitTopology t = make_gait_topology(config);
    EXPECT_THAT(ring_of(t), ElementsAre(1, 3, 4, 2, 0)) << near;
  }
  // All in one direction: the ring is the index order.
  const SpiderConfig same =
      config_with_hips({left_front, left_front * 2.0f, left_front * 0.25f, left_front * 8.0f});
  const GaitTopology t = make_gait_topology(same);
  EXPECT_THAT(ring_of(t), ElementsAre(0, 1, 2, 3));
  EXPECT_THAT(groups_of(t), ElementsAre(0, 1, 0, 1));
}

TEST(GaitTopology, MaxAirborneFollowsTheFraction) {
  SpiderConfig config = default_spider_config(8);
  config.gait.max_airborne_fraction = 0.25f;
  EXPECT_EQ(make_gait_topology(config).max_airborne, 2);
  config.gait.max_airborne_fraction = 0.3f;
  EXPECT_EQ(make_gait_topology(config).max_airborne, 2);  // floor(2.4)
  config.gait.max_airborne_fraction = 0.05f;
  EXPECT_EQ(make_gait_topology(config).max_airborne, 1);  // at least one
  SpiderConfig five = config_with_angles({0.0, 72.0, 144.0, 216.0, 288.0});
  EXPECT_EQ(make_gait_topology(five).max_airborne, 2);  // floor(2.5)
  five.gait.max_airborne_fraction = 0.2f;
  EXPECT_EQ(make_gait_topology(five).max_airborne, 1);
}

TEST(GaitTopology, InvalidConfigsThrow) {
  for (const int n : {0, 1, 17, -4, 100}) {
    SpiderConfig config = default_spider_config(4);
    config.leg_count = n;
    expect_invalid([&] { (void)make_gait_topology(config); }, "leg_count " + std::to_string(n));
  }
  for (const float f : {0.0f, -0.1f, 0.51f, 1.0f, kNaN}) {
    SpiderConfig config = default_spider_config(6);
    config.gait.max_airborne_fraction = f;
    expect_invalid([&] { (void)make_gait_topology(config); }, "fraction " + std::to_string(f));
  }
  SpiderConfig config = default_spider_config(4);
  config.legs[2].hip_local.z = kNaN;
  expect_invalid([&] { (void)make_gait_topology(config); }, "NaN hip");
  config = default_spider_config(4);
  config.legs[3].hip_local.x = std::numeric_limits<float>::infinity();
  expect_invalid([&] { (void)make_gait_topology(config); }, "infinite hip");
  config = default_spider_config(4);
  config.legs[1].hip_local = glm::vec3(0.0f);
  config.legs[1].home_local.x = kNaN;
  expect_invalid([&] { (void)make_gait_topology(config); }, "centred hip, NaN home");
  // A home that gives no direction is not looked at.
  config = default_spider_config(4);
  config.legs[1].home_local.x = kNaN;
  EXPECT_NO_THROW((void)make_gait_topology(config));
}

TEST(GaitTopology, AreNeighboursChecksItsLegs) {
  const GaitTopology t = make_gait_topology(default_spider_config(6));
  expect_invalid([&] { (void)t.are_neighbours(-1, 0); }, "leg -1");
  expect_invalid([&] { (void)t.are_neighbours(0, 6); }, "leg 6");
  expect_invalid([&] { (void)GaitTopology{}.are_neighbours(0, 0); }, "empty topology");
}

// For every leg count and random layouts (symmetric, asymmetric, scrambled, centred hips, equal
// directions, random max_airborne fractions), the topology is the spec's: ring by atan2, ring
// neighbours, colours alternating (a third for an odd ring's last leg) with leg 0 in group 0.
// Relisting the legs in another order relists the ring and the groups the same way.
TEST(GaitTopology, RandomLayoutsForEveryLegCountMatchTheSpec) {
  for (int n = kMinLegs; n <= kMaxLegs; ++n) {
    for (std::uint32_t seed = 0; seed < 20; ++seed) {
      for (const Layout& layout : random_layouts(n, 1000u * static_cast<std::uint32_t>(n) + seed)) {
        SCOPED_TRACE(std::to_string(n) + " legs, seed " + std::to_string(seed) + ", " +
                     layout.name);
        const GaitTopology t = make_gait_topology(layout.config);
        expect_matches_model(t, model_of(layout.config));

        // Reverse the listing: leg i becomes leg n-1-i (ties then reverse too, so skip them).
        SpiderConfig reversed = layout.config;
        for (int i = 0; i < n; ++i) reversed.legs[i] = layout.config.legs[n - 1 - i];
        const GaitTopology r = make_gait_topology(reversed);
        bool ties = false;
        for (int p = 0; p < n; ++p) {
          ties = ties || model_angle(layout.config.legs[t.ring[p]]) ==
                             model_angle(layout.config.legs[t.ring[(p + 1) % n]]);
        }
        if (ties) continue;
        // The same ring, and the same partition into groups up to their numbers (with an odd
        // ring, the same leg alone).
        for (int p = 0; p < n; ++p) EXPECT_EQ(r.ring[p], n - 1 - t.ring[p]);
        for (int a = 0; a < n; ++a) {
          for (int b = 0; b < n; ++b) {
            EXPECT_EQ(t.group[a] == t.group[b], r.group[n - 1 - a] == r.group[n - 1 - b]);
          }
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// GaitSelect

TEST(GaitSelect, InvalidArgumentsThrow) {
  const GaitTopology t = make_gait_topology(default_spider_config(4));
  GaitState state;
  std::array<bool, 4> airborne{};
  std::array<bool, 3> short_airborne{};
  std::array<float, 4> urgency{};
  std::array<float, 5> long_urgency{};
  std::array<bool, 4> lift{};
  std::array<bool, 2> short_lift{};
  expect_invalid([&] { (void)may_lift(t, -1, airborne); }, "may_lift leg -1");
  expect_invalid([&] { (void)may_lift(t, 4, airborne); }, "may_lift leg 4");
  expect_invalid([&] { (void)may_lift(t, 0, short_airborne); }, "may_lift short airborne");
  expect_invalid([&] { (void)select_steps(t, state, long_urgency, airborne, lift); },
                 "long urgency");
  expect_invalid([&] { (void)select_steps(t, state, urgency, short_airborne, lift); },
                 "short airborne");
  expect_invalid([&] { (void)select_steps(t, state, urgency, airborne, short_lift); },
                 "short lift");
  for (const int priority : {-1, 2}) {
    GaitState bad{priority};
    expect_invalid([&] { (void)select_steps(t, bad, urgency, airborne, lift); },
                   "priority " + std::to_string(priority));
  }
  GaitState three{2};
  const GaitTopology five = make_gait_topology(config_with_angles({0, 72, 144, 216, 288}));
  std::array<float, 5> u5{};
  std::array<bool, 5> a5{}, l5{};
  EXPECT_NO_THROW((void)select_steps(five, three, u5, a5, l5));
  const GaitTopology empty;
  GaitState fresh;
  expect_invalid([&] { (void)may_lift(empty, 0, {}); }, "empty topology may_lift");
  expect_invalid([&] { (void)select_steps(empty, fresh, {}, {}, {}); }, "empty topology select");
}

// 4 legs, priority 0 (groups {0, 3} and {1, 2}). Hand-worked, as for the old coordinator:
//  1. only leg 1 (group 1) wants to step: group 0 has nobody waiting, so leg 1 goes; priority 0.
//  2. leg 1 in the air, leg 3 (group 0) wants to: blocked, the other group is in flight.
//  3. leg 1 landed; legs 3 and 2 want to: group 0 has priority, leg 3 goes (2 is its neighbour,
//     and in the other group); priority 1.
//  4. leg 3 in the air, legs 0 (group 0) and 2 (group 1) want to: leg 0 may not join group 0's
//     flight while leg 2, of the priority group, waits; and leg 2 waits for group 0 to land.
TEST(GaitSelect, PriorityHandWorkedSequence) {
  const GaitTopology t = make_gait_topology(default_spider_config(4));
  GaitState state;
  std::array<bool, 4> lift{};

  std::array<float, 4> urgency = {0, 1, 0, 0};
  std::array<bool, 4> airborne = {false, false, false, false};
  EXPECT_EQ(select_steps(t, state, urgency, airborne, lift), 1);
  EXPECT_THAT(lift, ElementsAre(false, true, false, false));
  EXPECT_EQ(state.priority_group, 0);

  urgency = {0, 0, 0, 1};
  airborne = {false, true, false, false};
  EXPECT_EQ(select_steps(t, state, urgency, airborne, lift), 0);
  EXPECT_FALSE(may_lift(t, 3, airborne));

  urgency = {0, 0, 1, 2};
  airborne = {false, false, false, false};
  EXPECT_EQ(select_steps(t, state, urgency, airborne, lift), 1);
  EXPECT_THAT(lift, ElementsAre(false, false, false, true));
  EXPECT_EQ(state.priority_group, 1);

  urgency = {1, 0, 1, 0};
  airborne = {false, false, false, true};
  EXPECT_TRUE(may_lift(t, 0, airborne));  // the hard rules alone would allow it
  EXPECT_EQ(select_steps(t, state, urgency, airborne, lift), 0);
  EXPECT_THAT(lift, ElementsAre(false, false, false, false));
  EXPECT_EQ(state.priority_group, 1);
}

// 8 legs with room for only two in the air: group 0 = {0, 3, 4, 7}; the most urgent go first,
// ties to the lower index.
TEST(GaitSelect, MostUrgentFirstTiesToTheLowerIndex) {
  SpiderConfig config = default_spider_config(8);
  config.gait.max_airborne_fraction = 0.25f;
  const GaitTopology t = make_gait_topology(config);
  ASSERT_EQ(t.max_airborne, 2);
  GaitState state;
  const std::array<float, 8> urgency = {0.4f, 0, 0, 0.2f, 0.4f, 0, 0, 0.9f};
  const std::array<bool, 8> airborne{};
  std::array<bool, 8> lift{};
  EXPECT_EQ(select_steps(t, state, urgency, airborne, lift), 2);
  EXPECT_THAT(lift, ElementsAre(true, false, false, false, false, false, false, true));
  EXPECT_EQ(state.priority_group, 1);
}

// Runs `calls` calls with every leg always wanting to step; a lifted leg is in the air for
// `air` calls. Returns the groups of the non-empty selections; each must be a whole group.
std::vector<int> all_urgent_groups(const GaitTopology& t, int calls, int air) {
  GaitState state;
  std::array<int, kMaxLegs> air_left{};
  std::array<float, kMaxLegs> urgency{};
  urgency.fill(1.0f);
  std::vector<int> groups;
  const auto n = static_cast<std::size_t>(t.leg_count);
  for (int call = 0; call < calls; ++call) {
    std::array<bool, kMaxLegs> airborne{};
    for (std::size_t i = 0; i < n; ++i) airborne[i] = air_left[i] > 0;
    std::array<bool, kMaxLegs> lift{};
    const int chosen =
        select_steps(t, state, std::span<const float>(urgency.data(), n),
                     std::span<const bool>(airborne.data(), n), std::span<bool>(lift.data(), n));
    if (chosen > 0) {
      int group = -1;
      int size = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (lift[i]) {
          if (group < 0) group = t.group[i];
          EXPECT_EQ(t.group[i], group) << "leg " << i;
          air_left[i] = air;
        }
      }
      for (std::size_t i = 0; i < n; ++i) size += t.group[i] == group ? 1 : 0;
      EXPECT_EQ(chosen, std::min(size, t.max_airborne)) << "a whole group lifts";
      groups.push_back(group);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!lift[i] && air_left[i] > 0) --air_left[i];
    }
  }
  return groups;
}

// A biped steps one foot at a time, the feet taking turns; the next lifts as the other lands.
TEST(GaitSelect, TwoLegsStepOneFootAtATimeAlternating) {
  const GaitTopology t = make_gait_topology(config_with_angles({90.0, 270.0}));
  GaitState state;
  std::array<int, 2> air_left{};
  std::vector<int> lifted;
  for (int call = 0; call < 12; ++call) {
    std::array<bool, 2> airborne = {air_left[0] > 0, air_left[1] > 0};
    std::array<bool, 2> lift{};
    const std::array<float, 2> urgency = {1.0f, 1.0f};
    const int chosen = select_steps(t, state, urgency, airborne, lift);
    EXPECT_LE(chosen, 1);
    for (int i = 0; i < 2; ++i) {
      if (lift[i]) {
        lifted.push_back(i);
        air_left[i] = 2;
      } else if (air_left[i] > 0) {
        --air_left[i];
      }
      EXPECT_FALSE((air_left[0] > 0) && (air_left[1] > 0)) << call;
    }
  }
  EXPECT_THAT(lifted, ElementsAre(0, 1, 0, 1));  // a step every third call

  // One foot wanting on its own may step again and again.
  GaitState alone;
  std::array<bool, 2> lift{};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(select_steps(t, alone, std::array<float, 2>{0.0f, 1.0f},
                           std::array<bool, 2>{false, false}, lift),
              1);
    EXPECT_THAT(lift, ElementsAre(false, true));
  }
}

// Three legs step one at a time around the ring (groups 0, 1, 2 = legs 0, 1, 2 here).
TEST(GaitSelect, ThreeLegsStepInTurn) {
  const GaitTopology t = make_gait_topology(config_with_angles({240.0, 0.0, 120.0}));
  EXPECT_THAT(all_urgent_groups(t, 24, 2), ElementsAre(0, 1, 2, 0, 1, 2, 0, 1));
}

// The pentagon: groups {0, 2}, {1, 3}, {4} lift in turn, priority 0 -> 1 -> 2 -> 0.
TEST(GaitSelect, FiveLegsGroupsTakeTurns) {
  const GaitTopology t = make_gait_topology(config_with_angles({0.0, 72.0, 144.0, 216.0, 288.0}));
  EXPECT_THAT(all_urgent_groups(t, 18, 2), ElementsAre(0, 1, 2, 0, 1, 2));
}

// For every leg count and layout: with every leg always urgent, whole groups lift in the order
// 0, 1, (2,) 0, ...
TEST(GaitSelect, AllUrgentWholeGroupsTakeTurnsForEveryLegCount) {
  for (int n = kMinLegs; n <= kMaxLegs; ++n) {
    for (const Layout& layout : random_layouts(n, 77u + static_cast<std::uint32_t>(n))) {
      SCOPED_TRACE(std::to_string(n) + " legs, " + layout.name);
      const GaitTopology t = make_gait_topology(layout.config);
      const std::vector<int> groups = all_urgent_groups(t, 60, 3);
      ASSERT_GE(groups.size(), 10u);
      for (std::size_t i = 0; i < groups.size(); ++i) {
        EXPECT_EQ(groups[i], static_cast<int>(i) % t.group_count) << i;
      }
    }
  }
}

// Pentagon, groups A = {0, 2}, B = {1, 3}, C = {4}. Group A has just lifted leg 0 (priority is
// B's); B has nobody waiting; leg 4 (C) waits; leg 2 (A) wants to join leg 0. The hard rules
// allow leg 2, but if A could keep lifting its legs one after another while B is idle, C would
// never get the air clear: so C's waiting leg holds A back, and goes once leg 0 lands.
TEST(GaitSelect, AThirdGroupIsNotStarvedByStaggeredSteps) {
  const GaitTopology t = make_gait_topology(config_with_angles({0.0, 72.0, 144.0, 216.0, 288.0}));
  ASSERT_THAT(groups_of(t), ElementsAre(0, 1, 0, 1, 2));
  GaitState state{1};
  std::array<bool, 5> lift{};
  std::array<float, 5> urgency = {0.0f, 0.0f, 0.5f, 0.0f, 0.1f};
  std::array<bool, 5> airborne = {true, false, false, false, false};
  EXPECT_TRUE(may_lift(t, 2, airborne));
  EXPECT_EQ(select_steps(t, state, urgency, airborne, lift), 0);
  EXPECT_EQ(state.priority_group, 1);

  airborne = {false, false, false, false, false};
  EXPECT_EQ(select_steps(t, state, urgency, airborne, lift), 1);
  EXPECT_THAT(lift, ElementsAre(false, false, false, false, true));
  EXPECT_EQ(state.priority_group, 0);

  // Over a longer run, legs 0 and 2 always wanting to step again, B idle: C keeps getting its
  // turn, never waiting longer than one flight of A (3 calls) and the call it lands on.
  GaitState run{1};
  std::array<int, 5> air_left = {2, 0, 0, 0, 0};
  const std::array<float, 5> wanting = {1.0f, 0.0f, 1.0f, 0.0f, 1.0f};
  int c_steps = 0;
  int waiting = 0;
  int longest_wait = 0;
  for (int call = 0; call < 60; ++call) {
    for (int i = 0; i < 5; ++i) airborne[i] = air_left[i] > 0;
    select_steps(t, run, wanting, airborne, lift);
    for (int i = 0; i < 5; ++i) {
      if (lift[i]) {
        air_left[i] = 3;
      } else if (air_left[i] > 0) {
        --air_left[i];
      }
    }
    if (lift[4]) {
      ++c_steps;
      waiting = 0;
    } else if (!airborne[4]) {
      longest_wait = std::max(longest_wait, ++waiting);
    }
  }
  EXPECT_GE(c_steps, 7);
  EXPECT_LE(longest_wait, 4);
}

// The built-in spiders must walk exactly as before: for every airborne state (consistent or
// not), many urgency patterns and both priorities, select_steps() and may_lift() agree with the
// old ladder coordinator, priority included.
TEST(GaitSelect, BuiltInSpidersMatchTheOldCoordinatorExhaustively) {
  std::mt19937 rng(11);
  for (const int n : {4, 6, 8}) {
    const GaitTopology t = make_gait_topology(default_spider_config(n));
    std::vector<std::vector<float>> patterns;
    patterns.emplace_back(n, 1.0f);
    patterns.emplace_back(n, 0.0f);
    for (int leg = 0; leg < n; ++leg) {
      std::vector<float> u(n, -1.0f);
      u[leg] = 0.5f;
      patterns.push_back(u);
    }
    for (int r = 0; r < 12; ++r) {
      std::vector<float> u(n);
      for (float& v : u) {
        const int kind = static_cast<int>(rng() % 6);
        v = kind == 0 ? 0.0f : kind == 1 ? kNaN : kind == 2 ? -0.3f : 0.25f * (rng() % 4 + 1);
      }
      patterns.push_back(u);
    }
    for (int mask = 0; mask < (1 << n); ++mask) {
      std::array<bool, 8> airborne{};
      for (int leg = 0; leg < n; ++leg) airborne[leg] = (mask >> leg) & 1;
      const std::span<const bool> air(airborne.data(), n);
      const testing::LadderGait probe(n);
      for (int leg = 0; leg < n; ++leg) {
        ASSERT_EQ(may_lift(t, leg, air), probe.may_lift(leg, air))
            << n << " legs, mask " << mask << ", leg " << leg;
      }
      for (const std::vector<float>& urgency : patterns) {
        for (const int priority : {0, 1}) {
          testing::LadderGait old(n);
          old.priority = priority;
          GaitState state{priority};
          std::array<bool, 8> old_lift{};
          std::array<bool, 8> new_lift{};
          const int old_count = old.select(urgency, air, std::span(old_lift.data(), n));
          const int new_count = select_steps(t, state, urgency, air, std::span(new_lift.data(), n));
          ASSERT_EQ(new_count, old_count) << n << " legs, mask " << mask;
          ASSERT_EQ(new_lift, old_lift) << n << " legs, mask " << mask;
          ASSERT_EQ(state.priority_group, old.priority) << n << " legs, mask " << mask;
        }
      }
    }
  }
}

// And step for step over long random walks: the same lifts and the same priority sequence.
TEST(GaitSelect, BuiltInSpidersWalkLikeTheOldCoordinator) {
  for (const int n : {4, 6, 8}) {
    const GaitTopology t = make_gait_topology(default_spider_config(n));
    testing::LadderGait old(n);
    GaitState state;
    std::mt19937 rng(static_cast<std::uint32_t>(n));
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::array<int, 8> air_left{};
    std::array<float, 8> drift{};
    int lifts = 0;
    for (int call = 0; call < 4000; ++call) {
      std::array<bool, 8> airborne{};
      std::array<float, 8> urgency{};
      for (int i = 0; i < n; ++i) {
        airborne[i] = air_left[i] > 0;
        if (!airborne[i]) drift[i] += 0.3f * unit(rng);
        urgency[i] = airborne[i] ? unit(rng) : drift[i] - 1.0f;
      }
      std::array<bool, 8> old_lift{};
      std::array<bool, 8> new_lift{};
      const std::span<const float> u(urgency.data(), n);
      const std::span<const bool> a(airborne.data(), n);
      old.select(u, a, std::span(old_lift.data(), n));
      select_steps(t, state, u, a, std::span(new_lift.data(), n));
      ASSERT_EQ(new_lift, old_lift) << n << " legs, call " << call;
      ASSERT_EQ(state.priority_group, old.priority) << n << " legs, call " << call;
      for (int i = 0; i < n; ++i) {
        if (new_lift[i]) {
          air_left[i] = 1 + static_cast<int>(rng() % 5);
          drift[i] = 0.0f;
          ++lifts;
        } else if (air_left[i] > 0) {
          --air_left[i];
        }
      }
    }
    EXPECT_GT(lifts, 400) << n;
  }
}

// Every airborne state (consistent or not), urgency patterns with ties, zeros, negatives and NaN,
// every priority: each selection keeps the spec (check_selection), and may_lift() is the spec's
// rule. Every leg count up to 10, random layouts.
TEST(GaitSelect, ExhaustiveSelectionsKeepTheRules) {
  std::mt19937 rng(5);
  for (int n = kMinLegs; n <= 10; ++n) {
    for (const Layout& layout : random_layouts(n, 500u + static_cast<std::uint32_t>(n))) {
      SCOPED_TRACE(std::to_string(n) + " legs, " + layout.name);
      const GaitTopology t = make_gait_topology(layout.config);
      const Model m = model_of(layout.config);
      std::vector<std::vector<float>> patterns;
      patterns.emplace_back(n, 1.0f);
      patterns.emplace_back(n, 0.0f);
      for (int r = 0; r < 8; ++r) {
        std::vector<float> u(n);
        for (float& v : u) {
          const int kind = static_cast<int>(rng() % 5);
          v = kind == 0 ? 0.0f : kind == 1 ? kNaN : 0.25f * static_cast<float>(rng() % 4);
        }
        patterns.push_back(u);
      }
      int failures = 0;
      for (int mask = 0; mask < (1 << n) && failures < 5; ++mask) {
        std::array<bool, kMaxLegs> airborne{};
        for (int leg = 0; leg < n; ++leg) airborne[leg] = (mask >> leg) & 1;
        const std::span<const bool> air(airborne.data(), n);
        for (int leg = 0; leg < n; ++leg) {
          if (may_lift(t, leg, air) != model_may_lift(m, leg, air)) {
            ADD_FAILURE() << "may_lift, mask " << mask << ", leg " << leg;
            ++failures;
          }
        }
        for (const std::vector<float>& urgency : patterns) {
          for (int priority = 0; priority < t.group_count; ++priority) {
            GaitState state{priority};
            std::array<bool, kMaxLegs> lift{};
            const int chosen =
                select_steps(t, state, urgency, air, std::span<bool>(lift.data(), n));
            const std::string v = check_selection(m, priority, state.priority_group, urgency, air,
                                                  std::span<const bool>(lift.data(), n), chosen);
            if (!v.empty()) {
              ADD_FAILURE() << v;
              ++failures;
            }
          }
        }
      }
    }
  }
}

// How long a leg that keeps wanting to step may wait in random_walk(), in calls.
//
// When max_airborne is at least the size of every group (always, with the default fraction of
// one half), a group's turn lifts all of its waiting legs, and a turn comes at most kMaxAir + 1
// calls after the one before it (the flight in the air lands within kMaxAir calls). Each turn of
// another group moves the priority closer to the waiting leg's group, so within group_count
// turns it is that group's turn: the leg waits at most group_count * (kMaxAir + 1) calls.
//
// With fewer legs allowed in the air than a group holds, group mates compete: the most urgent
// go first. A waiting foot's urgency keeps growing in this model, so it goes once it is the most
// urgent, but how soon depends on how much faster its mates drift (up to seven times here), so
// the bound is only a guard against starvation: an eighth of the walk.
constexpr int kMaxAir = 4;
constexpr int kWalkCalls = 3000;
int wait_bound(const GaitTopology& t) {
  std::array<int, GaitTopology::kMaxGroups> size{};
  for (int leg = 0; leg < t.leg_count; ++leg) ++size[t.group[leg]];
  const bool whole_groups = *std::max_element(size.begin(), size.end()) <= t.max_airborne;
  return whole_groups ? t.group_count * (kMaxAir + 1) : kWalkCalls / 8;
}

// Random walks of many calls for every leg count 2..16 and random layouts: never more than
// max_airborne legs in the air, no two neighbours in the air, never two groups in the air, the
// priority rule (check_selection), and no starvation: a leg that keeps wanting to step gets to
// within wait_bound() calls, and every leg steps many times.
TEST(GaitSelect, RandomWalksKeepTheRulesForEveryLegCount) {
  for (int n = kMinLegs; n <= kMaxLegs; ++n) {
    for (std::uint32_t seed = 0; seed < 3; ++seed) {
      for (const Layout& layout :
           random_layouts(n, 9000u + 10u * static_cast<std::uint32_t>(n) + seed)) {
        SCOPED_TRACE(std::to_string(n) + " legs, seed " + std::to_string(seed) + ", " +
                     layout.name);
        const GaitTopology t = make_gait_topology(layout.config);
        const Model m = model_of(layout.config);
        const WalkResult walk = random_walk(t, m, seed, kWalkCalls, kMaxAir);
        EXPECT_EQ(walk.violation, "");
        const int bound = wait_bound(t);
        EXPECT_LE(walk.longest_wait, bound) << "max_airborne " << t.max_airborne;
        for (int leg = 0; leg < n; ++leg) {
          EXPECT_GE(walk.steps[leg], bound < 20 ? 50 : 10) << "leg " << leg;
        }
      }
    }
  }
}

// Same topology and inputs, same selections: topologies built twice are identical, and walks
// repeat call for call.
TEST(GaitSelect, IsDeterministic) {
  for (int n = kMinLegs; n <= kMaxLegs; ++n) {
    const Layout layout = random_layouts(n, 31u * static_cast<std::uint32_t>(n))[1];
    const GaitTopology a = make_gait_topology(layout.config);
    const GaitTopology b = make_gait_topology(layout.config);
    EXPECT_EQ(a.leg_count, b.leg_count);
    EXPECT_EQ(a.group_count, b.group_count);
    EXPECT_EQ(a.max_airborne, b.max_airborne);
    EXPECT_EQ(a.ring, b.ring);
    EXPECT_EQ(a.group, b.group);
    EXPECT_EQ(a.neighbours, b.neighbours);
    EXPECT_EQ(a.neighbour_count, b.neighbour_count);
    const Model m = model_of(layout.config);
    const WalkResult first = random_walk(a, m, 3, 500);
    const WalkResult second = random_walk(b, m, 3, 500);
    EXPECT_EQ(first.lift_log, second.lift_log) << n << " legs";
    EXPECT_EQ(first.violation, "");
  }
}

// ---------------------------------------------------------------------------------------------
// GaitRestPolicy

TEST(GaitRestPolicy, AsksForRestStepOnlyWhenStoppedAndOffHome) {
  const GaitRestPolicy policy{
      .max_linear_speed = 0.05f, .max_angular_speed = 0.1f, .rest_tolerance = 0.02f};
  ASSERT_TRUE(policy.valid());
  EXPECT_NEAR(policy.rest_urgency(0.0f, 0.0f, 0.07f), 0.05f, 1e-7f);
  EXPECT_NEAR(policy.rest_urgency(-0.04f, 0.09f, 0.03f), 0.01f, 1e-7f);
  EXPECT_EQ(policy.rest_urgency(0.0f, 0.0f, 0.015f), 0.0f);  // within tolerance: at rest
  EXPECT_EQ(policy.rest_urgency(0.2f, 0.0f, 0.5f), 0.0f);    // walking: normal steps handle it
  EXPECT_EQ(policy.rest_urgency(0.0f, 0.5f, 0.5f), 0.0f);    // turning
  EXPECT_EQ(policy.rest_urgency(kNaN, 0.0f, 0.5f), 0.0f);
  EXPECT_EQ(policy.rest_urgency(0.0f, kNaN, 0.5f), 0.0f);
  EXPECT_EQ(policy.rest_urgency(0.0f, 0.0f, kNaN), 0.0f);
  EXPECT_FALSE(policy.body_stopped(kNaN, 0.0f));
}

TEST(GaitRestPolicy, InvalidPolicyNeverAsks) {
  for (const GaitRestPolicy bad :
       {GaitRestPolicy{.max_linear_speed = -1.0f}, GaitRestPolicy{.max_angular_speed = kNaN},
        GaitRestPolicy{.rest_tolerance = -0.01f},
        GaitRestPolicy{.rest_tolerance = std::numeric_limits<float>::infinity()}}) {
    EXPECT_FALSE(bad.valid());
    EXPECT_EQ(bad.rest_urgency(0.0f, 0.0f, 1.0f), 0.0f);
  }
}

TEST(GaitRestPolicy, FromGaitSettings) {
  GaitSettings settings;
  settings.rest_speed = 0.07f;
  settings.rest_angular_speed = 0.2f;
  settings.rest_tolerance = 0.04f;
  const GaitRestPolicy policy = GaitRestPolicy::from(settings);
  EXPECT_EQ(policy.max_linear_speed, 0.07f);
  EXPECT_EQ(policy.max_angular_speed, 0.2f);
  EXPECT_EQ(policy.rest_tolerance, 0.04f);
  const GaitRestPolicy defaults = GaitRestPolicy::from(GaitSettings{});
  EXPECT_EQ(defaults.rest_tolerance, GaitSettings{}.rest_tolerance);
  EXPECT_TRUE(defaults.valid());
}

// The body has stopped with every foot off home. Rest urgencies go through select_steps(); a
// lifted foot lands at home two calls later. All feet come home, and the rules hold throughout,
// for the built-in spiders and any leg count.
TEST(GaitRestPolicy, FeetReturnHomeWhenTheBodyStops) {
  const GaitRestPolicy policy;
  std::vector<Layout> layouts;
  for (const int n : {4, 6, 8}) layouts.push_back({"built-in", default_spider_config(n)});
  for (int n = kMinLegs; n <= kMaxLegs; ++n) {
    layouts.push_back(random_layouts(n, 4242u + static_cast<std::uint32_t>(n))[1]);
  }
  for (const Layout& layout : layouts) {
    const int n = layout.config.leg_count;
    SCOPED_TRACE(std::to_string(n) + " legs, " + layout.name);
    const GaitTopology t = make_gait_topology(layout.config);
    const Model m = model_of(layout.config);
    GaitState state;
    std::array<float, kMaxLegs> offset{};
    for (int leg = 0; leg < n; ++leg) offset[leg] = 0.05f + 0.01f * static_cast<float>(leg);
    std::array<int, kMaxLegs> air_left{};
    int call = 0;
    for (; call < 200; ++call) {
      std::array<bool, kMaxLegs> airborne{};
      bool all_home = true;
      for (int leg = 0; leg < n; ++leg) {
        airborne[leg] = air_left[leg] > 0;
        all_home = all_home && !airborne[leg] && offset[leg] <= policy.rest_tolerance;
      }
      if (all_home) break;
      std::array<float, kMaxLegs> urgency{};
      for (int leg = 0; leg < n; ++leg) urgency[leg] = policy.rest_urgency(0.0f, 0.0f, offset[leg]);
      std::array<bool, kMaxLegs> lift{};
      const int priority = state.priority_group;
      const int chosen =
          select_steps(t, state, std::span<const float>(urgency.data(), n),
                       std::span<const bool>(airborne.data(), n), std::span<bool>(lift.data(), n));
      ASSERT_EQ(check_selection(m, priority, state.priority_group,
                                std::span<const float>(urgency.data(), n),
                                std::span<const bool>(airborne.data(), n),
                                std::span<const bool>(lift.data(), n), chosen),
                "");
      for (int leg = 0; leg < n; ++leg) {
        if (lift[leg]) air_left[leg] = 3;
        if (air_left[leg] > 0 && --air_left[leg] == 0) offset[leg] = 0.0f;  // landed at home
      }
    }
    EXPECT_LT(call, 200) << "feet never came home";
    for (int leg = 0; leg < n; ++leg) EXPECT_EQ(offset[leg], 0.0f) << leg;
  }
}

}  // namespace
}  // namespace skitter::anim
