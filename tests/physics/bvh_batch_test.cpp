// Bvh::closest_hits against Bvh::closest_hit, bit for bit: for every ray of a batch the batch must
// give exactly the single cast's result (hit or not, distance, point, normal, triangle), whatever
// the batch's mix of coherent groups, incoherent rays and disabled rays. The single casts are
// checked against the brute-force reference (reference_raycast.hpp) on a sample of the same rays,
// so the two cannot agree on something wrong.

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "reference_raycast.hpp"
#include "skitter/physics/bvh.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/terrain.hpp"

namespace skitter::physics {
namespace {

using testing::random_soup;
using testing::reference_closest_hit;
using testing::TestRandom;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A hit's bits: equal means bit-identical (a -0 or a NaN would show).
std::array<std::uint32_t, 8> bits(const RayHit& hit) {
  return {std::bit_cast<std::uint32_t>(hit.distance), std::bit_cast<std::uint32_t>(hit.point.x),
          std::bit_cast<std::uint32_t>(hit.point.y),  std::bit_cast<std::uint32_t>(hit.point.z),
          std::bit_cast<std::uint32_t>(hit.normal.x), std::bit_cast<std::uint32_t>(hit.normal.y),
          std::bit_cast<std::uint32_t>(hit.normal.z), hit.triangle};
}

std::string describe(const Ray& ray, std::size_t index) {
  std::ostringstream s;
  s.precision(9);
  s << "ray " << index << ": origin " << ray.origin.x << " " << ray.origin.y << " " << ray.origin.z
    << " direction " << ray.direction.x << " " << ray.direction.y << " " << ray.direction.z
    << " max_distance " << ray.max_distance;
  return s.str();
}

// A result that no cast gives, so that an output the batch forgot to write shows.
constexpr RayHit kStale{-123.0f, glm::vec3(-1.0f), glm::vec3(-1.0f), 0xdeadbeefu};

// Casts `rays` as one batch and one by one and checks every result is the same bits. Returns the
// number of hits.
int expect_batch_matches_single(const Bvh& bvh, std::span<const Ray> rays,
                                const RayCastOptions& options = {}) {
  std::vector<std::optional<RayHit>> batch(rays.size(), kStale);
  bvh.closest_hits(rays, batch, options);
  int hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const std::optional<RayHit> single = bvh.closest_hit(rays[i], options);
    EXPECT_EQ(batch[i].has_value(), single.has_value()) << describe(rays[i], i);
    if (single && batch[i]) {
      EXPECT_EQ(bits(*batch[i]), bits(*single)) << describe(rays[i], i);
      ++hits;
    }
    if (::testing::Test::HasFailure()) return hits;  // one ray's report is enough
  }
  return hits;
}

// Checks a single cast against the brute-force reference: hit or miss, the distance, and a triangle
// that is (to rounding) as close as the reference's.
void expect_single_matches_reference(const Bvh& bvh, const TriangleMesh& mesh, const Ray& ray,
                                     bool back_faces) {
  const auto hit = bvh.closest_hit(ray, {back_faces});
  const auto expected =
      reference_closest_hit(mesh, ray.origin, ray.direction, ray.max_distance, !back_faces);
  ASSERT_EQ(hit.has_value(), expected.has_value()) << describe(ray, 0);
  if (!hit) return;
  const double tolerance = 1e-5 * std::max(1.0, expected->distance);
  EXPECT_NEAR(hit->distance, expected->distance, tolerance) << describe(ray, 0);
}

// A ray from anywhere in [lo, hi], any way; one in three reaches a random distance, the others
// are unbounded.
Ray random_ray(TestRandom* random, const glm::vec3& lo, const glm::vec3& hi, int i) {
  Ray ray;
  ray.origin = random->in_box(lo, hi);
  ray.direction = random->unit_vector() * random->uniform(0.1f, 10.0f);
  if (i % 3 == 0) ray.max_distance = random->uniform(0.0f, 8.0f);
  return ray;
}

// One creature's foothold probes, as the legs cast them:
//
//        o  o o   o      origins 0.2 to 0.9 m above the ground, within 0.5 m of `center`
//        |  | |   |      close to -Y (tilted up to about 8 degrees), 1.5 m long
//   ~~~~~x~~x~x~~~x~~~   the ground
void add_probes(const Heightfield& field, const glm::vec2& center, int legs, TestRandom* random,
                std::vector<Ray>* out) {
  for (int leg = 0; leg < legs; ++leg) {
    const float x = center.x + random->uniform(-0.35f, 0.35f);
    const float z = center.y + random->uniform(-0.35f, 0.35f);
    Ray ray;
    ray.origin = glm::vec3(x, field.height_at(x, z) + random->uniform(0.2f, 0.9f), z);
    ray.direction = leg % 3 == 0 ? glm::vec3(0.0f, -1.0f, 0.0f)
                                 : glm::vec3(random->uniform(-0.15f, 0.15f), -1.0f,
                                             random->uniform(-0.15f, 0.15f));
    ray.max_distance = 1.5f;
    out->push_back(ray);
  }
}

// Probes of `creatures` creatures of 2 to 16 legs each, anywhere on the field.
std::vector<Ray> creature_probes(const Heightfield& field, int creatures, TestRandom* random) {
  std::vector<Ray> rays;
  const float half = 0.5f * field.size() - 1.0f;
  for (int c = 0; c < creatures; ++c) {
    const glm::vec2 center(random->uniform(-half, half), random->uniform(-half, half));
    add_probes(field, center, 2 + static_cast<int>(random->uniform(0.0f, 15.0f)), random, &rays);
  }
  return rays;
}

TerrainDesc hills_terrain() {
  TerrainDesc desc = TerrainDesc::hills(7);
  desc.noise.amplitude = 3.0f;
  return desc;  // 64 m, 128 x 128 cells: 32k triangles
}

TEST(BvhBatch, RandomRaysOverTerrainMatchSingleCasts) {
  TerrainDesc desc = TerrainDesc::mixed(5);
  desc.cells_per_side = 48;
  const TriangleMesh mesh = Heightfield(desc).to_mesh();
  const Bvh bvh = Bvh::build(mesh);
  const float half = 0.5f * desc.size;
  const glm::vec3 lo(-half, -2.0f, -half), hi(half, 4.0f, half);
  TestRandom random(17);
  std::vector<Ray> rays;
  for (int i = 0; i < 3000; ++i) rays.push_back(random_ray(&random, lo, hi, i));
  for (const bool back_faces : {true, false}) {
    const int hits = expect_batch_matches_single(bvh, rays, {back_faces});
    EXPECT_GT(hits, 600);
    EXPECT_LT(hits, 2900);
  }
  for (std::size_t i = 0; i < rays.size(); i += 15) {
    expect_single_matches_reference(bvh, mesh, rays[i], i % 2 == 0);
  }
}

TEST(BvhBatch, RandomSoupMatchesSingleCasts) {
  const TriangleMesh mesh = random_soup(42, 2000, 10.0f, 1.0f);
  const Bvh bvh = Bvh::build(mesh);
  TestRandom random(1234);
  std::vector<Ray> rays;
  for (int i = 0; i < 2000; ++i) {
    rays.push_back(random_ray(&random, glm::vec3(-14.0f), glm::vec3(14.0f), i));
  }
  // Tight bundles too: short rays from one spot, in a soup whose boxes overlap everywhere.
  for (int bundle = 0; bundle < 100; ++bundle) {
    const glm::vec3 spot = random.in_box(glm::vec3(-10.0f), glm::vec3(10.0f));
    for (int i = 0; i < 8; ++i) {
      rays.push_back(Ray{spot + random.in_box(glm::vec3(-0.3f), glm::vec3(0.3f)),
                         random.unit_vector(), random.uniform(0.5f, 2.0f)});
    }
  }
  for (const bool back_faces : {true, false}) {
    const int hits = expect_batch_matches_single(bvh, rays, {back_faces});
    EXPECT_GT(hits, 200);
    EXPECT_LT(hits, 2600);
  }
  for (std::size_t i = 0; i < rays.size(); i += 10) {
    expect_single_matches_reference(bvh, mesh, rays[i], i % 4 < 2);
  }
}

TEST(BvhBatch, CoherentDownRayGroupsMatchSingleCasts) {
  const Heightfield field(hills_terrain());
  const TriangleMesh mesh = field.to_mesh();
  const Bvh bvh = Bvh::build(mesh);
  TestRandom random(3);
  const std::vector<Ray> rays = creature_probes(field, 1500, &random);
  for (const bool back_faces : {true, false}) {
    const int hits = expect_batch_matches_single(bvh, rays, {back_faces});
    EXPECT_GT(hits, static_cast<int>(rays.size() * 95 / 100));  // the probes reach the ground
  }
  // The probes' expected hits: the height of the ground below the point hit.
  for (std::size_t i = 0; i < rays.size(); i += 97) {
    const auto hit = bvh.closest_hit(rays[i]);
    ASSERT_TRUE(hit) << describe(rays[i], i);
    EXPECT_NEAR(hit->point.y, field.height_at(hit->point.x, hit->point.z), 1e-4f);
  }
}

TEST(BvhBatch, GroupsThroughGridVerticesAndEdgesMatchSingleCasts) {
  // 1 m cells, so vertex and edge coordinates are exact: rays straight down through a vertex or an
  // edge hit two to six triangles at the same distance, and the triangle reported is the one the
  // traversal order picks. The batch must pick the same one. Each group also holds rays whose
  // reach ends exactly at the hit, one ulp short of it and ones starting on the surface.
  TerrainDesc desc = TerrainDesc::hills(3);
  desc.cells_per_side = 24;
  desc.size = 24.0f;
  const Heightfield field(desc);
  const Bvh bvh = Bvh::build(field.to_mesh());
  std::vector<Ray> rays;
  for (int iz = 0; iz < 24; iz += 2) {
    for (int ix = 0; ix < 24; ix += 2) {
      const glm::vec3 v = field.vertex_position(ix, iz);
      const glm::vec3 right = 0.5f * (v + field.vertex_position(ix + 1, iz));
      const glm::vec3 up = 0.5f * (v + field.vertex_position(ix, iz + 1));
      const glm::vec3 diagonal = 0.5f * (v + field.vertex_position(ix + 1, iz + 1));
      for (const glm::vec3& p : {v, right, up, diagonal}) {
        const Ray down{p + glm::vec3(0.0f, 1.0f, 0.0f), {0.0f, -1.0f, 0.0f}, 1.5f};
        rays.push_back(down);
        const auto hit = bvh.closest_hit(down);
        ASSERT_TRUE(hit);
        rays.push_back(Ray{down.origin, down.direction, hit->distance});
        rays.push_back(Ray{down.origin, down.direction, std::nextafter(hit->distance, 0.0f)});
        rays.push_back(Ray{hit->point, down.direction, 1.5f});
        rays.push_back(Ray{hit->point, down.direction, 0.0f});
      }
    }
  }
  const int hits = expect_batch_matches_single(bvh, rays);
  EXPECT_GT(hits, static_cast<int>(rays.size() / 2));
}

TEST(BvhBatch, TightPairsOverCoarseCellsMatchSingleCasts) {
  // 4 m cells and pairs of short probes 2 mm apart: a pair's box overlaps a single leaf, so the
  // path the pair shares goes all the way down to it.
  TerrainDesc desc = TerrainDesc::hills(12);
  desc.size = 128.0f;
  desc.cells_per_side = 32;
  const Heightfield field(desc);
  const Bvh bvh = Bvh::build(field.to_mesh());
  TestRandom random(13);
  std::vector<Ray> rays;
  for (int pair = 0; pair < 400; ++pair) {
    const float x = random.uniform(-60.0f, 60.0f), z = random.uniform(-60.0f, 60.0f);
    const float y = field.height_at(x, z) + 0.2f;
    rays.push_back(Ray{{x, y, z}, {0.0f, -1.0f, 0.0f}, 0.4f});
    rays.push_back(Ray{{x + 0.002f, y, z - 0.002f}, {0.01f, -1.0f, 0.0f}, 0.4f});
  }
  EXPECT_GT(expect_batch_matches_single(bvh, rays), 700);
}

TEST(BvhBatch, ProbesEndingExactlyAtTheGroundFarFromTheOriginMatch) {
  // The ground moved 6 km away, where a segment's end is rounded by a millimetre, and tilted
  // probes whose reach ends exactly where they hit (or an ulp either side): a run must still start
  // its rays above every node they can enter at the very end of their reach.
  const Heightfield field(hills_terrain());
  TriangleMesh mesh = field.to_mesh();
  const glm::vec3 offset(6000.0f, 300.0f, -6000.0f);
  for (glm::vec3& p : mesh.positions) p += offset;
  const Bvh bvh = Bvh::build(mesh);
  TestRandom random(14);
  std::vector<Ray> rays;
  for (Ray ray : creature_probes(field, 600, &random)) {
    ray.origin += offset;
    ray.direction = glm::vec3(random.uniform(-0.6f, 0.6f), -1.0f, random.uniform(-0.6f, 0.6f));
    ray.max_distance = 3.0f;
    const auto hit = bvh.closest_hit(ray);
    if (!hit) continue;
    const int which = static_cast<int>(rays.size() % 3);
    ray.max_distance = which == 0   ? hit->distance
                       : which == 1 ? std::nextafter(hit->distance, 0.0f)
                                    : std::nextafter(hit->distance, kInf);
    rays.push_back(ray);
  }
  ASSERT_GT(rays.size(), 3000u);
  EXPECT_GT(expect_batch_matches_single(bvh, rays), static_cast<int>(rays.size() / 2));
}

TEST(BvhBatch, DuplicateTrianglesPickTheSameTriangle) {
  // 500 copies of one triangle: every ray that hits ties 500 ways.
  TriangleMesh mesh;
  mesh.positions = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f}};
  for (int i = 0; i < 500; ++i) mesh.indices.insert(mesh.indices.end(), {0, 1, 2});
  const Bvh bvh = Bvh::build(mesh);
  TestRandom random(8);
  std::vector<Ray> rays;
  for (int i = 0; i < 64; ++i) {
    const float x = random.uniform(0.0f, 0.5f);
    rays.push_back(Ray{{x, 1.0f, random.uniform(x, 1.0f)}, {0.0f, -1.0f, 0.0f}, 1.5f});
  }
  EXPECT_EQ(expect_batch_matches_single(bvh, rays), 64);
}

TEST(BvhBatch, DisabledRaysMixedIntoGroupsGiveNoHit) {
  const Heightfield field(hills_terrain());
  const Bvh bvh = Bvh::build(field.to_mesh());
  TestRandom random(21);
  std::vector<Ray> rays = creature_probes(field, 200, &random);
  const std::array<Ray, 9> disabled = {
      Ray{{0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, kNaN},
      Ray{{0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, -1.0f},
      Ray{{0.0f, 5.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 1.5f},
      Ray{{0.0f, 5.0f, 0.0f}, {0.0f, -1e-21f, 0.0f}, 1.5f},
      Ray{{0.0f, 5.0f, 0.0f}, {0.0f, -kInf, 0.0f}, 1.5f},
      Ray{{0.0f, 5.0f, 0.0f}, {kNaN, -1.0f, 0.0f}, 1.5f},
      Ray{{kNaN, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 1.5f},
      Ray{{0.0f, kInf, 0.0f}, {0.0f, -1.0f, 0.0f}, 1.5f},
      Ray{{0.0f, -kInf, 0.0f}, {0.0f, 1.0f, 0.0f}, kInf},
  };
  // Replace every fifth ray, inside the groups, by a disabled one placed among its neighbours.
  std::vector<bool> is_disabled(rays.size(), false);
  for (std::size_t i = 2; i < rays.size(); i += 5) {
    Ray ray = disabled[(i / 5) % disabled.size()];
    const bool finite_origin = std::isfinite(ray.origin.x) && std::isfinite(ray.origin.y);
    if (finite_origin) ray.origin = rays[i].origin;  // the disabled ray's origin is its flaw
    rays[i] = ray;
    is_disabled[i] = true;
  }
  expect_batch_matches_single(bvh, rays);
  std::vector<std::optional<RayHit>> batch(rays.size(), kStale);
  bvh.closest_hits(rays, batch);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (is_disabled[i]) {
      EXPECT_FALSE(batch[i].has_value()) << describe(rays[i], i);
    }
  }
}

TEST(BvhBatch, EveryBatchSizeMatches) {
  const Heightfield field(hills_terrain());
  const Bvh bvh = Bvh::build(field.to_mesh());
  TestRandom random(4);
  const std::vector<Ray> probes = creature_probes(field, 150, &random);
  std::vector<Ray> mixed;
  const float half = 0.5f * field.size();
  for (int i = 0; i < 1100; ++i) {
    mixed.push_back(i % 2 == 0 ? probes[i]
                               : random_ray(&random, glm::vec3(-half, -4.0f, -half),
                                            glm::vec3(half, 4.0f, half), i));
  }
  ASSERT_GE(probes.size(), 1100u);
  for (const std::size_t size : {0, 1, 3, 4, 5, 7, 8, 9, 1000}) {
    for (const std::size_t offset : {0, 3}) {  // and not from the start of the array
      SCOPED_TRACE(::testing::Message() << "size " << size << " offset " << offset);
      expect_batch_matches_single(bvh, std::span(probes).subspan(offset, size));
      expect_batch_matches_single(bvh, std::span(mixed).subspan(offset, size));
    }
  }
}

TEST(BvhBatch, BackFacesCanBeIgnored) {
  // Rays from below the ground going up see only back faces.
  const Heightfield field(hills_terrain());
  const Bvh bvh = Bvh::build(field.to_mesh());
  TestRandom random(5);
  std::vector<Ray> rays = creature_probes(field, 200, &random);
  for (Ray& ray : rays) {
    ray.origin.y -= 2.0f;
    ray.direction = -ray.direction;
    ray.max_distance = 3.0f;
  }
  EXPECT_GT(expect_batch_matches_single(bvh, rays, {true}), static_cast<int>(rays.size() * 9 / 10));
  EXPECT_EQ(expect_batch_matches_single(bvh, rays, {false}), 0);
}

TEST(BvhBatch, IncoherentStretchesThenCoherentGroupsMatch) {
  // Long stretches of scattered rays between stretches of probes, in both orders.
  const Heightfield field(hills_terrain());
  const Bvh bvh = Bvh::build(field.to_mesh());
  TestRandom random(6);
  const float half = 0.5f * field.size();
  std::vector<Ray> rays;
  for (int stretch = 0; stretch < 6; ++stretch) {
    if (stretch % 2 == 0) {
      for (int i = 0; i < 300 + 100 * stretch; ++i) {
        Ray ray =
            random_ray(&random, glm::vec3(-half, -4.0f, -half), glm::vec3(half, 4.0f, half), i);
        ray.max_distance = stretch == 2 ? kInf : random.uniform(0.5f, 3.0f);
        rays.push_back(ray);
      }
    } else {
      const std::vector<Ray> probes = creature_probes(field, 40 * stretch, &random);
      rays.insert(rays.end(), probes.begin(), probes.end());
    }
  }
  expect_batch_matches_single(bvh, rays);
}

TEST(BvhBatch, FarAndLongRaysMatch) {
  const Heightfield field(hills_terrain());
  const Bvh bvh = Bvh::build(field.to_mesh());
  TestRandom random(9);
  std::vector<Ray> rays;
  for (int i = 0; i < 200; ++i) {
    const float x = random.uniform(-30.0f, 30.0f), z = random.uniform(-30.0f, 30.0f);
    const float reach =
        std::array<float, 5>{1e3f, 1e30f, std::numeric_limits<float>::max(), kInf, 1e-3f}[i % 5];
    rays.push_back(Ray{{x, 5.0f, z}, {0.0f, -1.0f, 0.0f}, reach});                   // from above
    rays.push_back(Ray{{x, 1e5f, z}, {0.0f, -1.0f, 0.0f}, reach});                   // from far
    rays.push_back(Ray{{x * 1e4f, 2.0f, z * 1e4f}, {-x, -0.01f, -z}, reach});        // from afar
    rays.push_back(Ray{{x, field.height_at(x, z), z}, {0.0f, -1.0f, 0.0f}, reach});  // on it
  }
  expect_batch_matches_single(bvh, rays);
}

TEST(BvhBatch, EmptyTreesGiveNoHits) {
  const std::vector<Ray> rays(5, Ray{{0.0f, 1.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 2.0f});
  for (const Bvh& bvh : {Bvh{}, Bvh::build(TriangleMesh{})}) {
    std::vector<std::optional<RayHit>> out(rays.size(), kStale);
    bvh.closest_hits(rays, out);
    for (const auto& hit : out) EXPECT_FALSE(hit.has_value());
  }
}

TEST(BvhBatch, SizeMismatchThrows) {
  const Bvh bvh = Bvh::build(random_soup(1, 10, 1.0f, 0.5f));
  const std::vector<Ray> rays(4);
  std::vector<std::optional<RayHit>> three(3), five(5);
  EXPECT_THROW(bvh.closest_hits(rays, three), physics::Error);
  EXPECT_THROW(bvh.closest_hits(rays, five), physics::Error);
  EXPECT_THROW(Bvh{}.closest_hits({}, five), physics::Error);
  EXPECT_NO_THROW(bvh.closest_hits({}, {}));
}

TEST(BvhBatch, ConcurrentBatchesOnOneTreeAgree) {
  const Heightfield field(hills_terrain());
  const Bvh bvh = Bvh::build(field.to_mesh());
  TestRandom random(10);
  const std::vector<Ray> rays = creature_probes(field, 300, &random);
  std::vector<std::optional<RayHit>> a(rays.size()), b(rays.size()), expected(rays.size());
  bvh.closest_hits(rays, expected);
  std::thread other([&] { bvh.closest_hits(rays, b); });
  bvh.closest_hits(rays, a);
  other.join();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(a[i].has_value(), expected[i].has_value());
    ASSERT_EQ(b[i].has_value(), expected[i].has_value());
    if (expected[i]) {
      EXPECT_EQ(bits(*a[i]), bits(*expected[i]));
      EXPECT_EQ(bits(*b[i]), bits(*expected[i]));
    }
  }
}

TEST(BvhBatch, MeshColliderForwardsTheBatch) {
  const Heightfield field(hills_terrain());
  const MeshCollider collider(field.to_mesh());
  TestRandom random(11);
  const std::vector<Ray> rays = creature_probes(field, 50, &random);
  std::vector<std::optional<RayHit>> from_collider(rays.size()), from_bvh(rays.size());
  collider.closest_hits(rays, from_collider);
  collider.bvh().closest_hits(rays, from_bvh);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(from_collider[i].has_value(), from_bvh[i].has_value());
    if (from_bvh[i]) {
      EXPECT_EQ(bits(*from_collider[i]), bits(*from_bvh[i]));
    }
  }
  std::vector<std::optional<RayHit>> wrong(rays.size() + 1);
  EXPECT_THROW(collider.closest_hits(rays, wrong), physics::Error);
}

}  // namespace
}  // namespace skitter::physics
