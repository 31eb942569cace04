#include "walk_path.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

#include "skitter/cli/args.hpp"
#include "skitter/core/math.hpp"

namespace skitter::sim {
namespace {

using skitter::core::kPi;

TEST(WalkPath, LineRunsAlongXThenStops) {
  const WalkPath path(PathShape::kLine, 0.8f);
  EXPECT_EQ(path.start(), glm::vec2(-12.0f, 0.0f));
  const PathSample s = path.sample(10.0f);
  EXPECT_NEAR(s.position.x, -12.0f + 8.0f, 1e-5f);
  EXPECT_NEAR(s.heading, kPi / 2, 1e-6f);  // facing +X
  EXPECT_NEAR(path.sample(1000.0f).position.x, 12.0f, 1e-5f);
  EXPECT_NEAR(path.distance_to(glm::vec2(0.0f, 0.3f)), 0.3f, 1e-6f);
  EXPECT_NEAR(path.distance_to(glm::vec2(13.0f, 0.0f)), 1.0f, 1e-6f);
}

TEST(WalkPath, SquareVisitsItsCornersInOrder) {
  const WalkPath path(PathShape::kSquare, 1.0f);  // 6 m sides, 1 m/s: a corner every 6 s
  EXPECT_EQ(path.sample(0.0f).position, glm::vec2(-3, -3));
  EXPECT_NEAR(glm::length(path.sample(6.0f).position - glm::vec2(3, -3)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(path.sample(12.0f).position - glm::vec2(3, 3)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(path.sample(18.0f).position - glm::vec2(-3, 3)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(path.sample(24.0f).position - glm::vec2(-3, -3)), 0.0f, 1e-5f);
  EXPECT_NEAR(path.sample(3.0f).heading, kPi / 2, 1e-6f);  // first side goes +X
  EXPECT_NEAR(path.sample(9.0f).heading, 0.0f, 1e-6f);     // second side goes +Z
  EXPECT_NEAR(path.distance_to(glm::vec2(0, 0)), 3.0f, 1e-6f);
  EXPECT_NEAR(path.distance_to(glm::vec2(4, 4)), std::sqrt(2.0f), 1e-6f);
}

TEST(WalkPath, CircleKeepsItsRadiusAndFacesAlongTheTangent) {
  const WalkPath path(PathShape::kCircle, 0.8f);
  for (float t = 0; t < 40; t += 1.7f) {
    const PathSample s = path.sample(t);
    EXPECT_NEAR(glm::length(s.position), 4.0f, 1e-4f);
    const glm::vec2 facing(std::sin(s.heading), std::cos(s.heading));
    EXPECT_NEAR(glm::dot(facing, s.position), 0.0f, 1e-3f);  // tangent is perpendicular to radius
  }
  const float h0 = path.sample(0.0f).heading;  // from (4, 0) towards -Z
  EXPECT_NEAR(std::sin(h0), 0.0f, 1e-6f);
  EXPECT_NEAR(std::cos(h0), -1.0f, 1e-6f);
  EXPECT_NEAR(path.distance_to(glm::vec2(0, 1)), 3.0f, 1e-6f);
}

TEST(WalkPath, HalfExtentIsTheFarthestCoordinateOfTheScaledCourse) {
  EXPECT_FLOAT_EQ(WalkPath(PathShape::kLine, 0.8f).half_extent(), 12.0f);
  EXPECT_FLOAT_EQ(WalkPath(PathShape::kSquare, 0.8f, 2.0f).half_extent(), 6.0f);
  EXPECT_FLOAT_EQ(WalkPath(PathShape::kCircle, 0.8f, 0.5f).half_extent(), 2.0f);
  const WalkPath demo(std::vector<glm::vec2>{{1.0f, -7.5f}, {3.0f, 2.0f}});
  EXPECT_FLOAT_EQ(demo.half_extent(), 7.5f);
}

TEST(WalkPath, UnknownShapeNamesAreRejected) {
  EXPECT_EQ(path_shape_from_name("circle"), PathShape::kCircle);
  EXPECT_THROW(path_shape_from_name("zigzag"), cli::UsageError);
}

}  // namespace
}  // namespace skitter::sim
