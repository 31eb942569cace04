// skitter-sim crowd: many creatures on one terrain, stepped by the locomotion systems on a worker
// pool, timed per fixed step.
//
// Layout: a square grid of ceil(sqrt(N)) columns, centred on the terrain, with a spacing of 2.5
// times the creature's span (twice its farthest home point from the body centre). On hills the
// terrain grows past its 64 m preset (0.5 m cells, at most 4096 per side) so the grid fits; the
// world terrain is the game's fixed 64 m ground, so there the spacing shrinks to fit and large
// crowds overlap (creatures do not collide with each other). Each spawn point is jittered by up to
// a quarter of the spacing, and each creature gets a heading, a base turn rate and a wobble from
// the seed: it walks a wobbling circle of a few metres around its spawn point.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "commands.hpp"
#include "creature_args.hpp"
#include "json_number.hpp"
#include "skitter/anim/locomotion_systems.hpp"
#include "skitter/cli/args.hpp"
#include "skitter/cli/limits.hpp"
#include "skitter/core/quote.hpp"
#include "skitter/core/split_mix64.hpp"
#include "skitter/core/state_hash.hpp"
#include "skitter/core/system_schedule.hpp"
#include "skitter/core/worker_pool.hpp"
#include "skitter/physics/terrain.hpp"
#include "world_geometry.hpp"

namespace skitter::sim {

namespace {

constexpr float kTwoPi = 6.28318530717958647692f;

struct Wander {
  float base_turn = 0.0f;  // input units in [-1, 1]
  float wobble = 0.0f;
  float wobble_hz = 0.0f;
  float phase = 0.0f;
};

float creature_span(const anim::SpiderConfig& config) {
  float r = config.body_radius;
  for (int i = 0; i < config.leg_count; ++i) {
    const glm::vec3 h = config.legs[static_cast<std::size_t>(i)].home_local;
    r = std::max(r, std::sqrt(h.x * h.x + h.z * h.z));
  }
  return 2.0f * r;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto k = static_cast<std::size_t>(
      std::min<double>(static_cast<double>(values.size() - 1),
                       std::ceil(p * static_cast<double>(values.size())) - 1.0));
  return values[std::max<std::size_t>(k, 0)];
}

}  // namespace

int run_crowd(const std::vector<std::string>& args, std::ostream& out) {
  const cli::Args cli(
      args, {"count", "legs", "creature", "seconds", "hz", "threads", "terrain", "seed"}, {"json"});
  if (cli.help()) {
    out << kUsage;
    return 0;
  }
  const long long count = cli.integer("count", 64, 1, 1000000);
  const double seconds = cli.number("seconds", 5.0);
  if (!(seconds > 0.0 && seconds <= 3600.0))
    throw cli::UsageError("--seconds must be in (0, 3600]");
  const double hz = cli.number("hz", 50.0);
  if (!(hz >= 10.0 && hz <= 2000.0)) throw cli::UsageError("--hz must be in [10, 2000]");
  // 0: one per hardware thread.
  const long long threads = cli.integer("threads", 0, 0, core::WorkerPool::kMaxThreads);
  const std::string terrain_name = cli.text("terrain", "hills");
  if (terrain_name != "hills" && terrain_name != "world") {
    throw cli::UsageError("--terrain must be hills or world (got " +
                          core::quoted_excerpt(terrain_name) + ")");
  }
  const long long seed = cli.integer("seed", 1, 0, cli::kMaxSeed);
  const auto total_steps = static_cast<std::uint64_t>(std::llround(seconds * hz));
  if (total_steps < 1) throw cli::UsageError("--seconds * --hz must give at least one step");
  const anim::CreatureHandle creature = creature_from_args(cli);

  const auto useed = static_cast<std::uint64_t>(seed);
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  float spacing = 2.5f * creature_span(creature->config);
  float terrain_size = 64.0f;
  std::optional<physics::MeshCollider> ground;
  if (terrain_name == "world") {
    spacing = std::min(spacing, 56.0f / static_cast<float>(columns));
    ground.emplace(game::world_collider(game::build_world_geometry(useed)));
  } else {
    physics::TerrainDesc desc = physics::TerrainDesc::hills(useed);
    terrain_size = std::max(64.0f, spacing * static_cast<float>(columns) + 8.0f);
    desc.size = terrain_size;
    desc.cells_per_side = std::min(physics::TerrainDesc::kMaxCellsPerSide,
                                   static_cast<int>(std::ceil(terrain_size / 0.5f)));
    ground.emplace(physics::Heightfield(desc));
  }

  core::Registry registry;
  std::vector<core::Entity> entities;
  std::vector<Wander> wander;
  entities.reserve(static_cast<std::size_t>(count));
  wander.reserve(static_cast<std::size_t>(count));
  core::SplitMix64 random{useed * 0x2545F4914F6CDD1Dull + 1};
  const float origin = -0.5f * spacing * static_cast<float>(columns - 1);
  for (long long k = 0; k < count; ++k) {
    const float x =
        origin + spacing * (static_cast<float>(k % columns) + 0.5f * (random.uniform() - 0.5f));
    const float z =
        origin + spacing * (static_cast<float>(k / columns) + 0.5f * (random.uniform() - 0.5f));
    const float yaw = kTwoPi * random.uniform();
    entities.push_back(
        anim::spawn_creature(registry, creature, *ground, glm::vec3(x, 0.0f, z), yaw));
    const float turn = 0.25f + 0.45f * random.uniform();
    wander.push_back(Wander{random.uniform() < 0.5f ? -turn : turn, 0.5f * random.uniform(),
                            0.05f + 0.2f * random.uniform(), kTwoPi * random.uniform()});
  }

  core::WorkerPool pool(static_cast<int>(threads));
  anim::LocomotionContext context;
  context.ground = &*ground;
  context.pool = &pool;
  core::SystemSchedule schedule;
  anim::add_locomotion_systems(schedule, context);

  const double step_seconds = 1.0 / hz;
  std::vector<double> step_ms;
  step_ms.reserve(total_steps);
  for (std::uint64_t i = 1; i <= total_steps; ++i) {
    const auto t = static_cast<float>(static_cast<double>(i) * step_seconds);
    for (std::size_t k = 0; k < entities.size(); ++k) {
      const Wander& w = wander[k];
      auto& control = registry.get<anim::CreatureControl>(entities[k]);
      control.input.forward = 1.0f;
      control.input.turn = w.base_turn + w.wobble * std::sin(kTwoPi * w.wobble_hz * t + w.phase);
    }
    const auto start = std::chrono::steady_clock::now();
    schedule.run(registry, step_seconds);
    const auto end = std::chrono::steady_clock::now();
    step_ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
  }

  core::StateHash hash;
  bool nan = false;
  for (const core::Entity e : entities) {
    anim::hash_creature(registry, e, hash);
    nan = nan || !anim::creature_finite(registry, e);
  }
  const double median = percentile(step_ms, 0.5);
  out << "{\"creatures\": " << count << ", \"legs\": " << creature->config.leg_count
      << ", \"terrain\": \"" << terrain_name
      << "\", \"terrain_size\": " << json_number(terrain_size)
      << ", \"spacing\": " << json_number(spacing) << ", \"steps\": " << total_steps
      << ", \"hz\": " << json_number(hz) << ", \"threads\": " << pool.thread_count()
      << ", \"step_ms_median\": " << json_number(median)
      << ", \"step_ms_p99\": " << json_number(percentile(step_ms, 0.99))
      << ", \"us_per_creature_step\": " << json_number(1000.0 * median / static_cast<double>(count))
      << ", \"state_hash\": \"" << hash.hex() << "\", \"nan\": " << (nan ? "true" : "false")
      << "}\n";
  return nan ? 1 : 0;
}

}  // namespace skitter::sim
