// MeshCollider built from a Heightfield answers rays from the field's grid: the same hits as the
// plain mesh's BVH (bit for bit, up to which of two triangles sharing the hit edge is named), an
// independent double-precision reference, hand-worked stair geometry, and props beside the field.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "reference_raycast.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/terrain.hpp"

namespace skitter::physics {
namespace {

using testing::TestRandom;

constexpr float kInf = std::numeric_limits<float>::infinity();

TerrainDesc small_hills(float size, int cells) {
  TerrainDesc desc = TerrainDesc::hills(5);
  desc.size = size;
  desc.cells_per_side = cells;
  desc.noise.amplitude = 1.2f;
  desc.noise.wavelength = 4.0f;
  return desc;
}

std::set<std::uint32_t> triangle_vertices(const TriangleMesh& mesh, std::uint32_t triangle) {
  return {mesh.indices[3 * triangle], mesh.indices[3 * triangle + 1],
          mesh.indices[3 * triangle + 2]};
}

bool share_a_vertex(const TriangleMesh& mesh, std::uint32_t a, std::uint32_t b) {
  for (const std::uint32_t v : triangle_vertices(mesh, a)) {
    if (triangle_vertices(mesh, b).count(v) != 0) return true;
  }
  return false;
}

// The grid's answer equals the BVH's: same distance and point bits; the same triangle and normal,
// unless the ray hits where two triangles meet, which then both lie at that distance.
void expect_same_hit(const MeshCollider& grid, const MeshCollider& plain, const Ray& ray,
                     const RayCastOptions& options = {}) {
  const std::optional<RayHit> g = grid.closest_hit(ray, options);
  const std::optional<RayHit> p = plain.closest_hit(ray, options);
  ASSERT_EQ(g.has_value(), p.has_value())
      << "ray (" << ray.origin.x << ", " << ray.origin.y << ", " << ray.origin.z << ") dir ("
      << ray.direction.x << ", " << ray.direction.y << ", " << ray.direction.z << ")";
  EXPECT_EQ(grid.any_hit(ray, options), plain.any_hit(ray, options));
  if (!g) return;
  EXPECT_EQ(g->distance, p->distance);
  EXPECT_EQ(g->point, p->point);
  if (g->triangle != p->triangle) {
    EXPECT_TRUE(share_a_vertex(plain.mesh(), g->triangle, p->triangle))
        << g->triangle << " vs " << p->triangle;
  } else {
    EXPECT_EQ(g->normal, p->normal);
  }
}

TEST(HeightfieldGrid, CopiesTheFieldsLayout) {
  const Heightfield field(small_hills(8.0f, 16));
  const MeshCollider collider(field);
  EXPECT_FALSE(collider.grid().empty());
  EXPECT_EQ(collider.grid().cells_per_side(), 16);
  EXPECT_EQ(collider.grid().triangle_count(), 2u * 16u * 16u);
  EXPECT_EQ(collider.mesh().positions, field.to_mesh().positions);
  EXPECT_EQ(collider.mesh().indices, field.to_mesh().indices);
  EXPECT_TRUE(MeshCollider(field.to_mesh()).grid().empty());
}

// A staircase along +X from x = 0 (terrain.hpp: tread k covers x in [k - 1, k) at height 0.3 k, the
// top tread goes on), on 0.25 m cells: each riser is a one-cell slope ending at x = k - 1, whose
// vertex already has tread k's height.
TEST(HeightfieldGrid, HandWorkedStairs) {
  TerrainDesc desc;
  desc.size = 8.0f;
  desc.cells_per_side = 32;
  desc.staircases.push_back(StepsDesc{{0.0f, 0.0f}, {1.0f, 0.0f}, 0.3f, 1.0f, 3});
  const MeshCollider collider{Heightfield(desc)};
  // Straight down onto the middle of tread 2 (x in [1, 2)): height 0.6.
  auto hit = collider.closest_hit({{1.4f, 5.0f, 0.3f}, {0.0f, -1.0f, 0.0f}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 4.4f, 1e-5f);
  EXPECT_NEAR(hit->normal.y, 1.0f, 1e-6f);
  // Horizontally along +X at y = 0.15 into the first riser, x in [-0.25, 0] rising 0 -> 0.3: half
  // way up, at x = -0.125. The slope's normal is (-0.3, 0.25, 0) normalised.
  hit = collider.closest_hit({{-2.0f, 0.15f, 0.6f}, {1.0f, 0.0f, 0.0f}, 10.0f});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.x, -0.125f, 1e-5f);
  const glm::vec3 slope_normal = glm::normalize(glm::vec3(-0.3f, 0.25f, 0.0f));
  EXPECT_NEAR(glm::dot(hit->normal, slope_normal), 1.0f, 1e-5f);
  // Down at 45 degrees from above tread 3 towards -X: from (3.5, 1.5) the ray drops 0.6 m to
  // tread 3 (y = 0.9) at x = 2.9, which is on tread 3 (x >= 2).
  hit = collider.closest_hit({{3.5f, 1.5f, -1.0f}, {-1.0f, -1.0f, 0.0f}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.x, 2.9f, 1e-5f);
  EXPECT_NEAR(hit->point.y, 0.9f, 1e-5f);
  // Outside the square, and pointing away from it: nothing.
  EXPECT_FALSE(collider.closest_hit({{5.0f, 1.0f, 0.0f}, {0.0f, -1.0f, 0.0f}}));
  EXPECT_FALSE(collider.closest_hit({{0.5f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}));
}

TEST(HeightfieldGrid, MatchesTheBvhAndTheReferenceOnRandomRays) {
  const Heightfield field(small_hills(16.0f, 64));
  const MeshCollider grid(field);
  const MeshCollider plain(field.to_mesh());
  TestRandom random(77);
  const float half = 8.5f;  // a little beyond the square
  for (int i = 0; i < 4000; ++i) {
    const float x = random.uniform(-half, half);
    const float z = random.uniform(-half, half);
    const float ground = field.height_at(x, z);
    Ray ray;
    switch (i % 6) {
      case 0:  // a foothold probe: straight down from just above the ground
        ray = {{x, ground + random.uniform(0.05f, 1.0f), z}, {0.0f, -1.0f, 0.0f}, 2.0f};
        break;
      case 1:  // a tilted probe
        ray = {{x, ground + random.uniform(0.1f, 1.0f), z},
               {random.uniform(-0.3f, 0.3f), -1.0f, random.uniform(-0.3f, 0.3f)},
               random.uniform(0.2f, 2.0f)};
        break;
      case 2:  // unbounded, any direction: most fall back to the tree
        ray = {
            {x, random.uniform(-2.0f, 3.0f), z},
            {random.uniform(-1.0f, 1.0f), random.uniform(-1.0f, 1.0f), random.uniform(-1.0f, 1.0f)},
            kInf};
        break;
      case 3:  // nearly horizontal, short: a clearance probe
        ray = {
            {x, ground + random.uniform(-0.05f, 0.3f), z},
            {random.uniform(-1.0f, 1.0f), random.uniform(-0.1f, 0.1f), random.uniform(-1.0f, 1.0f)},
            random.uniform(0.1f, 1.0f)};
        break;
      case 4:  // straight up from below: back faces
        ray = {{x, ground - random.uniform(0.0f, 1.0f), z}, {0.0f, 1.0f, 0.0f}, 3.0f};
        break;
      default:  // down from far above, unbounded
        ray = {{x, 50.0f, z}, {0.0f, -1.0f, 0.0f}, kInf};
        break;
    }
    for (const bool back : {true, false}) {
      expect_same_hit(grid, plain, ray, RayCastOptions{back});
      const auto reference = testing::reference_closest_hit(plain.mesh(), ray.origin, ray.direction,
                                                            ray.max_distance, !back);
      const auto hit = grid.closest_hit(ray, RayCastOptions{back});
      // Grazing hits may go either way in float; away from them the reference agrees.
      if (reference && hit) {
        EXPECT_NEAR(hit->distance, reference->distance, 1e-4);
      }
    }
  }
}

// Probes through grid vertices, along grid lines and along cell diagonals: rays the grid must not
// lose through rounding in which cell they fall.
TEST(HeightfieldGrid, RaysThroughVerticesEdgesAndDiagonalsStillHit) {
  const Heightfield field(small_hills(4.0f, 16));
  const MeshCollider grid(field);
  const MeshCollider plain(field.to_mesh());
  const float cell = field.cell_size();
  for (int ix = 0; ix <= 16; ++ix) {
    for (int iz = 0; iz <= 16; ++iz) {
      const glm::vec3 v = field.vertex_position(ix, iz);
      for (const glm::vec2 offset :
           {glm::vec2(0.0f), glm::vec2(0.5f * cell, 0.0f), glm::vec2(0.0f, 0.5f * cell),
            glm::vec2(0.5f * cell), glm::vec2(0.25f * cell)}) {
        const Ray down{{v.x + offset.x, v.y + 1.0f, v.z + offset.y}, {0.0f, -1.0f, 0.0f}, 3.0f};
        expect_same_hit(grid, plain, down);
        const bool inside = v.x + offset.x <= 2.0f && v.z + offset.y <= 2.0f;
        if (inside) {
          EXPECT_TRUE(grid.closest_hit(down)) << ix << ", " << iz;
        }
        // Along the grid line x = v.x, slanted in z.
        expect_same_hit(grid, plain, {{v.x, v.y + 0.5f, v.z}, {0.0f, -1.0f, 0.4f}, 2.0f});
      }
    }
  }
}

TEST(HeightfieldGrid, PropsBesideTheFieldAreHitAndNumberedAfterIt) {
  const Heightfield field(small_hills(16.0f, 64));
  TriangleMesh props;
  append_box(props, {1.0f, field.height_at(1.0f, 2.0f) + 0.2f, 2.0f}, glm::vec3(0.4f, 0.3f, 0.4f),
             0.4f);
  append_box(props, {-3.0f, field.height_at(-3.0f, 0.0f), 0.0f}, glm::vec3(0.5f), -0.2f);
  TriangleMesh merged = field.to_mesh();
  const auto base = static_cast<std::uint32_t>(merged.positions.size());
  merged.positions.insert(merged.positions.end(), props.positions.begin(), props.positions.end());
  for (const std::uint32_t index : props.indices) merged.indices.push_back(index + base);
  const MeshCollider grid(field, props);
  const MeshCollider plain(merged);
  EXPECT_EQ(grid.mesh().indices, merged.indices);

  // Straight down onto the first box's top: a prop triangle, numbered after the field's.
  const auto top = grid.closest_hit({{1.0f, 5.0f, 2.0f}, {0.0f, -1.0f, 0.0f}});
  ASSERT_TRUE(top);
  EXPECT_GE(top->triangle, grid.grid().triangle_count());
  EXPECT_NEAR(top->point.y, field.height_at(1.0f, 2.0f) + 0.5f, 1e-5f);
  TestRandom random(3);
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 origin(random.uniform(-4.0f, 2.0f), random.uniform(-0.5f, 2.0f),
                           random.uniform(-1.0f, 3.0f));
    const glm::vec3 dir(random.uniform(-1.0f, 1.0f), random.uniform(-1.0f, 0.3f),
                        random.uniform(-1.0f, 1.0f));
    expect_same_hit(grid, plain, {origin, dir, random.uniform(0.2f, 3.0f)});
  }
}

TEST(HeightfieldGrid, BatchedCastsEqualSingleCasts) {
  const Heightfield field(small_hills(16.0f, 64));
  const MeshCollider grid(field);
  TestRandom random(11);
  std::vector<Ray> rays;
  for (int i = 0; i < 300; ++i) {
    const float x = random.uniform(-8.0f, 8.0f);
    const float z = random.uniform(-8.0f, 8.0f);
    rays.push_back({{x, field.height_at(x, z) + 0.5f, z}, {0.1f, -1.0f, 0.0f}, 1.5f});
  }
  rays.push_back({{0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 1.0f});  // disabled: no hit
  std::vector<std::optional<RayHit>> out(rays.size());
  grid.closest_hits(rays, out);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto single = grid.closest_hit(rays[i]);
    ASSERT_EQ(out[i].has_value(), single.has_value());
    if (single) {
      EXPECT_EQ(out[i]->distance, single->distance);
      EXPECT_EQ(out[i]->triangle, single->triangle);
    }
  }
  EXPECT_FALSE(out.back());
  std::vector<std::optional<RayHit>> wrong(2);
  EXPECT_THROW(grid.closest_hits(rays, wrong), physics::Error);
}

}  // namespace
}  // namespace skitter::physics
