// The cost of one fixed step (all four spider systems) for 1, 64 and 1024 eight-legged spiders
// walking over hills, through the ECS schedule the game uses.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "skitter/anim/spider_systems.hpp"
#include "skitter/physics/terrain.hpp"

namespace {

using namespace skitter;

const physics::MeshCollider& HillsGround() {
  static const auto ground = std::make_unique<physics::MeshCollider>(
      physics::Heightfield(physics::TerrainDesc::hills(1)).to_mesh());
  return *ground;
}

void BM_SpiderFixedStep(benchmark::State& state) {
  const int spiders = static_cast<int>(state.range(0));
  const physics::MeshCollider& ground = HillsGround();
  const anim::SpiderConfig config = anim::default_spider_config(8);
  core::Registry registry;
  core::SystemSchedule schedule;
  anim::add_spider_systems(schedule);
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(spiders))));
  for (int i = 0; i < spiders; ++i) {
    // A grid inside the 64 m terrain; each spider walks its own small circle, so a long run never
    // leaves the ground.
    const float x = -24.0f + 48.0f * static_cast<float>(i % side) / static_cast<float>(side);
    const float z = -24.0f + 48.0f * static_cast<float>(i / side) / static_cast<float>(side);
    const core::Entity e =
        anim::spawn_spider(registry, config, ground, glm::vec3(x, 0, z), 0.1f * i);
    registry.get<anim::Spider>(e).set_input(
        anim::SpiderInput{1.0f, 0.0f, 0.3f + 0.05f * static_cast<float>(i % 5), false});
  }
  for (int i = 0; i < 50; ++i) schedule.run(registry, 0.02);  // warm up into a steady gait
  for (auto _ : state) {
    schedule.run(registry, 0.02);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * spiders);
  // Seconds per spider step (printed with an SI prefix, e.g. "4.1u" for 4.1 microseconds).
  state.counters["time_per_spider"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * spiders,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SpiderFixedStep)->Arg(1)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);

}  // namespace
