// closest_point_on_triangle against hand-worked geometry, and Bvh / MeshCollider::closest_point
// against a brute-force double-precision scan written here (its own point-triangle distance: the
// face projection when it falls inside, else the nearest of the three segments).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "expect_math.hpp"
#include "reference_raycast.hpp"
#include "skitter/physics/bvh.hpp"
#include "skitter/physics/closest_point.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/terrain.hpp"
#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::physics {
namespace {

using testing::random_soup;
using testing::TestRandom;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// ---- The reference: distances in double, no code shared with skitter::physics. ----

double segment_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// The minimum over the face (when the foot of the perpendicular lies inside) and the three edges.
double reference_triangle_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                   const glm::dvec3& c) {
  double best =
      std::min({segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double n2 = glm::dot(n, n);
  if (n2 > 0.0) {
    const glm::dvec3 foot = p - (glm::dot(p - a, n) / n2) * n;
    // Inside when the foot is on the inner side of all three edges.
    const bool inside = glm::dot(glm::cross(b - a, foot - a), n) >= 0.0 &&
                        glm::dot(glm::cross(c - b, foot - b), n) >= 0.0 &&
                        glm::dot(glm::cross(a - c, foot - c), n) >= 0.0;
    if (inside) best = std::min(best, glm::length(p - foot));
  }
  return best;
}

glm::dvec3 corner(const TriangleMesh& mesh, std::uint32_t t, int k) {
  return glm::dvec3(mesh.positions[mesh.indices[3 * t + k]]);
}

bool degenerate(const TriangleMesh& mesh, std::uint32_t t) {
  const glm::dvec3 n =
      glm::cross(corner(mesh, t, 1) - corner(mesh, t, 0), corner(mesh, t, 2) - corner(mesh, t, 0));
  return n.x == 0.0 && n.y == 0.0 && n.z == 0.0;
}

double reference_distance_to(const TriangleMesh& mesh, std::uint32_t t, const glm::vec3& p) {
  return reference_triangle_distance(glm::dvec3(p), corner(mesh, t, 0), corner(mesh, t, 1),
                                     corner(mesh, t, 2));
}

struct Reference {
  double distance = std::numeric_limits<double>::infinity();
  std::uint32_t triangle = 0;
  // The nearest triangle's distance when it lies elsewhere: not sharing the winner's point.
  double runner_up = std::numeric_limits<double>::infinity();
};

Reference reference_closest(const TriangleMesh& mesh, const glm::vec3& p) {
  Reference r;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    if (degenerate(mesh, t)) continue;
    const double d = reference_distance_to(mesh, t, p);
    if (d < r.distance) {
      r.runner_up = r.distance;
      r.distance = d;
      r.triangle = t;
    } else {
      r.runner_up = std::min(r.runner_up, d);
    }
  }
  return r;
}

glm::vec3 unit_normal(const TriangleMesh& mesh, std::uint32_t t) {
  return glm::vec3(glm::normalize(glm::cross(corner(mesh, t, 1) - corner(mesh, t, 0),
                                             corner(mesh, t, 2) - corner(mesh, t, 0))));
}

// The documented contract, scanned in index order: the first triangle of least float squared
// distance, if its distance is within max_distance.
std::optional<ClosestPoint> contract_scan(const TriangleMesh& mesh, const glm::vec3& p,
                                          float max_distance) {
  std::optional<ClosestPoint> best;
  float best_d2 = kInf;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    if (degenerate(mesh, t)) continue;
    const glm::vec3 q = closest_point_on_triangle(p, mesh.positions[mesh.indices[3 * t]],
                                                  mesh.positions[mesh.indices[3 * t + 1]],
                                                  mesh.positions[mesh.indices[3 * t + 2]]);
    const glm::vec3 d = p - q;
    const float d2 = (d.x * d.x + d.y * d.y) + d.z * d.z;
    if (!best || d2 < best_d2) {
      best_d2 = d2;
      best = ClosestPoint{q, glm::vec3(0.0f), std::sqrt(d2), t};
    }
  }
  if (best && !(best->distance <= max_distance)) return std::nullopt;
  return best;
}

struct Tally {
  int queries = 0;
  int found = 0;
  int ids_compared = 0;
};

// One query through the Bvh against the double reference and the contract scan.
void expect_matches_reference(const Bvh& bvh, const TriangleMesh& mesh, const glm::vec3& p,
                              float max_distance, Tally* tally) {
  SCOPED_TRACE(::testing::Message()
               << "p (" << p.x << ", " << p.y << ", " << p.z << ") max_distance " << max_distance);
  ++tally->queries;
  const std::optional<ClosestPoint> got = bvh.closest_point(p, max_distance);
  const Reference ref = reference_closest(mesh, p);
  const double tolerance = 1e-5 * std::max(1.0, ref.distance);
  if (std::fabs(ref.distance - max_distance) <= tolerance) return;  // on the boundary: either way
  ASSERT_EQ(got.has_value(), ref.distance <= max_distance);

  const std::optional<ClosestPoint> scanned = contract_scan(mesh, p, max_distance);
  ASSERT_EQ(got.has_value(), scanned.has_value());
  if (!got) return;
  ++tally->found;
  EXPECT_NEAR(got->distance, ref.distance, tolerance);
  // The point is where the distance says, on the triangle named.
  EXPECT_NEAR(glm::length(glm::dvec3(p) - glm::dvec3(got->point)), got->distance, tolerance);
  EXPECT_NEAR(reference_distance_to(mesh, got->triangle, got->point), 0.0, tolerance);
  ASSERT_LT(got->triangle, mesh.triangle_count());
  EXPECT_VEC3_NEAR(got->normal, unit_normal(mesh, got->triangle), 1e-6f);
  if (ref.runner_up - ref.distance > 1e-4) {
    ++tally->ids_compared;
    EXPECT_EQ(got->triangle, ref.triangle);
  }
  // The tie rule makes the tree's answer that of the index-order scan, bit for bit.
  EXPECT_EQ(got->triangle, scanned->triangle);
  EXPECT_EQ(got->point, scanned->point);
  EXPECT_EQ(got->distance, scanned->distance);
}

// ---- closest_point_on_triangle by hand: the triangle (0,0,0), (4,0,0), (0,4,0) in z = 0. ----

const glm::vec3 kA(0.0f, 0.0f, 0.0f);
const glm::vec3 kB(4.0f, 0.0f, 0.0f);
const glm::vec3 kC(0.0f, 4.0f, 0.0f);

glm::vec3 on_abc(const glm::vec3& p) {
  return closest_point_on_triangle(p, kA, kB, kC);
}

TEST(ClosestPointOnTriangle, AboveOrBelowTheFaceIsTheFootOfThePerpendicular) {
  EXPECT_VEC3_NEAR(on_abc({1.0f, 1.0f, 3.0f}), glm::vec3(1.0f, 1.0f, 0.0f), 1e-6f);
  EXPECT_VEC3_NEAR(on_abc({0.5f, 2.5f, -7.0f}), glm::vec3(0.5f, 2.5f, 0.0f), 1e-6f);
}

TEST(ClosestPointOnTriangle, NearestEachEdgeIsInsideThatEdge) {
  EXPECT_VEC3_NEAR(on_abc({2.0f, -3.0f, 1.0f}), glm::vec3(2.0f, 0.0f, 0.0f), 1e-6f);  // ab: y = 0
  EXPECT_VEC3_NEAR(on_abc({-2.0f, 1.0f, 5.0f}), glm::vec3(0.0f, 1.0f, 0.0f), 1e-6f);  // ca: x = 0
  // bc: x + y = 4; (3, 3) drops onto (2, 2) along (1, 1) / sqrt(2).
  EXPECT_VEC3_NEAR(on_abc({3.0f, 3.0f, 2.0f}), glm::vec3(2.0f, 2.0f, 0.0f), 1e-6f);
  EXPECT_VEC3_NEAR(on_abc({4.0f, 1.0f, -1.0f}), glm::vec3(3.5f, 0.5f, 0.0f), 1e-6f);
}

TEST(ClosestPointOnTriangle, NearestEachVertexIsThatVertex) {
  EXPECT_EQ(on_abc({-1.0f, -2.0f, 1.0f}), kA);
  // Beyond b: (p - b) . (a - b) = -8 and (p - b) . (c - b) = -12, both < 0.
  EXPECT_EQ(on_abc({6.0f, -1.0f, 0.0f}), kB);
  EXPECT_EQ(on_abc({-1.0f, 6.0f, 2.0f}), kC);
}

TEST(ClosestPointOnTriangle, PointsInThePlaneOutsideTheTriangle) {
  EXPECT_VEC3_NEAR(on_abc({5.0f, 5.0f, 0.0f}), glm::vec3(2.0f, 2.0f, 0.0f), 1e-6f);
  EXPECT_VEC3_NEAR(on_abc({2.0f, -1.0f, 0.0f}), glm::vec3(2.0f, 0.0f, 0.0f), 1e-6f);
  EXPECT_EQ(on_abc({-3.0f, -0.5f, 0.0f}), kA);
}

TEST(ClosestPointOnTriangle, PointsOnTheTriangleAreThemselves) {
  for (const glm::vec3 p : {glm::vec3(1.0f, 2.0f, 0.0f), glm::vec3(2.0f, 0.0f, 0.0f),
                            glm::vec3(2.0f, 2.0f, 0.0f), glm::vec3(0.0f, 3.0f, 0.0f), kA, kB, kC}) {
    EXPECT_VEC3_NEAR(on_abc(p), p, 1e-6f);
  }
}

TEST(ClosestPointOnTriangle, TiltedTriangleMatchesHandWorkedFoot) {
  // The triangle (1,0,0), (0,1,0), (0,0,1) lies in x + y + z = 1; its centroid (1/3, 1/3, 1/3) is
  // the foot of every point on the line through it along (1, 1, 1).
  const glm::vec3 a(1.0f, 0.0f, 0.0f), b(0.0f, 1.0f, 0.0f), c(0.0f, 0.0f, 1.0f);
  const glm::vec3 third(1.0f / 3.0f);
  EXPECT_VEC3_NEAR(closest_point_on_triangle(third + glm::vec3(2.0f), a, b, c), third, 1e-6f);
  EXPECT_VEC3_NEAR(closest_point_on_triangle(third - glm::vec3(0.5f), a, b, c), third, 1e-6f);
  // Far out along the edge ab's outward normal in the plane, (1, 1, -2): its midpoint.
  EXPECT_VEC3_NEAR(
      closest_point_on_triangle(glm::vec3(0.5f, 0.5f, 0.0f) + glm::vec3(1, 1, -2), a, b, c),
      glm::vec3(0.5f, 0.5f, 0.0f), 1e-6f);
}

TEST(ClosestPointOnTriangle, VeryThinTriangle) {
  // 10 long, 1e-4 high at its apex (5, 1e-4, 0).
  const glm::vec3 a(0.0f, 0.0f, 0.0f), b(10.0f, 0.0f, 0.0f), c(5.0f, 1e-4f, 0.0f);
  // Within rounding of x (an ulp of 2.5 is 2.4e-7); across the sliver far finer than its height.
  EXPECT_EQ(closest_point_on_triangle({5.0f, 1.0f, 0.0f}, a, b, c), c);
  const glm::vec3 above = closest_point_on_triangle({2.5f, 2e-5f, 3.0f}, a, b, c);
  EXPECT_VEC3_NEAR(above, glm::vec3(2.5f, 2e-5f, 0.0f), 3e-7f);
  EXPECT_NEAR(above.y, 2e-5f, 1e-11f);
  const glm::vec3 below = closest_point_on_triangle({2.5f, -1.0f, 0.5f}, a, b, c);
  EXPECT_VEC3_NEAR(below, glm::vec3(2.5f, 0.0f, 0.0f), 3e-7f);
  EXPECT_EQ(below.y, 0.0f);
  EXPECT_EQ(closest_point_on_triangle({-1.0f, 0.0f, 0.0f}, a, b, c), a);
  EXPECT_EQ(closest_point_on_triangle({11.0f, 3.0f, 0.0f}, a, b, c), b);
}

TEST(ClosestPointOnTriangle, DegenerateTrianglesAreTheirEdges) {
  // Collinear, c between a and b: the segment from (0,0,0) to (2,0,0).
  EXPECT_VEC3_NEAR(closest_point_on_triangle({1.5f, 1.0f, 0.0f}, {0, 0, 0}, {2, 0, 0}, {1, 0, 0}),
                   glm::vec3(1.5f, 0.0f, 0.0f), 1e-6f);
  // Two coincident vertices: the segment from (0,0,0) to (0,0,3).
  EXPECT_VEC3_NEAR(closest_point_on_triangle({1.0f, 0.0f, 2.0f}, {0, 0, 0}, {0, 0, 0}, {0, 0, 3}),
                   glm::vec3(0.0f, 0.0f, 2.0f), 1e-6f);
  // A point.
  EXPECT_EQ(closest_point_on_triangle({1.0f, 2.0f, 3.0f}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}),
            glm::vec3(1.0f));
}

TEST(ClosestPointOnTriangle, RandomTrianglesMatchTheReference) {
  TestRandom random(77);
  for (int i = 0; i < 5000; ++i) {
    const glm::vec3 a = random.in_box(glm::vec3(-2.0f), glm::vec3(2.0f));
    const glm::vec3 b = random.in_box(glm::vec3(-2.0f), glm::vec3(2.0f));
    // Every fourth triangle a sliver: c near the segment ab.
    const glm::vec3 c = i % 4 == 0 ? glm::mix(a, b, random.uniform(-0.5f, 1.5f)) +
                                         random.in_box(glm::vec3(-1e-3f), glm::vec3(1e-3f))
                                   : random.in_box(glm::vec3(-2.0f), glm::vec3(2.0f));
    const glm::vec3 p = random.in_box(glm::vec3(-3.0f), glm::vec3(3.0f));
    const glm::vec3 q = closest_point_on_triangle(p, a, b, c);
    const double expected =
        reference_triangle_distance(glm::dvec3(p), glm::dvec3(a), glm::dvec3(b), glm::dvec3(c));
    EXPECT_NEAR(glm::length(glm::dvec3(p) - glm::dvec3(q)), expected, 1e-6);
    EXPECT_NEAR(
        reference_triangle_distance(glm::dvec3(q), glm::dvec3(a), glm::dvec3(b), glm::dvec3(c)),
        0.0, 1e-6);
  }
}

// ---- Bvh::closest_point against the brute force. ----

TEST(BvhClosestPoint, RandomSoupMatchesBruteForce) {
  TriangleMesh mesh = random_soup(5, 600, 5.0f, 0.8f);
  // Two degenerate triangles, which are not part of the surface.
  mesh.positions.insert(mesh.positions.end(), {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  const auto n = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.indices.insert(mesh.indices.end(), {n - 3, n - 2, n - 1, n - 1, n - 1, n - 2});
  const Bvh bvh = Bvh::build(mesh);
  TestRandom random(6);
  Tally tally;
  for (int i = 0; i < 2500; ++i) {
    const glm::vec3 p = random.in_box(glm::vec3(-7.0f), glm::vec3(7.0f));
    const float max_distance = i % 3 == 0 ? random.uniform(0.0f, 1.0f) : kInf;
    expect_matches_reference(bvh, mesh, p, max_distance, &tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.found, tally.queries * 2 / 3);
  EXPECT_GT(tally.ids_compared, tally.found / 2);
}

TEST(BvhClosestPoint, BoxesMatchBruteForce) {
  TriangleMesh mesh;
  TestRandom random(8);
  for (int i = 0; i < 20; ++i) {
    append_box(mesh, random.in_box(glm::vec3(-4.0f), glm::vec3(4.0f)),
               random.in_box(glm::vec3(0.1f), glm::vec3(1.0f)), random.uniform(-3.0f, 3.0f));
  }
  const Bvh bvh = Bvh::build(mesh);
  Tally tally;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 p = random.in_box(glm::vec3(-5.5f), glm::vec3(5.5f));
    expect_matches_reference(bvh, mesh, p, i % 2 == 0 ? 0.5f : kInf, &tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.found, tally.queries / 2);
  EXPECT_GT(tally.ids_compared, tally.found / 10);
}

TEST(BvhClosestPoint, HeightfieldColliderMatchesBruteForce) {
  TerrainDesc desc = TerrainDesc::mixed(3);
  desc.cells_per_side = 64;
  const Heightfield field(desc);
  TriangleMesh props;
  append_box(props, {2.0f, field.height_at(2.0f, 1.0f) + 0.3f, 1.0f}, glm::vec3(0.5f, 0.3f, 0.4f),
             0.7f);
  const MeshCollider collider(field, props);
  TestRandom random(9);
  Tally tally;
  const float half = 0.5f * desc.size;
  for (int i = 0; i < 1500; ++i) {
    // Near the ground, as a creature's body is, and every tenth near the prop.
    const float x = i % 10 == 0 ? random.uniform(1.0f, 3.0f) : random.uniform(-half, half);
    const float z = i % 10 == 0 ? random.uniform(0.0f, 2.0f) : random.uniform(-half, half);
    const glm::vec3 p(x, field.height_at(x, z) + random.uniform(-0.3f, 1.0f), z);
    const float max_distance = i % 2 == 0 ? 0.5f : kInf;
    SCOPED_TRACE(i);
    expect_matches_reference(collider.bvh(), collider.mesh(), p, max_distance, &tally);
    if (HasFatalFailure()) return;
    const std::optional<ClosestPoint> through_collider = collider.closest_point(p, max_distance);
    const std::optional<ClosestPoint> through_bvh = collider.bvh().closest_point(p, max_distance);
    ASSERT_EQ(through_collider.has_value(), through_bvh.has_value());
    if (through_bvh) {
      EXPECT_EQ(through_collider->triangle, through_bvh->triangle);
      EXPECT_EQ(through_collider->distance, through_bvh->distance);
    }
  }
  EXPECT_GT(tally.found, tally.queries / 2);
}

// ---- By hand: the unit box centred at the origin, faces at +-0.5. ----

TriangleMesh unit_box() {
  TriangleMesh mesh;
  append_box(mesh, glm::vec3(0.0f), glm::vec3(0.5f), 0.0f);
  return mesh;
}

// Every triangle of the mesh touching `point` (within 1e-6), lowest index first.
std::vector<std::uint32_t> triangles_touching(const TriangleMesh& mesh, const glm::vec3& point) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    if (reference_distance_to(mesh, t, point) < 1e-6) out.push_back(t);
  }
  return out;
}

TEST(BvhClosestPoint, UnitBoxOutsideAFace) {
  const TriangleMesh mesh = unit_box();
  const Bvh bvh = Bvh::build(mesh);
  const auto got = bvh.closest_point({0.1f, 2.0f, -0.2f}, kInf);
  ASSERT_TRUE(got);
  EXPECT_VEC3_NEAR(got->point, glm::vec3(0.1f, 0.5f, -0.2f), 1e-6f);
  EXPECT_FLOAT_EQ(got->distance, 1.5f);
  EXPECT_VEC3_NEAR(got->normal, glm::vec3(0.0f, 1.0f, 0.0f), 1e-6f);
  const std::vector<std::uint32_t> touching = triangles_touching(mesh, {0.1f, 0.5f, -0.2f});
  ASSERT_FALSE(touching.empty());
  EXPECT_EQ(got->triangle, touching.front());
}

TEST(BvhClosestPoint, UnitBoxBeyondAnEdgeIsTheDistanceToTheEdgeLine) {
  const TriangleMesh mesh = unit_box();
  const Bvh bvh = Bvh::build(mesh);
  // Beyond the edge x = y = 0.5: the distance to that line, sqrt(1^2 + 1^2).
  const auto got = bvh.closest_point({1.5f, 1.5f, 0.1f}, kInf);
  ASSERT_TRUE(got);
  EXPECT_VEC3_NEAR(got->point, glm::vec3(0.5f, 0.5f, 0.1f), 1e-6f);
  EXPECT_NEAR(got->distance, std::sqrt(2.0f), 1e-6f);
  // Triangles of the +X and the +Y face share the point: the lowest index wins, and the normal is
  // that triangle's face normal.
  const std::vector<std::uint32_t> touching = triangles_touching(mesh, {0.5f, 0.5f, 0.1f});
  ASSERT_GE(touching.size(), 2u);
  EXPECT_EQ(got->triangle, touching.front());
  EXPECT_VEC3_NEAR(got->normal, unit_normal(mesh, touching.front()), 1e-6f);
  EXPECT_TRUE(got->normal == glm::vec3(1, 0, 0) || got->normal == glm::vec3(0, 1, 0));
}

TEST(BvhClosestPoint, UnitBoxBeyondACornerIsTheDistanceToTheVertex) {
  const TriangleMesh mesh = unit_box();
  const Bvh bvh = Bvh::build(mesh);
  const auto got = bvh.closest_point({1.5f, -2.0f, 1.0f}, kInf);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->point, glm::vec3(0.5f, -0.5f, 0.5f));
  EXPECT_NEAR(got->distance, std::sqrt(1.0f + 2.25f + 0.25f), 1e-6f);
  EXPECT_EQ(got->triangle, triangles_touching(mesh, {0.5f, -0.5f, 0.5f}).front());
}

TEST(BvhClosestPoint, InsideTheBoxTheNormalStillFacesOut) {
  const Bvh bvh = Bvh::build(unit_box());
  const glm::vec3 p(0.1f, 0.3f, 0.0f);
  const auto got = bvh.closest_point(p, kInf);
  ASSERT_TRUE(got);
  EXPECT_VEC3_NEAR(got->point, glm::vec3(0.1f, 0.5f, 0.0f), 1e-6f);
  EXPECT_NEAR(got->distance, 0.2f, 1e-6f);
  EXPECT_VEC3_NEAR(got->normal, glm::vec3(0.0f, 1.0f, 0.0f), 1e-6f);
  EXPECT_LT(glm::dot(got->normal, p - got->point), 0.0f);  // not flipped towards p
}

TEST(BvhClosestPoint, MaxDistanceIsInclusive) {
  const Bvh bvh = Bvh::build(unit_box());
  const glm::vec3 p(0.0f, 2.0f, 0.0f);  // 1.5 above the top face, exactly in float
  const auto at = bvh.closest_point(p, 1.5f);
  ASSERT_TRUE(at);
  EXPECT_EQ(at->distance, 1.5f);
  EXPECT_FALSE(bvh.closest_point(p, std::nextafter(1.5f, 0.0f)));
  EXPECT_FALSE(bvh.closest_point(p, 1.0f));
  EXPECT_TRUE(bvh.closest_point(p, 2.0f));
  // A point on the surface is found at distance 0 with max_distance 0.
  const auto on = bvh.closest_point({0.2f, 0.5f, 0.1f}, 0.0f);
  ASSERT_TRUE(on);
  EXPECT_EQ(on->distance, 0.0f);
  EXPECT_FALSE(bvh.closest_point({0.2f, 0.6f, 0.1f}, 0.0f));
}

TEST(BvhClosestPoint, BadInputGivesNothing) {
  const Bvh bvh = Bvh::build(unit_box());
  const glm::vec3 p(0.0f, 2.0f, 0.0f);
  EXPECT_FALSE(bvh.closest_point({kNaN, 0.0f, 0.0f}, kInf));
  EXPECT_FALSE(bvh.closest_point({0.0f, kInf, 0.0f}, kInf));
  EXPECT_FALSE(bvh.closest_point({0.0f, 0.0f, -kInf}, 1.0f));
  EXPECT_FALSE(bvh.closest_point(p, -1.0f));
  EXPECT_FALSE(bvh.closest_point(p, -1e-30f));
  EXPECT_FALSE(bvh.closest_point(p, kNaN));
  EXPECT_FALSE(bvh.closest_point(p, -kInf));
  const auto unlimited = bvh.closest_point(p, kInf);
  ASSERT_TRUE(unlimited);
  EXPECT_EQ(unlimited->distance, 1.5f);
}

TEST(BvhClosestPoint, EmptyTreesFindNothing) {
  EXPECT_FALSE(Bvh{}.closest_point(glm::vec3(0.0f), kInf));
  EXPECT_FALSE(Bvh::build(TriangleMesh{}).closest_point(glm::vec3(0.0f), kInf));
  // Only degenerate triangles: nothing in the tree.
  TriangleMesh flat;
  flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.indices = {0, 1, 2};
  EXPECT_FALSE(Bvh::build(flat).closest_point(glm::vec3(1.0f, 0.0f, 0.0f), kInf));
}

TEST(BvhClosestPoint, FarPointsAreFoundWithoutOverflow) {
  const Bvh bvh = Bvh::build(unit_box());
  const auto got = bvh.closest_point({1000.5f, 0.0f, 0.0f}, kInf);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->distance, 1000.0f);
  EXPECT_VEC3_NEAR(got->normal, glm::vec3(1.0f, 0.0f, 0.0f), 1e-6f);
}

TEST(MeshColliderClosestPoint, PlainMeshForwardsToItsBvh) {
  const MeshCollider collider(unit_box());
  const auto got = collider.closest_point({0.0f, -3.0f, 0.0f}, 10.0f);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->distance, 2.5f);
  EXPECT_VEC3_NEAR(got->normal, glm::vec3(0.0f, -1.0f, 0.0f), 1e-6f);
  EXPECT_FALSE(collider.closest_point({0.0f, -3.0f, 0.0f}, 2.0f));
}

TEST(MeshColliderClosestPoint, FlatFieldWithAPropNumbersThePropAfterTheField) {
  TerrainDesc desc = TerrainDesc::flat();
  desc.size = 8.0f;
  desc.cells_per_side = 4;
  const Heightfield field(desc);
  TriangleMesh props;
  append_box(props, {0.0f, 1.0f, 0.0f}, glm::vec3(0.5f), 0.0f);  // floating 0.5 m above y = 0
  const MeshCollider collider(field, props);
  const std::uint32_t field_triangles = 2 * 4 * 4;
  // Just under the box's bottom face (y = 0.5), nearer to it than to the ground.
  const auto near_prop = collider.closest_point({0.1f, 0.4f, 0.1f}, kInf);
  ASSERT_TRUE(near_prop);
  EXPECT_GE(near_prop->triangle, field_triangles);
  EXPECT_NEAR(near_prop->distance, 0.1f, 1e-6f);
  EXPECT_VEC3_NEAR(near_prop->normal, glm::vec3(0.0f, -1.0f, 0.0f), 1e-6f);
  // Nearer the ground: a field triangle, normal up.
  const auto near_ground = collider.closest_point({2.0f, 0.3f, -3.0f}, kInf);
  ASSERT_TRUE(near_ground);
  EXPECT_LT(near_ground->triangle, field_triangles);
  EXPECT_NEAR(near_ground->distance, 0.3f, 1e-6f);
  EXPECT_VEC3_NEAR(near_ground->normal, glm::vec3(0.0f, 1.0f, 0.0f), 1e-6f);
}

}  // namespace
}  // namespace skitter::physics
