// Micro-benchmarks of the leg math: two-bone IK, FABRIK on a 4-bone chain, gait selection for 8
// legs and the least-squares ground plane through 8 feet.

#include <array>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/vec3.hpp>

#include "skitter/anim/fabrik.hpp"
#include "skitter/anim/gait.hpp"
#include "skitter/anim/plane_fit.hpp"
#include "skitter/anim/two_bone_ik.hpp"

namespace {

void BM_TwoBoneIk(benchmark::State& state) {
  skitter::anim::TwoBoneIkJob job;
  job.upper_length = 0.4f;
  job.lower_length = 0.5f;
  job.pole_direction = {0.3f, 1.0f, 0.0f};
  float phase = 0.0f;
  for (auto _ : state) {
    phase += 0.001f;
    if (phase > 0.5f) phase = 0.0f;
    job.target_position = {0.5f + phase, -0.3f, 0.1f};
    benchmark::DoNotOptimize(job.Run());
    benchmark::DoNotOptimize(job.mid_position);
  }
}
BENCHMARK(BM_TwoBoneIk);

void BM_Fabrik4Bones(benchmark::State& state) {
  const std::array<glm::vec3, 5> rest = {glm::vec3(0, 0, 0), glm::vec3(0.2f, 0.1f, 0),
                                         glm::vec3(0.5f, 0.3f, 0), glm::vec3(0.8f, 0.0f, 0),
                                         glm::vec3(0.9f, -0.4f, 0)};
  std::array<glm::vec3, 5> joints = rest;
  skitter::anim::FabrikJob job;
  job.joints = joints;
  job.pole_direction = {0, 1, 0};
  job.target = {0.7f, -0.3f, 0.2f};
  for (auto _ : state) {
    joints = rest;
    benchmark::DoNotOptimize(job.Run());
    benchmark::DoNotOptimize(joints);
  }
}
BENCHMARK(BM_Fabrik4Bones);

void BM_GaitSelect8Legs(benchmark::State& state) {
  const skitter::anim::GaitTopology gait =
      skitter::anim::make_gait_topology(skitter::anim::default_spider_config(8));
  skitter::anim::GaitState state_of_gait;
  const std::array<float, 8> urgency = {0.1f, 0.3f, 0.2f, 0.05f, 0.4f, 0.0f, 0.2f, 0.1f};
  std::array<bool, 8> airborne{};
  std::array<bool, 8> lift{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        skitter::anim::select_steps(gait, state_of_gait, urgency, airborne, lift));
    benchmark::DoNotOptimize(lift);
  }
}
BENCHMARK(BM_GaitSelect8Legs);

void BM_PlaneFit8Feet(benchmark::State& state) {
  const std::array<glm::vec3, 8> feet = {
      glm::vec3(0.5f, 0.1f, 0.6f),  glm::vec3(-0.5f, 0.0f, 0.6f), glm::vec3(0.6f, 0.2f, 0.2f),
      glm::vec3(-0.6f, 0.1f, 0.2f), glm::vec3(0.6f, 0.1f, -0.2f), glm::vec3(-0.6f, 0.0f, -0.2f),
      glm::vec3(0.5f, 0.3f, -0.6f), glm::vec3(-0.5f, 0.2f, -0.6f)};
  for (auto _ : state) {
    benchmark::DoNotOptimize(skitter::anim::fit_plane_least_squares(feet));
  }
}
BENCHMARK(BM_PlaneFit8Feet);

}  // namespace
