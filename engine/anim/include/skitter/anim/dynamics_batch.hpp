#pragma once
/// @file
/// DynamicsBatchJob: advances many scalar dynamics that share one (params, dt) by one exact step,
/// over structure-of-arrays spans. The job owns nothing and allocates nothing; coefficients are
/// computed once with DynamicsCoefficients::exact(params, dt) and reused every step.
///
/// Every lane obeys the same scalar equation, so a batch of N vec3 dynamics is a batch of 3N floats
/// (three planes x[], y[], z[] back to back, or any other layout, as long as every span uses it).
///
///   DynamicsBatchJob job;
///   job.coefficients = DynamicsCoefficients::exact(params, 1.0 / 60.0);
///   job.inputs = targets; job.values = ys; job.velocities = yds; job.previous_inputs = xps;
///   job.Run();  // false (and nothing written) when Validate() fails
///
/// Per lane it does what SecondOrderDynamics<float> does with the exact method: a non-finite
/// input holds that lane's previous input, a non-finite input velocity is ignored, and a lane whose
/// state would become non-finite snaps onto its input.

#include <span>

#include "skitter/anim/dynamics_coefficients.hpp"

namespace skitter::anim {

/// Advances many scalar dynamics that share one (params, dt) by one exact step.
struct DynamicsBatchJob {
  DynamicsCoefficients coefficients;        ///< from DynamicsCoefficients::exact (ready == true)
  std::span<const float> inputs;            ///< x at the end of the step, one per lane
  std::span<const float> input_velocities;  ///< optional x'; empty: (x - previous input) / dt
  std::span<float> values;                  ///< y, advanced in place
  std::span<float> velocities;              ///< y', advanced in place
  std::span<float> previous_inputs;         ///< x at the start of the step; set to x

  /// True when coefficients are ready and every span has inputs.size() elements (the optional one
  /// may be empty). An empty batch is valid.
  [[nodiscard]] bool Validate() const;
  /// Validates, then advances every lane. Returns false, writing nothing, when Validate() fails.
  [[nodiscard]] bool Run() const;
};

}  // namespace skitter::anim
