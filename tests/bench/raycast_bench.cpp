// Ray casts and BVH builds of skitter::physics against Embree 3, in the same process.
//
// Each iteration runs the same batch through both, timing each side, and reports:
//   ours_Mrays_per_s, embree_Mrays_per_s, ours_per_embree (throughput ratio: target >= 0.5),
//   mismatches (rays where hit/miss or the distance disagree: should be ~0).
// The build benchmark reports ours_ms, embree_ms, ours_per_embree (time ratio: target <= 2).
// The batch benchmark casts the same rays one by one with Bvh::closest_hit and as one batch with
// Bvh::closest_hits, and reports single_Mrays_per_s, batch_Mrays_per_s, batch_per_single and
// mismatches (rays whose two results differ in any bit: must be 0).
// The grid benchmark casts them through a MeshCollider built from the Heightfield (its grid answers
// short rays) against Bvh::closest_hits, and reports bvh_batch_Mrays_per_s, grid_Mrays_per_s,
// grid_per_batch and mismatches (distance or point bits differ: must be 0; which of two triangles
// sharing the hit edge is named may differ, counted as edge_ties).
// The closest-point benchmark asks Bvh::closest_point for the nearest ground within a radius from
// 1000 points 0.1 to 0.6 m above the terrain (a creature's body), and reports ns_per_query,
// found_fraction and mismatches (against a scan of every triangle with closest_point_on_triangle
// on the first 50 points: must be 0).
// Embree runs on a device created with "threads=1", so its build is single-threaded like ours;
// rtcIntersect1 is single-threaded anyway.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <glm/geometric.hpp>

#include "skitter/physics/bvh.hpp"
#include "skitter/physics/closest_point.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/terrain.hpp"

namespace {

using skitter::physics::Bvh;
using skitter::physics::ClosestPoint;
using skitter::physics::Heightfield;
using skitter::physics::MeshCollider;
using skitter::physics::Ray;
using skitter::physics::RayHit;
using skitter::physics::TerrainDesc;
using skitter::physics::TriangleMesh;
using Clock = std::chrono::steady_clock;

constexpr int kRaysPerBatch = 1 << 16;

// SplitMix64: the same rays on every run.
struct Random {
  std::uint64_t state;
  float uniform(float lo, float hi) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<float>(static_cast<double>(z >> 11) * 0x1.0p-53);
  }
};

RTCDevice embree_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice("threads=1");
    if (!d) throw std::runtime_error("rtcNewDevice failed");
    return d;
  }();
  return device;
}

// Embree reads vertex buffers 16 bytes at a time: one float of padding after the last vertex.
struct EmbreeInput {
  std::vector<float> vertices;
  const TriangleMesh* mesh;
  explicit EmbreeInput(const TriangleMesh& m) : mesh(&m) {
    vertices.reserve(m.positions.size() * 3 + 1);
    for (const glm::vec3& p : m.positions) vertices.insert(vertices.end(), {p.x, p.y, p.z});
    vertices.push_back(0.0f);
  }
  RTCScene build() const {
    RTCScene scene = rtcNewScene(embree_device());
    RTCGeometry geometry = rtcNewGeometry(embree_device(), RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               vertices.data(), 0, 3 * sizeof(float), mesh->positions.size());
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               mesh->indices.data(), 0, 3 * sizeof(std::uint32_t),
                               mesh->triangle_count());
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene);
    return scene;
  }
};

struct Terrain {
  TriangleMesh mesh;
  Bvh bvh;
  std::unique_ptr<MeshCollider> grid;  ///< the same field, its rays answered by its grid
  std::unique_ptr<EmbreeInput> embree_input;
  RTCScene embree_scene = nullptr;
  std::vector<Ray> downward_rays;
  std::vector<Ray> random_rays;
  // Foothold probes: per creature (in random order over the terrain), legs_per_creature (8, or 2
  // to 16) short rays close to -Y from above the ground within 1 m of each other.
  std::vector<Ray> creature8_rays;
  std::vector<Ray> creature2to16_rays;
  // random_rays cut to 1.5 m: short but incoherent.
  std::vector<Ray> random_short_rays;
};

// Each creature: a centre anywhere on the terrain, its feet within 0.5 m of it; each probe starts
// 0.2 to 0.9 m above the ground below the foot and reaches 1.5 m, tilted up to about 8 degrees.
void add_creature_rays(const Heightfield& field, int min_legs, int max_legs, Random* random,
                       std::vector<Ray>* out) {
  const float half = 0.5f * field.size() - 1.0f;
  while (out->size() < static_cast<std::size_t>(kRaysPerBatch)) {
    const float cx = random->uniform(-half, half);
    const float cz = random->uniform(-half, half);
    const int legs = min_legs + static_cast<int>(random->uniform(0.0f, 1.0f) *
                                                 static_cast<float>(max_legs - min_legs + 1));
    for (int leg = 0; leg < std::min(legs, max_legs); ++leg) {
      const float x = cx + random->uniform(-0.35f, 0.35f);
      const float z = cz + random->uniform(-0.35f, 0.35f);
      const glm::vec3 origin(x, field.height_at(x, z) + random->uniform(0.2f, 0.9f), z);
      const glm::vec3 dir(random->uniform(-0.15f, 0.15f), -1.0f, random->uniform(-0.15f, 0.15f));
      out->push_back(Ray{origin, dir, 1.5f});
    }
  }
  out->resize(kRaysPerBatch);
}

// Hilly terrain, 256 m square; 362 cells a side is 262k triangles, 724 is 1.05M.
TerrainDesc hills_256m(int cells_per_side) {
  TerrainDesc desc = TerrainDesc::hills(1);
  desc.size = 256.0f;
  desc.cells_per_side = cells_per_side;
  desc.noise.amplitude = 6.0f;
  desc.noise.wavelength = 40.0f;
  desc.noise.octaves = 6;
  return desc;
}

const Terrain& terrain(int cells_per_side) {
  static std::map<int, std::unique_ptr<Terrain>> cache;
  auto& slot = cache[cells_per_side];
  if (slot) return *slot;
  slot = std::make_unique<Terrain>();
  Terrain& t = *slot;
  const TerrainDesc desc = hills_256m(cells_per_side);
  const Heightfield field(desc);
  t.mesh = field.to_mesh();
  t.bvh = Bvh::build(t.mesh);
  t.grid = std::make_unique<MeshCollider>(field);
  t.embree_input = std::make_unique<EmbreeInput>(t.mesh);
  t.embree_scene = t.embree_input->build();
  Random random{12345};
  const float half = 0.5f * desc.size;
  for (int i = 0; i < kRaysPerBatch; ++i) {
    t.downward_rays.push_back(
        Ray{{random.uniform(-half, half), field.max_height() + 1.0f, random.uniform(-half, half)},
            {0.0f, -1.0f, 0.0f}});
    const glm::vec3 origin(random.uniform(-half, half),
                           random.uniform(field.min_height(), field.max_height() + 2.0f),
                           random.uniform(-half, half));
    glm::vec3 dir;
    do {
      dir = glm::vec3(random.uniform(-1.0f, 1.0f), random.uniform(-1.0f, 1.0f),
                      random.uniform(-1.0f, 1.0f));
    } while (glm::length(dir) < 0.1f || glm::length(dir) > 1.0f);
    t.random_rays.push_back(Ray{origin, glm::normalize(dir)});
  }
  add_creature_rays(field, 8, 8, &random, &t.creature8_rays);
  add_creature_rays(field, 2, 16, &random, &t.creature2to16_rays);
  for (Ray ray : t.random_rays) {
    ray.max_distance = 1.5f;
    t.random_short_rays.push_back(ray);
  }
  return t;
}

float embree_cast(RTCScene scene, const Ray& ray) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = ray.origin.x;
  rh.ray.org_y = ray.origin.y;
  rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.direction.x;
  rh.ray.dir_y = ray.direction.y;
  rh.ray.dir_z = ray.direction.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = ray.max_distance;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xffffffffu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1.0f : rh.ray.tfar;
}

void BM_RayCast(benchmark::State& state, int cells_per_side, bool downward) {
  const Terrain& t = terrain(cells_per_side);
  const std::vector<Ray>& rays = downward ? t.downward_rays : t.random_rays;
  std::vector<float> ours(rays.size()), theirs(rays.size());
  double ours_s = 0.0, embree_s = 0.0, batches = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const auto hit = t.bvh.closest_hit(rays[i]);
      ours[i] = hit ? hit->distance : -1.0f;
    }
    const auto t1 = Clock::now();
    for (std::size_t i = 0; i < rays.size(); ++i) theirs[i] = embree_cast(t.embree_scene, rays[i]);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(ours.data());
    benchmark::DoNotOptimize(theirs.data());
    ours_s += std::chrono::duration<double>(t1 - t0).count();
    embree_s += std::chrono::duration<double>(t2 - t1).count();
    batches += 1.0;
  }
  int mismatches = 0, hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    hits += ours[i] >= 0.0f;
    if ((ours[i] >= 0.0f) != (theirs[i] >= 0.0f) ||
        std::fabs(ours[i] - theirs[i]) > 1e-4f * std::max(1.0f, theirs[i])) {
      ++mismatches;
    }
  }
  const double ray_count = batches * static_cast<double>(rays.size());
  state.counters["triangles"] = static_cast<double>(t.mesh.triangle_count());
  state.counters["ours_Mrays_per_s"] = ray_count / ours_s * 1e-6;
  state.counters["embree_Mrays_per_s"] = ray_count / embree_s * 1e-6;
  state.counters["ours_per_embree"] = embree_s / ours_s;
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(rays.size());
  state.counters["mismatches"] = mismatches;
}

bool same_bits(const std::optional<RayHit>& a, const std::optional<RayHit>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  const float fa[7] = {a->distance, a->point.x,  a->point.y, a->point.z,
                       a->normal.x, a->normal.y, a->normal.z};
  const float fb[7] = {b->distance, b->point.x,  b->point.y, b->point.z,
                       b->normal.x, b->normal.y, b->normal.z};
  return std::memcmp(fa, fb, sizeof(fa)) == 0 && a->triangle == b->triangle;
}

enum class RaySet { kCreatures8, kCreatures2to16, kRandom, kRandomShort };

void BM_RayCastBatch(benchmark::State& state, int cells_per_side, RaySet set) {
  const Terrain& t = terrain(cells_per_side);
  const std::vector<Ray>& rays = set == RaySet::kCreatures8       ? t.creature8_rays
                                 : set == RaySet::kCreatures2to16 ? t.creature2to16_rays
                                 : set == RaySet::kRandomShort    ? t.random_short_rays
                                                                  : t.random_rays;
  std::vector<std::optional<RayHit>> single(rays.size()), batch(rays.size());
  double single_s = 0.0, batch_s = 0.0, batches = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < rays.size(); ++i) single[i] = t.bvh.closest_hit(rays[i]);
    const auto t1 = Clock::now();
    t.bvh.closest_hits(rays, batch);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(single.data());
    benchmark::DoNotOptimize(batch.data());
    single_s += std::chrono::duration<double>(t1 - t0).count();
    batch_s += std::chrono::duration<double>(t2 - t1).count();
    batches += 1.0;
  }
  int mismatches = 0, hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    hits += single[i].has_value();
    mismatches += !same_bits(single[i], batch[i]);
  }
  const double ray_count = batches * static_cast<double>(rays.size());
  state.counters["single_Mrays_per_s"] = ray_count / single_s * 1e-6;
  state.counters["batch_Mrays_per_s"] = ray_count / batch_s * 1e-6;
  state.counters["batch_per_single"] = single_s / batch_s;
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(rays.size());
  state.counters["mismatches"] = mismatches;
}

void BM_RayCastGrid(benchmark::State& state, int cells_per_side, RaySet set) {
  const Terrain& t = terrain(cells_per_side);
  const std::vector<Ray>& rays = set == RaySet::kCreatures8       ? t.creature8_rays
                                 : set == RaySet::kCreatures2to16 ? t.creature2to16_rays
                                 : set == RaySet::kRandomShort    ? t.random_short_rays
                                                                  : t.random_rays;
  std::vector<std::optional<RayHit>> bvh(rays.size()), grid(rays.size());
  double bvh_s = 0.0, grid_s = 0.0, batches = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    t.bvh.closest_hits(rays, bvh);
    const auto t1 = Clock::now();
    t.grid->closest_hits(rays, grid);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(bvh.data());
    benchmark::DoNotOptimize(grid.data());
    bvh_s += std::chrono::duration<double>(t1 - t0).count();
    grid_s += std::chrono::duration<double>(t2 - t1).count();
    batches += 1.0;
  }
  int mismatches = 0, ties = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (same_bits(bvh[i], grid[i])) continue;
    const bool same_place =
        bvh[i].has_value() == grid[i].has_value() &&
        (!bvh[i] || (bvh[i]->distance == grid[i]->distance && bvh[i]->point == grid[i]->point));
    (same_place ? ties : mismatches) += 1;
  }
  const double ray_count = batches * static_cast<double>(rays.size());
  state.counters["bvh_batch_Mrays_per_s"] = ray_count / bvh_s * 1e-6;
  state.counters["grid_Mrays_per_s"] = ray_count / grid_s * 1e-6;
  state.counters["grid_per_batch"] = bvh_s / grid_s;
  state.counters["mismatches"] = mismatches;
  state.counters["edge_ties"] = ties;
}

void BM_BvhBuild(benchmark::State& state, int cells_per_side) {
  const Terrain& t = terrain(cells_per_side);
  double ours_s = 0.0, embree_s = 0.0, builds = 0.0;
  std::size_t nodes = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    Bvh bvh = Bvh::build(t.mesh);
    const auto t1 = Clock::now();
    RTCScene scene = t.embree_input->build();
    const auto t2 = Clock::now();
    nodes = bvh.node_count();
    benchmark::DoNotOptimize(bvh);
    rtcReleaseScene(scene);
    ours_s += std::chrono::duration<double>(t1 - t0).count();
    embree_s += std::chrono::duration<double>(t2 - t1).count();
    builds += 1.0;
  }
  state.counters["triangles"] = static_cast<double>(t.mesh.triangle_count());
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["ours_ms"] = ours_s / builds * 1e3;
  state.counters["embree_ms"] = embree_s / builds * 1e3;
  state.counters["ours_per_embree"] = ours_s / embree_s;
}

// A terrain and 1000 points above it, for the closest-point queries.
struct ClosestPointWorld {
  TriangleMesh mesh;
  Bvh bvh;
  std::vector<glm::vec3> points;
};

const ClosestPointWorld& closest_point_world(const char* name, const TerrainDesc& desc) {
  static std::map<std::string, std::unique_ptr<ClosestPointWorld>> cache;
  auto& slot = cache[name];
  if (slot) return *slot;
  slot = std::make_unique<ClosestPointWorld>();
  const Heightfield field(desc);
  slot->mesh = field.to_mesh();
  slot->bvh = Bvh::build(slot->mesh);
  Random random{777};
  const float half = 0.5f * desc.size - 0.5f;
  for (int i = 0; i < 1000; ++i) {
    const float x = random.uniform(-half, half);
    const float z = random.uniform(-half, half);
    slot->points.emplace_back(x, field.height_at(x, z) + random.uniform(0.1f, 0.6f), z);
  }
  return *slot;
}

// The game's world terrain (game/skitter/world_geometry.cpp, without its four boxes): the mixed
// course, 64 m in 0.25 m cells, 131k triangles.
TerrainDesc game_world() {
  TerrainDesc desc = TerrainDesc::mixed(1);
  desc.cells_per_side = 256;
  return desc;
}

void BM_ClosestPoint(benchmark::State& state, const char* world, const TerrainDesc& desc,
                     float radius) {
  const ClosestPointWorld& w = closest_point_world(world, desc);
  std::vector<std::optional<ClosestPoint>> out(w.points.size());
  double seconds = 0.0, batches = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < w.points.size(); ++i) {
      out[i] = w.bvh.closest_point(w.points[i], radius);
    }
    benchmark::DoNotOptimize(out.data());
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    batches += 1.0;
  }
  int found = 0, mismatches = 0;
  for (const auto& c : out) found += c.has_value();
  for (std::size_t i = 0; i < 50; ++i) {
    const glm::vec3& p = w.points[i];
    float best_d2 = std::numeric_limits<float>::infinity();
    std::uint32_t best = 0;
    for (std::uint32_t t = 0; t < w.mesh.triangle_count(); ++t) {
      const glm::vec3 q = skitter::physics::closest_point_on_triangle(
          p, w.mesh.positions[w.mesh.indices[3 * t]], w.mesh.positions[w.mesh.indices[3 * t + 1]],
          w.mesh.positions[w.mesh.indices[3 * t + 2]]);
      const glm::vec3 d = p - q;
      const float d2 = (d.x * d.x + d.y * d.y) + d.z * d.z;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = t;
      }
    }
    const bool in_reach = std::sqrt(best_d2) <= radius;
    if (out[i].has_value() != in_reach ||
        (in_reach && (out[i]->triangle != best || out[i]->distance != std::sqrt(best_d2)))) {
      ++mismatches;
    }
  }
  state.counters["triangles"] = static_cast<double>(w.mesh.triangle_count());
  state.counters["ns_per_query"] = seconds / (batches * static_cast<double>(out.size())) * 1e9;
  state.counters["found_fraction"] = static_cast<double>(found) / static_cast<double>(out.size());
  state.counters["mismatches"] = mismatches;
}

BENCHMARK_CAPTURE(BM_RayCast, terrain256k_down, 362, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCast, terrain256k_random, 362, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCast, terrain1M_down, 724, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCast, terrain1M_random, 724, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCastBatch, terrain256k_creatures8, 362, RaySet::kCreatures8)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCastBatch, terrain256k_creatures2to16, 362, RaySet::kCreatures2to16)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCastBatch, terrain256k_random, 362, RaySet::kRandom)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCastBatch, terrain256k_random_short, 362, RaySet::kRandomShort)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCastGrid, terrain256k_creatures8, 362, RaySet::kCreatures8)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCastGrid, terrain256k_creatures2to16, 362, RaySet::kCreatures2to16)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCastGrid, terrain256k_random_short, 362, RaySet::kRandomShort)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCastGrid, terrain256k_random, 362, RaySet::kRandom)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosestPoint, game_world_r0_5, "game", game_world(), 0.5f)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ClosestPoint, terrain256k_r0_5, "hills", hills_256m(362), 0.5f)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ClosestPoint, terrain256k_unlimited, "hills", hills_256m(362),
                  std::numeric_limits<float>::infinity())
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BvhBuild, terrain256k, 362)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BvhBuild, terrain1M, 724)->Unit(benchmark::kMillisecond);

}  // namespace
