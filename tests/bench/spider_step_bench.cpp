// The cost of one fixed step (all four locomotion systems) for crowds of 1, 64, 1,024 and 10,000
// eight-legged spiders walking over hills, on 1 and 2 threads, through the schedule the game and
// `skitter-sim crowd` use.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "skitter/anim/locomotion_systems.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/terrain.hpp"

namespace {

using namespace skitter;

// The 64 m hills of the earlier single-spider benchmark, and hills big enough for 10,000 spiders
// at 2.5 m spacing (256 m, the same 0.5 m cells); each as a heightfield collider (rays answered
// by its grid, as the game and skitter-sim build it) or as a plain mesh (every ray descends the
// BVH, as before the grid).
const physics::MeshCollider& HillsGround(float size, bool grid) {
  const auto make = [](float side, bool with_grid) {
    physics::TerrainDesc desc = physics::TerrainDesc::hills(1);
    desc.size = side;
    desc.cells_per_side = static_cast<int>(side / 0.5f);
    const physics::Heightfield field(desc);
    return with_grid ? std::make_unique<physics::MeshCollider>(field)
                     : std::make_unique<physics::MeshCollider>(field.to_mesh());
  };
  static const auto small_grid = make(64.0f, true);
  static const auto small_mesh = make(64.0f, false);
  static const auto large_grid = make(256.0f, true);
  static const auto large_mesh = make(256.0f, false);
  if (size <= 64.0f) return grid ? *small_grid : *small_mesh;
  return grid ? *large_grid : *large_mesh;
}

void BM_CrowdFixedStep(benchmark::State& state) {
  const int spiders = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const bool grid = state.range(2) != 0;
  // Up to 1,024 spiders on a 48 m grid on the 64 m hills (as the earlier benchmark); 10,000 at
  // 2.5 m spacing on the 256 m hills.
  const bool small = spiders <= 1024;
  const physics::MeshCollider& ground = HillsGround(small ? 64.0f : 256.0f, grid);
  const anim::CreatureHandle spider = anim::make_creature(anim::default_spider_config(8));
  core::Registry registry;
  core::WorkerPool pool(threads);
  anim::LocomotionContext context{&ground, &pool, {}};
  core::SystemSchedule schedule;
  anim::add_locomotion_systems(schedule, context);
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(spiders))));
  const float spacing = small ? 48.0f / static_cast<float>(side) : 2.5f;
  for (int i = 0; i < spiders; ++i) {
    // A grid on the terrain; each spider walks its own small circle, so a long run never leaves
    // the ground.
    const float x = spacing * (static_cast<float>(i % side) - 0.5f * static_cast<float>(side));
    const float z = spacing * (static_cast<float>(i / side) - 0.5f * static_cast<float>(side));
    const core::Entity e =
        anim::spawn_creature(registry, spider, ground, glm::vec3(x, 0, z), 0.1f * i);
    registry.get<anim::CreatureControl>(e).input =
        anim::SpiderInput{1.0f, 0.0f, 0.3f + 0.05f * static_cast<float>(i % 5), false};
  }
  for (int i = 0; i < 50; ++i) schedule.run(registry, 0.02);  // warm up into a steady gait
  for (auto _ : state) {
    schedule.run(registry, 0.02);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * spiders);
  // Seconds per spider step (printed with an SI prefix, e.g. "2.1u" for 2.1 microseconds).
  state.counters["time_per_spider"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * spiders,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CrowdFixedStep)
    ->ArgsProduct({{1, 64, 1024, 10000}, {1, 2}, {1, 0}})
    ->ArgNames({"spiders", "threads", "grid"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
