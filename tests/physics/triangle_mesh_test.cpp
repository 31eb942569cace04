// TriangleMesh validation and append_box.

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "skitter/core/math.hpp"
#include "skitter/physics/bvh.hpp"
#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::physics {
namespace {

using ::testing::HasSubstr;

TriangleMesh one_triangle() {
  TriangleMesh mesh;
  mesh.positions = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f}};
  mesh.indices = {0, 1, 2};
  return mesh;
}

void expect_invalid(const TriangleMesh& mesh, const char* message_part) {
  try {
    mesh.validate();
    ADD_FAILURE() << "expected physics::Error mentioning " << message_part;
  } catch (const physics::Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(message_part));
  }
  EXPECT_THROW(Bvh::build(mesh), physics::Error);
}

TEST(TriangleMesh, CountsTriangles) {
  TriangleMesh mesh = one_triangle();
  EXPECT_EQ(mesh.triangle_count(), 1u);
  mesh.indices.insert(mesh.indices.end(), {2, 1, 0});
  EXPECT_EQ(mesh.triangle_count(), 2u);
  EXPECT_EQ(TriangleMesh{}.triangle_count(), 0u);
}

TEST(TriangleMesh, ValidMeshesPass) {
  EXPECT_NO_THROW(one_triangle().validate());
  EXPECT_NO_THROW(TriangleMesh{}.validate());
  TriangleMesh unused_vertices = one_triangle();
  unused_vertices.positions.push_back({5.0f, 5.0f, 5.0f});
  EXPECT_NO_THROW(unused_vertices.validate());
}

TEST(TriangleMesh, IndexCountNotMultipleOfThree) {
  TriangleMesh mesh = one_triangle();
  mesh.indices.push_back(0);
  expect_invalid(mesh, "multiple of 3");
}

TEST(TriangleMesh, IndexOutOfRange) {
  TriangleMesh mesh = one_triangle();
  mesh.indices[2] = 3;
  expect_invalid(mesh, "out of range");
}

TEST(TriangleMesh, NonFinitePositions) {
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()}) {
    TriangleMesh mesh = one_triangle();
    mesh.positions[1].y = bad;
    expect_invalid(mesh, "position 1");
  }
}

TEST(AppendBox, AddsAClosedOutwardFacingBox) {
  TriangleMesh mesh = one_triangle();
  const glm::vec3 center(3.0f, 1.0f, -2.0f);
  const glm::vec3 half(2.0f, 1.0f, 0.5f);
  append_box(mesh, center, half, 0.3f);
  ASSERT_EQ(mesh.positions.size(), 3u + 8u);
  ASSERT_EQ(mesh.triangle_count(), 1u + 12u);
  EXPECT_NO_THROW(mesh.validate());
  for (std::size_t t = 1; t < mesh.triangle_count(); ++t) {
    const glm::vec3 a = mesh.positions[mesh.indices[3 * t]];
    const glm::vec3 b = mesh.positions[mesh.indices[3 * t + 1]];
    const glm::vec3 c = mesh.positions[mesh.indices[3 * t + 2]];
    EXPECT_GE(mesh.indices[3 * t], 3u);  // the new triangles use only the new vertices
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const glm::vec3 out = (a + b + c) / 3.0f - center;
    EXPECT_GT(glm::dot(n, out), 0.0f) << "triangle " << t << " faces inward";
  }
  // Every edge is shared by exactly two triangles, in opposite directions: the box is closed.
  for (std::size_t t = 1; t < mesh.triangle_count(); ++t) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t from = mesh.indices[3 * t + e];
      const std::uint32_t to = mesh.indices[3 * t + (e + 1) % 3];
      int reversed = 0;
      for (std::size_t u = 1; u < mesh.triangle_count(); ++u) {
        for (int f = 0; f < 3; ++f) {
          if (mesh.indices[3 * u + f] == to && mesh.indices[3 * u + (f + 1) % 3] == from) {
            ++reversed;
          }
        }
      }
      EXPECT_EQ(reversed, 1);
    }
  }
}

TEST(AppendBox, RayCastsHitTheFacesWhereExpected) {
  // Box 4 x 2 x 1 (half 2, 1, 0.5) at the origin, turned 90 degrees about +Y: its local x axis
  // now points along world -z, so along world x it is only 1 m wide.
  TriangleMesh mesh;
  append_box(mesh, glm::vec3(0.0f), glm::vec3(2.0f, 1.0f, 0.5f), 0.5f * core::kPi);
  const Bvh bvh = Bvh::build(mesh);
  const auto from_x = bvh.closest_hit({{5.0f, 0.0f, 0.1f}, {-1.0f, 0.0f, 0.0f}});
  ASSERT_TRUE(from_x);
  EXPECT_NEAR(from_x->distance, 5.0f - 0.5f, 1e-5f);
  EXPECT_NEAR(from_x->normal.x, 1.0f, 1e-5f);
  const auto from_z = bvh.closest_hit({{0.1f, 0.0f, 5.0f}, {0.0f, 0.0f, -1.0f}});
  ASSERT_TRUE(from_z);
  EXPECT_NEAR(from_z->distance, 5.0f - 2.0f, 1e-5f);
  const auto from_top = bvh.closest_hit({{0.1f, 5.0f, 0.2f}, {0.0f, -1.0f, 0.0f}});
  ASSERT_TRUE(from_top);
  EXPECT_NEAR(from_top->distance, 4.0f, 1e-5f);
  EXPECT_NEAR(from_top->normal.y, 1.0f, 1e-5f);
  // From inside, with back faces off, the walls are invisible.
  EXPECT_FALSE(bvh.any_hit({{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}}, {false}));
  EXPECT_TRUE(bvh.any_hit({{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}}, {true}));
}

TEST(AppendBox, RejectsBadArguments) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  TriangleMesh mesh;
  EXPECT_THROW(append_box(mesh, glm::vec3(nan), glm::vec3(1.0f), 0.0f), physics::Error);
  EXPECT_THROW(append_box(mesh, glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 1.0f), 0.0f),
               physics::Error);
  EXPECT_THROW(append_box(mesh, glm::vec3(0.0f), glm::vec3(1.0f, -1.0f, 1.0f), 0.0f),
               physics::Error);
  EXPECT_THROW(append_box(mesh, glm::vec3(0.0f), glm::vec3(nan), 0.0f), physics::Error);
  EXPECT_THROW(append_box(mesh, glm::vec3(0.0f), glm::vec3(1.0f), nan), physics::Error);
  EXPECT_TRUE(mesh.positions.empty());  // nothing appended on failure
}

}  // namespace
}  // namespace skitter::physics
