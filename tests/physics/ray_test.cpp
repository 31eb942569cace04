// Ray-cast rules (ray.hpp) on hand-worked single-triangle cases, through the public Bvh query.
//
// The triangle used throughout lies in the plane y = 0, front face up (+Y):
//
//   z
//   1  b---------c        a = (0, 0, 0)
//      |       /          b = (0, 0, 1)
//      |     /            c = (1, 0, 1)
//      |   /              inside: 0 <= x <= z <= 1
//      | /                cross(b - a, c - a) = (0, 1, 0)
//   0  a              x
//      0         1

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "skitter/physics/bvh.hpp"
#include "skitter/physics/ray.hpp"

namespace skitter::physics {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
const glm::vec3 kDown(0.0f, -1.0f, 0.0f);
const glm::vec3 kUp(0.0f, 1.0f, 0.0f);

Bvh single_triangle() {
  TriangleMesh mesh;
  mesh.positions = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f}};
  mesh.indices = {0, 1, 2};
  return Bvh::build(mesh);
}

std::optional<RayHit> cast(const glm::vec3& origin, const glm::vec3& direction,
                           float max_distance = kInf, bool back_faces = true) {
  static const Bvh bvh = single_triangle();
  const Ray ray{origin, direction, max_distance};
  const RayCastOptions options{back_faces};
  const auto hit = bvh.closest_hit(ray, options);
  // any_hit must agree with closest_hit on every case here.
  EXPECT_EQ(hit.has_value(), bvh.any_hit(ray, options));
  return hit;
}

TEST(RayTriangle, DownwardRayInsideHitsWithExactDistancePointNormal) {
  const auto hit = cast({0.25f, 2.0f, 0.75f}, kDown);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 2.0f);
  EXPECT_EQ(hit->point, glm::vec3(0.25f, 0.0f, 0.75f));
  EXPECT_EQ(hit->normal, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(hit->triangle, 0u);
}

TEST(RayTriangle, RayOutsideMisses) {
  EXPECT_FALSE(cast({0.75f, 2.0f, 0.25f}, kDown));  // below the diagonal
  EXPECT_FALSE(cast({0.5f, 2.0f, 1.25f}, kDown));   // beyond b-c
  EXPECT_FALSE(cast({-0.25f, 2.0f, 0.5f}, kDown));  // left of a-b
  EXPECT_FALSE(cast({0.25f, 2.0f, 0.75f}, kUp));    // pointing away
}

// Rule: edges and vertices belong to the triangle (closed triangle).
TEST(RayTriangle, RaysExactlyOnEdgesAndVerticesHit) {
  for (const glm::vec3& xz : {glm::vec3(0.0f, 0.0f, 0.5f),     // edge a-b
                              glm::vec3(0.5f, 0.0f, 1.0f),     // edge b-c
                              glm::vec3(0.5f, 0.0f, 0.5f),     // edge a-c (diagonal)
                              glm::vec3(0.0f, 0.0f, 0.0f),     // vertex a
                              glm::vec3(0.0f, 0.0f, 1.0f),     // vertex b
                              glm::vec3(1.0f, 0.0f, 1.0f)}) {  // vertex c
    const auto hit = cast(xz + glm::vec3(0.0f, 3.0f, 0.0f), kDown);
    ASSERT_TRUE(hit) << xz.x << ", " << xz.z;
    EXPECT_EQ(hit->distance, 3.0f);
  }
  // One float step outside an edge misses.
  EXPECT_FALSE(cast({std::nextafter(0.0f, -1.0f), 3.0f, 0.5f}, kDown));
  EXPECT_FALSE(cast({std::nextafter(0.5f, 1.0f), 3.0f, 0.5f}, kDown));
  EXPECT_FALSE(cast({0.5f, 3.0f, std::nextafter(1.0f, 2.0f)}, kDown));
}

TEST(RayTriangle, ObliqueRayHitsAtAnalyticDistance) {
  // From (-0.75, 1, 0.75) along (1, -1, 0): reaches y = 0 at (0.25, 0, 0.75) after sqrt(2).
  const auto hit = cast({-0.75f, 1.0f, 0.75f}, {1.0f, -1.0f, 0.0f});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, std::sqrt(2.0f), 1e-6f);
  EXPECT_NEAR(hit->point.x, 0.25f, 1e-6f);
  EXPECT_NEAR(hit->point.y, 0.0f, 1e-6f);
  EXPECT_NEAR(hit->point.z, 0.75f, 1e-6f);
}

TEST(RayTriangle, BackFacesFollowTheOption) {
  // From below, looking up: the back face. The normal stays the front normal (+Y).
  const auto back = cast({0.25f, -2.0f, 0.75f}, kUp, kInf, /*back_faces=*/true);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->distance, 2.0f);
  EXPECT_EQ(back->normal, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_FALSE(cast({0.25f, -2.0f, 0.75f}, kUp, kInf, /*back_faces=*/false));
  // Front faces are hit either way.
  EXPECT_TRUE(cast({0.25f, 2.0f, 0.75f}, kDown, kInf, /*back_faces=*/false));
}

TEST(RayTriangle, MaxDistanceIsInclusive) {
  EXPECT_TRUE(cast({0.25f, 2.0f, 0.75f}, kDown, 2.0f));                         // exactly
  EXPECT_FALSE(cast({0.25f, 2.0f, 0.75f}, kDown, std::nextafter(2.0f, 0.0f)));  // just short
  EXPECT_TRUE(cast({0.25f, 2.0f, 0.75f}, kDown, std::nextafter(2.0f, 3.0f)));   // just past
  EXPECT_FALSE(cast({0.25f, 2.0f, 0.75f}, kDown, 1.5f));
  EXPECT_FALSE(cast({0.25f, 2.0f, 0.75f}, kDown, 0.0f));
}

TEST(RayTriangle, RayStartingOnTheSurfaceHitsAtZero) {
  const auto hit = cast({0.25f, 0.0f, 0.75f}, kDown);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 0.0f);
  EXPECT_EQ(hit->point, glm::vec3(0.25f, 0.0f, 0.75f));
  // Leaving through the front face from the surface: that is the back side, hit at 0 when allowed.
  EXPECT_TRUE(cast({0.25f, 0.0f, 0.75f}, kUp, kInf, true));
  EXPECT_FALSE(cast({0.25f, 0.0f, 0.75f}, kUp, kInf, false));
  // Just above the surface, pointing away: no hit.
  EXPECT_FALSE(cast({0.25f, 1e-4f, 0.75f}, kUp));
}

TEST(RayTriangle, RaysParallelToThePlaneMiss) {
  // In the plane, across the triangle and along its edge a-b.
  EXPECT_FALSE(cast({-1.0f, 0.0f, 0.75f}, {1.0f, 0.0f, 0.0f}));
  EXPECT_FALSE(cast({0.0f, 0.0f, -1.0f}, {0.0f, 0.0f, 1.0f}));
  // Above the plane.
  EXPECT_FALSE(cast({-1.0f, 0.5f, 0.75f}, {1.0f, 0.0f, 0.0f}));
}

TEST(RayTriangle, DirectionIsNormalisedByTheQuery) {
  for (float scale : {5.0f, 1e-3f, 1e30f}) {
    const auto hit = cast({0.25f, 2.0f, 0.75f}, kDown * scale);
    ASSERT_TRUE(hit) << scale;
    EXPECT_EQ(hit->distance, 2.0f) << scale;
  }
}

TEST(RayTriangle, BadDirectionsGiveNoHit) {
  const glm::vec3 origin(0.25f, 2.0f, 0.75f);
  EXPECT_FALSE(cast(origin, glm::vec3(0.0f)));
  EXPECT_FALSE(cast(origin, glm::vec3(0.0f, -1e-30f, 0.0f)));  // tiny
  EXPECT_FALSE(cast(origin, glm::vec3(0.0f, kNaN, 0.0f)));
  EXPECT_FALSE(cast(origin, glm::vec3(kNaN)));
  EXPECT_FALSE(cast(origin, glm::vec3(0.0f, -kInf, 0.0f)));
  EXPECT_FALSE(cast(origin, glm::vec3(1.0f, -kInf, 0.0f)));
}

TEST(RayTriangle, BadOriginsAndMaxDistancesGiveNoHit) {
  EXPECT_FALSE(cast({kNaN, 2.0f, 0.75f}, kDown));
  EXPECT_FALSE(cast({0.25f, kInf, 0.75f}, kDown));
  EXPECT_FALSE(cast({0.25f, 2.0f, 0.75f}, kDown, kNaN));
  EXPECT_FALSE(cast({0.25f, 2.0f, 0.75f}, kDown, -1.0f));
}

TEST(RayTriangle, DegenerateTrianglesAreNeverHit) {
  TriangleMesh mesh;
  mesh.positions = {{0.0f, 0.0f, 0.0f},
                    {1.0f, 0.0f, 0.0f},
                    {2.0f, 0.0f, 0.0f},  // collinear
                    {0.0f, 0.0f, 1.0f},
                    {1.0f, 0.0f, 1.0f}};
  mesh.indices = {0, 1, 2,   // a line
                  0, 0, 3,   // repeated vertex
                  4, 4, 4,   // a point
                  0, 3, 4};  // the only real triangle (front face up)
  const Bvh bvh = Bvh::build(mesh);
  EXPECT_EQ(bvh.triangle_count(), 1u);
  // Straight down onto the collinear one, along the line and onto the point: nothing.
  EXPECT_FALSE(bvh.closest_hit({{1.0f, 1.0f, 0.0f}, kDown}));
  EXPECT_FALSE(bvh.closest_hit({{-1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}}));
  EXPECT_FALSE(bvh.closest_hit({{1.0f, 1.0f, 1.0f + 1e-3f}, kDown}));
  // The real triangle keeps its index in the source mesh.
  const auto hit = bvh.closest_hit({{0.25f, 1.0f, 0.75f}, kDown});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->triangle, 3u);
}

TEST(RayTriangle, RayThroughASharedEdgeOrVertexIsNotLost) {
  // Two triangles of a unit quad share the diagonal (0,0)-(1,1) (same split as the terrain):
  //   z=1  v01 ---- v11
  //         | T0  /  |
  //         |   /    |
  //         | /  T1  |
  //   z=0  v00 ---- v10
  TriangleMesh mesh;
  mesh.positions = {{0.0f, 0.5f, 0.0f}, {1.0f, 0.5f, 0.0f}, {0.0f, 0.5f, 1.0f}, {1.0f, 0.5f, 1.0f}};
  mesh.indices = {0, 2, 3, 0, 3, 1};
  const Bvh bvh = Bvh::build(mesh);
  for (float s = 0.0f; s <= 1.0f; s += 1.0f / 64.0f) {
    const auto hit = bvh.closest_hit({{s, 2.0f, s}, kDown});
    ASSERT_TRUE(hit) << s;
    EXPECT_EQ(hit->distance, 1.5f);
  }
  // A slanted ray crossing the diagonal: watertight, so the crossing point is covered.
  const auto hit = bvh.closest_hit({{0.0f, 1.5f, 0.0f}, {0.5f, -1.0f, 0.5f}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.x, 0.5f, 1e-6f);
  EXPECT_NEAR(hit->point.z, 0.5f, 1e-6f);
}

}  // namespace
}  // namespace skitter::physics
