#pragma once
// The GoogleTest comparisons of glm values that the tests share, written once: each failure names
// the expressions, prints both values and says by how much they differ. A NaN anywhere fails.
//   EXPECT_VEC3_NEAR(actual, expected, tolerance)    every component within tolerance
//   EXPECT_VEC3_WITHIN(actual, expected, distance)   |actual - expected| <= distance
//   EXPECT_MAT4_NEAR(actual, expected, tolerance)    every element within tolerance
// (and the ASSERT_ forms). Like EXPECT_NEAR they take a streamed message: << "leg " << k.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace skitter::testing {

inline std::string vec3_text(const glm::vec3& v) {
  std::ostringstream out;
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

inline ::testing::AssertionResult vec3_near(const char* actual_text, const char* expected_text,
                                            const char* tolerance_text, const glm::vec3& actual,
                                            const glm::vec3& expected, float tolerance) {
  const glm::vec3 d = actual - expected;
  if (std::abs(d.x) <= tolerance && std::abs(d.y) <= tolerance && std::abs(d.z) <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << actual_text << " = " << vec3_text(actual) << " and " << expected_text << " = "
         << vec3_text(expected) << " differ by " << vec3_text(d) << ", more than " << tolerance_text
         << " = " << tolerance << " in some component";
}

inline ::testing::AssertionResult vec3_within(const char* actual_text, const char* expected_text,
                                              const char* distance_text, const glm::vec3& actual,
                                              const glm::vec3& expected, float distance) {
  const float apart = glm::length(actual - expected);
  if (apart <= distance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << actual_text << " = " << vec3_text(actual) << " and " << expected_text << " = "
         << vec3_text(expected) << " are " << apart << " apart, more than " << distance_text
         << " = " << distance;
}

inline ::testing::AssertionResult mat4_near(const char* actual_text, const char* expected_text,
                                            const char* tolerance_text, const glm::mat4& actual,
                                            const glm::mat4& expected, float tolerance) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      const float d = actual[c][r] - expected[c][r];
      if (std::abs(d) <= tolerance) continue;
      return ::testing::AssertionFailure()
             << actual_text << " and " << expected_text << " differ at column " << c << ", row "
             << r << ": " << actual[c][r] << " vs " << expected[c][r] << ", more than "
             << tolerance_text << " = " << tolerance;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace skitter::testing

#define EXPECT_VEC3_NEAR(actual, expected, tolerance) \
  EXPECT_PRED_FORMAT3(::skitter::testing::vec3_near, actual, expected, tolerance)
#define ASSERT_VEC3_NEAR(actual, expected, tolerance) \
  ASSERT_PRED_FORMAT3(::skitter::testing::vec3_near, actual, expected, tolerance)
#define EXPECT_VEC3_WITHIN(actual, expected, distance) \
  EXPECT_PRED_FORMAT3(::skitter::testing::vec3_within, actual, expected, distance)
#define ASSERT_VEC3_WITHIN(actual, expected, distance) \
  ASSERT_PRED_FORMAT3(::skitter::testing::vec3_within, actual, expected, distance)
#define EXPECT_MAT4_NEAR(actual, expected, tolerance) \
  EXPECT_PRED_FORMAT3(::skitter::testing::mat4_near, actual, expected, tolerance)
