// Ray casts and BVH builds of skitter::physics against Embree 3, in the same process.
//
// Each iteration runs the same batch through both, timing each side, and reports:
//   ours_Mrays_per_s, embree_Mrays_per_s, ours_per_embree (throughput ratio: target >= 0.5),
//   mismatches (rays where hit/miss or the distance disagree: should be ~0).
// The build benchmark reports ours_ms, embree_ms, ours_per_embree (time ratio: target <= 2).
// Embree runs on a device created with "threads=1", so its build is single-threaded like ours;
// rtcIntersect1 is single-threaded anyway.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <glm/geometric.hpp>

#include "skitter/physics/bvh.hpp"
#include "skitter/physics/terrain.hpp"

namespace {

using skitter::physics::Bvh;
using skitter::physics::Heightfield;
using skitter::physics::Ray;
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
  std::unique_ptr<EmbreeInput> embree_input;
  RTCScene embree_scene = nullptr;
  std::vector<Ray> downward_rays;
  std::vector<Ray> random_rays;
};

// Hilly terrain, 256 m square; 362 cells a side is 262k triangles, 724 is 1.05M.
const Terrain& terrain(int cells_per_side) {
  static std::map<int, std::unique_ptr<Terrain>> cache;
  auto& slot = cache[cells_per_side];
  if (slot) return *slot;
  slot = std::make_unique<Terrain>();
  Terrain& t = *slot;
  TerrainDesc desc = TerrainDesc::hills(1);
  desc.size = 256.0f;
  desc.cells_per_side = cells_per_side;
  desc.noise.amplitude = 6.0f;
  desc.noise.wavelength = 40.0f;
  desc.noise.octaves = 6;
  const Heightfield field(desc);
  t.mesh = field.to_mesh();
  t.bvh = Bvh::build(t.mesh);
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

BENCHMARK_CAPTURE(BM_RayCast, terrain256k_down, 362, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCast, terrain256k_random, 362, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCast, terrain1M_down, 724, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RayCast, terrain1M_random, 724, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BvhBuild, terrain256k, 362)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BvhBuild, terrain1M, 724)->Unit(benchmark::kMillisecond);

}  // namespace
