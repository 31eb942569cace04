// glob_match: fnmatch-like `*` and `?` over whole joint names.

#include "skitter/rig/glob.hpp"

#include <gtest/gtest.h>

namespace skitter::rig {
namespace {

TEST(Glob, ExactNamesMatchOnlyThemselves) {
  EXPECT_TRUE(glob_match("LegFront.L", "LegFront.L"));
  EXPECT_FALSE(glob_match("LegFront.L", "LegFront.L.001"));
  EXPECT_FALSE(glob_match("legfront.l", "LegFront.L"));  // case-sensitive
  EXPECT_FALSE(glob_match("", "a"));
  EXPECT_TRUE(glob_match("", ""));
}

TEST(Glob, StarMatchesAnyRunQuestionMarkOneCharacter) {
  EXPECT_TRUE(glob_match("LegFront.L*", "LegFront.L"));
  EXPECT_TRUE(glob_match("LegFront.L*", "LegFront.L.002"));
  EXPECT_TRUE(glob_match("*_tip", "L1_tip"));
  EXPECT_TRUE(glob_match("L?_femur", "L4_femur"));
  EXPECT_FALSE(glob_match("L?_femur", "L10_femur"));
  EXPECT_TRUE(glob_match("b_*Leg*_0??", "b_LeftLeg01_015"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("a*b*c", "aXXbYYbc"));  // backtracks past the first b
  EXPECT_FALSE(glob_match("a*b*c", "aXXbYYb"));
  EXPECT_TRUE(glob_match("**?", "x"));
}

TEST(Glob, IsGlob) {
  EXPECT_TRUE(is_glob("leg_*"));
  EXPECT_TRUE(is_glob("leg_?"));
  EXPECT_FALSE(is_glob("leg_fl_1"));
}

}  // namespace
}  // namespace skitter::rig
