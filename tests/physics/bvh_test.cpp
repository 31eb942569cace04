// Bvh: closest-hit and any-hit against a brute-force double-precision loop over every triangle
// (reference_raycast.hpp), on random triangle soups, a terrain and awkward distributions.

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "reference_raycast.hpp"
#include "skitter/physics/bvh.hpp"
#include "skitter/physics/terrain.hpp"

namespace skitter::physics {
namespace {

using testing::random_soup;
using testing::reference_closest_hit;
using testing::TestRandom;

struct Tally {
  int rays = 0;
  int hits = 0;
};

// Casts one ray through the Bvh and the reference and checks they agree.
void expect_matches_reference(const Bvh& bvh, const TriangleMesh& mesh, const Ray& ray,
                              bool back_faces, Tally* tally) {
  const RayCastOptions options{back_faces};
  const auto hit = bvh.closest_hit(ray, options);
  const auto expected =
      reference_closest_hit(mesh, ray.origin, ray.direction, ray.max_distance, !back_faces);
  ++tally->rays;
  EXPECT_EQ(bvh.any_hit(ray, options), hit.has_value());
  ASSERT_EQ(hit.has_value(), expected.has_value())
      << "origin " << ray.origin.x << " " << ray.origin.y << " " << ray.origin.z << " dir "
      << ray.direction.x << " " << ray.direction.y << " " << ray.direction.z;
  if (!hit) return;
  ++tally->hits;
  const double tolerance = 1e-5 * std::max(1.0, expected->distance);
  EXPECT_NEAR(hit->distance, expected->distance, tolerance);
  if (hit->triangle != expected->triangle) {
    // Only acceptable when both triangles are (to rounding) equally close.
    const auto& p = mesh.positions;
    const auto& i = mesh.indices;
    const std::uint32_t t = hit->triangle;
    const auto other = testing::reference_ray_triangle(
        glm::dvec3(ray.origin), glm::normalize(glm::dvec3(ray.direction)), glm::dvec3(p[i[3 * t]]),
        glm::dvec3(p[i[3 * t + 1]]), glm::dvec3(p[i[3 * t + 2]]), !back_faces);
    ASSERT_TRUE(other.has_value());
    EXPECT_NEAR(*other, expected->distance, tolerance);
  }
  const glm::vec3 expected_point = ray.origin + hit->distance * glm::normalize(ray.direction);
  EXPECT_NEAR(glm::length(hit->point - expected_point), 0.0f, 1e-4f);
  EXPECT_NEAR(glm::length(hit->normal), 1.0f, 1e-5f);
}

TEST(Bvh, EmptyMeshNeverHits) {
  const Bvh bvh = Bvh::build(TriangleMesh{});
  EXPECT_EQ(bvh.node_count(), 0u);
  EXPECT_EQ(bvh.triangle_count(), 0u);
  EXPECT_EQ(bvh.depth(), 0u);
  EXPECT_EQ(bvh.bounds().min, glm::vec3(0.0f));
  EXPECT_FALSE(bvh.closest_hit({{0.0f, 1.0f, 0.0f}, {0.0f, -1.0f, 0.0f}}));
  EXPECT_FALSE(bvh.any_hit({{0.0f, 1.0f, 0.0f}, {0.0f, -1.0f, 0.0f}}));
  EXPECT_FALSE(Bvh{}.closest_hit({{0.0f, 1.0f, 0.0f}, {0.0f, -1.0f, 0.0f}}));
}

TEST(Bvh, StructureAndBounds) {
  const TriangleMesh mesh = random_soup(7, 1000, 10.0f, 0.5f);
  const Bvh bvh = Bvh::build(mesh);
  EXPECT_EQ(bvh.triangle_count(), 1000u);
  // 4-wide nodes over leaves of at most 4 triangles: at least 1000 / 16 nodes, and fewer nodes
  // than leaves (each node but the root is one of its parent's four children).
  EXPECT_GE(bvh.node_count(), 1000u / 16u);
  EXPECT_LT(bvh.node_count(), 1000u / 2u);
  EXPECT_GE(bvh.depth(), 3u);  // log4(1000 / 4) levels at least
  EXPECT_LE(bvh.depth(), static_cast<std::size_t>(Bvh::kMaxDepth));
  glm::vec3 lo(mesh.positions[0]), hi(mesh.positions[0]);
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  EXPECT_EQ(bvh.bounds().min, lo);
  EXPECT_EQ(bvh.bounds().max, hi);
}

TEST(Bvh, RandomSoupMatchesBruteForce) {
  const TriangleMesh mesh = random_soup(42, 2000, 10.0f, 1.0f);
  const Bvh bvh = Bvh::build(mesh);
  TestRandom random(1234);
  Tally tally;
  for (int i = 0; i < 3000; ++i) {
    Ray ray;
    ray.origin = random.in_box(glm::vec3(-14.0f), glm::vec3(14.0f));
    ray.direction = random.unit_vector() * random.uniform(0.1f, 10.0f);
    if (i % 3 == 0) ray.max_distance = random.uniform(0.0f, 8.0f);
    expect_matches_reference(bvh, mesh, ray, /*back_faces=*/i % 2 == 0, &tally);
    if (HasFatalFailure()) return;
  }
  // The case mix is meaningful: plenty of both hits and misses.
  EXPECT_GT(tally.hits, tally.rays / 10);
  EXPECT_LT(tally.hits, tally.rays * 4 / 5);
}

TEST(Bvh, TerrainMatchesBruteForce) {
  TerrainDesc desc = TerrainDesc::mixed(5);
  desc.cells_per_side = 48;
  const TriangleMesh mesh = Heightfield(desc).to_mesh();
  const Bvh bvh = Bvh::build(mesh);
  TestRandom random(99);
  Tally tally;
  const float half = 0.5f * desc.size;
  for (int i = 0; i < 1500; ++i) {
    Ray ray;
    if (i % 2 == 0) {  // downward, as the legs cast
      ray.origin = glm::vec3(random.uniform(-half, half), 5.0f, random.uniform(-half, half));
      ray.direction = glm::vec3(0.0f, -1.0f, 0.0f);
    } else {  // anywhere, any way
      ray.origin = random.in_box(glm::vec3(-half, -2.0f, -half), glm::vec3(half, 4.0f, half));
      ray.direction = random.unit_vector();
    }
    expect_matches_reference(bvh, mesh, ray, /*back_faces=*/i % 4 < 2, &tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.hits, tally.rays / 2);
}

TEST(Bvh, DownwardRaysThroughTerrainGridVerticesAndEdgesAllHit) {
  // Rays straight down through every grid vertex and the middle of every edge of a hilly grid:
  // the spots where a non-watertight test leaks. Each must hit at the vertex/edge height.
  TerrainDesc desc = TerrainDesc::hills(3);
  desc.cells_per_side = 24;
  desc.size = 24.0f;  // 1 m cells: vertex and edge-midpoint coordinates are exact
  const Heightfield field(desc);
  const Bvh bvh = Bvh::build(field.to_mesh());
  for (int iz = 0; iz <= 24; ++iz) {
    for (int ix = 0; ix <= 24; ++ix) {
      const glm::vec3 v = field.vertex_position(ix, iz);
      const auto hit = bvh.closest_hit({v + glm::vec3(0.0f, 10.0f, 0.0f), {0.0f, -1.0f, 0.0f}});
      ASSERT_TRUE(hit) << ix << " " << iz;
      EXPECT_NEAR(hit->point.y, v.y, 1e-5f);
      if (ix < 24) {
        const glm::vec3 w = field.vertex_position(ix + 1, iz);
        const glm::vec3 mid = 0.5f * (v + w);
        const auto edge =
            bvh.closest_hit({mid + glm::vec3(0.0f, 10.0f, 0.0f), {0.0f, -1.0f, 0.0f}});
        ASSERT_TRUE(edge) << ix << " " << iz;
        EXPECT_NEAR(edge->point.y, mid.y, 1e-5f);
      }
    }
  }
}

TEST(Bvh, DuplicateTrianglesAndCoincidentCentroids) {
  // 500 copies of one triangle: no split can separate them; the build must still finish.
  TriangleMesh mesh;
  mesh.positions = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f}};
  for (int i = 0; i < 500; ++i) mesh.indices.insert(mesh.indices.end(), {0, 1, 2});
  const Bvh bvh = Bvh::build(mesh);
  EXPECT_EQ(bvh.triangle_count(), 500u);
  const auto hit = bvh.closest_hit({{0.25f, 1.0f, 0.75f}, {0.0f, -1.0f, 0.0f}});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 1.0f);
  EXPECT_LT(hit->triangle, 500u);
}

TEST(Bvh, ExponentiallySpacedTrianglesKeepTheDepthBounded) {
  // Triangles at x = 1.25^k, each a tenth as big as its distance to the next: a distribution that
  // drives SAH trees deep. The build caps the depth so the traversal stack cannot overflow.
  TriangleMesh mesh;
  for (int k = 0; k < 300; ++k) {
    const float x = std::pow(1.25f, static_cast<float>(k - 150));
    const float s = 0.02f * x;
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {{x, 0.0f, 0.0f}, {x, 0.0f, s}, {x + s, 0.0f, s}});
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
  }
  const Bvh bvh = Bvh::build(mesh);
  EXPECT_LE(bvh.depth(), static_cast<std::size_t>(Bvh::kMaxDepth));
  for (int k = 0; k < 300; k += 7) {
    const float x = std::pow(1.25f, static_cast<float>(k - 150));
    const float s = 0.02f * x;
    const Ray ray{{x + 0.25f * s, 1.0f, 0.75f * s}, {0.0f, -1.0f, 0.0f}};
    const auto hit = bvh.closest_hit(ray);
    ASSERT_TRUE(hit) << k;
    EXPECT_EQ(hit->triangle, static_cast<std::uint32_t>(k));
  }
}

TEST(Bvh, QueriesOnAConstTreeAreRepeatable) {
  const TriangleMesh mesh = random_soup(11, 300, 5.0f, 1.0f);
  const Bvh bvh = Bvh::build(mesh);
  const Bvh rebuilt = Bvh::build(mesh);
  TestRandom random(5);
  for (int i = 0; i < 200; ++i) {
    const Ray ray{random.in_box(glm::vec3(-6.0f), glm::vec3(6.0f)), random.unit_vector()};
    const auto a = bvh.closest_hit(ray);
    const auto b = rebuilt.closest_hit(ray);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) {
      EXPECT_EQ(a->distance, b->distance);
      EXPECT_EQ(a->triangle, b->triangle);
    }
  }
}

}  // namespace
}  // namespace skitter::physics
