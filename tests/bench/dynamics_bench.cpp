// Dynamics updates per second: single dynamics (scalar, vec3, rotation; exact and seed) and the
// batched SoA job over N dynamics sharing params and dt. items_per_second = dynamics updated.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "skitter/anim/dynamics_batch.hpp"
#include "skitter/anim/rotation_dynamics.hpp"
#include "skitter/anim/second_order_dynamics.hpp"

namespace {

using skitter::anim::DynamicsBatchJob;
using skitter::anim::DynamicsCoefficients;
using skitter::anim::DynamicsMethod;
using skitter::anim::DynamicsParams;

constexpr float kDt = 1.0f / 60.0f;
constexpr std::size_t kInputCount = 256;  // a short table of inputs, cycled, so x changes

std::vector<float> input_table() {
  std::vector<float> inputs(kInputCount);
  for (std::size_t i = 0; i < kInputCount; ++i) inputs[i] = std::sin(0.05f * static_cast<float>(i));
  return inputs;
}

void BM_ScalarDynamics(benchmark::State& state) {
  const auto method = static_cast<DynamicsMethod>(state.range(0));
  const std::vector<float> inputs = input_table();
  skitter::anim::ScalarDynamics d(DynamicsParams{2.0f, 0.5f, 1.0f}, 0.0f, method);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d.update(kDt, inputs[i++ % kInputCount]));
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(skitter::anim::to_string(method));
}
BENCHMARK(BM_ScalarDynamics)
    ->Arg(static_cast<int>(DynamicsMethod::kExact))
    ->Arg(static_cast<int>(DynamicsMethod::kSeed));

// A variable frame time: the exact coefficients are recomputed (exp, sin) on every update.
void BM_ScalarDynamicsVariableDt(benchmark::State& state) {
  const std::vector<float> inputs = input_table();
  skitter::anim::ScalarDynamics d(DynamicsParams{2.0f, 0.5f, 1.0f}, 0.0f);
  std::size_t i = 0;
  for (auto _ : state) {
    const float dt = kDt * (1.0f + 0.01f * static_cast<float>(i % 7));
    benchmark::DoNotOptimize(d.update(dt, inputs[i++ % kInputCount]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScalarDynamicsVariableDt);

void BM_Vec3Dynamics(benchmark::State& state) {
  const auto method = static_cast<DynamicsMethod>(state.range(0));
  const std::vector<float> inputs = input_table();
  skitter::anim::Vec3Dynamics d(DynamicsParams{2.0f, 0.5f, 1.0f}, glm::vec3(0.0f), method);
  std::size_t i = 0;
  for (auto _ : state) {
    const float a = inputs[i++ % kInputCount];
    benchmark::DoNotOptimize(d.update(kDt, glm::vec3(a, -a, 0.5f * a)));
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(skitter::anim::to_string(method));
}
BENCHMARK(BM_Vec3Dynamics)
    ->Arg(static_cast<int>(DynamicsMethod::kExact))
    ->Arg(static_cast<int>(DynamicsMethod::kSeed));

void BM_RotationDynamics(benchmark::State& state) {
  const auto method = static_cast<DynamicsMethod>(state.range(0));
  std::vector<glm::quat> targets(kInputCount);
  for (std::size_t i = 0; i < kInputCount; ++i) {
    targets[i] = glm::angleAxis(std::sin(0.05f * static_cast<float>(i)),
                                glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
  }
  skitter::anim::RotationDynamics d(DynamicsParams{2.0f, 0.5f, 1.0f},
                                    glm::quat(1.0f, 0.0f, 0.0f, 0.0f), method);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(d.update(kDt, targets[i++ % kInputCount]));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(skitter::anim::to_string(method));
}
BENCHMARK(BM_RotationDynamics)
    ->Arg(static_cast<int>(DynamicsMethod::kExact))
    ->Arg(static_cast<int>(DynamicsMethod::kSeed));

// N dynamics of `components` floats each (1: scalar, 3: vec3 as three SoA planes), one job a step.
void run_batch(benchmark::State& state, std::size_t components) {
  const auto count = static_cast<std::size_t>(state.range(0));
  const std::size_t lanes = count * components;
  std::vector<float> inputs(lanes), values(lanes, 0.0f), velocities(lanes, 0.0f),
      previous(lanes, 0.0f);
  for (std::size_t i = 0; i < lanes; ++i) inputs[i] = std::sin(0.01f * static_cast<float>(i));
  DynamicsBatchJob job;
  job.coefficients = DynamicsCoefficients::exact(DynamicsParams{2.0f, 0.5f, 1.0f}, kDt);
  job.inputs = inputs;
  job.values = values;
  job.velocities = velocities;
  job.previous_inputs = previous;
  for (auto _ : state) {
    benchmark::DoNotOptimize(job.Run());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(count));
}

void BM_DynamicsBatchScalar(benchmark::State& state) {
  run_batch(state, 1);
}
void BM_DynamicsBatchVec3(benchmark::State& state) {
  run_batch(state, 3);
}
BENCHMARK(BM_DynamicsBatchScalar)->Arg(64)->Arg(1024)->Arg(16384);
BENCHMARK(BM_DynamicsBatchVec3)->Arg(1024);

}  // namespace
