// Solids as faces: every face of a box points out of it, skipped faces are missing, and a floor
// with a hole covers its area less the hole's and no part of the hole.

#include "solid_faces.hpp"

#include <gtest/gtest.h>

#include <tuple>

#include <glm/geometric.hpp>

namespace skitter::game {
namespace {

glm::vec3 corner(const physics::TriangleMesh& m, std::size_t t, int i) {
  return m.positions[m.indices[3 * t + static_cast<std::size_t>(i)]];
}

glm::vec3 face_normal(const physics::TriangleMesh& m, std::size_t t) {
  return glm::normalize(
      glm::cross(corner(m, t, 1) - corner(m, t, 0), corner(m, t, 2) - corner(m, t, 0)));
}

TEST(SolidFaces, BoxFacesPointOutwardAndSkippedOnesAreMissing) {
  const glm::vec3 lo(1, 2, 3), hi(2, 4, 7), centre = 0.5f * (lo + hi);
  for (const auto& [bottom, top, triangles] :
       {std::tuple{false, false, 12u}, std::tuple{true, false, 10u}, std::tuple{true, true, 8u}}) {
    physics::TriangleMesh m;
    add_box_faces(m, lo, hi, bottom, top);
    ASSERT_EQ(m.triangle_count(), triangles);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      const glm::vec3 mid = (corner(m, t, 0) + corner(m, t, 1) + corner(m, t, 2)) / 3.0f;
      EXPECT_GT(glm::dot(face_normal(m, t), mid - centre), 0.0f) << "triangle " << t;
      if (bottom) {
        EXPECT_GT(face_normal(m, t).y, -0.5f) << "no bottom face";
      }
      if (top) {
        EXPECT_LT(face_normal(m, t).y, 0.5f) << "no top face";
      }
    }
  }
}

TEST(SolidFaces, FloorCoversItsAreaLessTheHoles) {
  physics::TriangleMesh m;
  add_floor(m, Rect2{-2, 2, -1, 1}, 0.5f, {Rect2{0, 1, -0.5f, 0.5f}});
  float area = 0.0f;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::vec3 n =
        glm::cross(corner(m, t, 1) - corner(m, t, 0), corner(m, t, 2) - corner(m, t, 0));
    EXPECT_GT(n.y, 0.0f) << "faces up";
    area += 0.5f * glm::length(n);
    const glm::vec3 mid = (corner(m, t, 0) + corner(m, t, 1) + corner(m, t, 2)) / 3.0f;
    EXPECT_FLOAT_EQ(mid.y, 0.5f);
    EXPECT_FALSE(mid.x > 0 && mid.x < 1 && mid.z > -0.5f && mid.z < 0.5f) << "inside the hole";
  }
  EXPECT_NEAR(area, 4.0f * 2.0f - 1.0f * 1.0f, 1e-5f);
}

}  // namespace
}  // namespace skitter::game
