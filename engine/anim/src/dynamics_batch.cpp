#include "skitter/anim/dynamics_batch.hpp"

#include <cmath>
#include <cstddef>

namespace skitter::anim {

bool DynamicsBatchJob::Validate() const {
  const std::size_t n = inputs.size();
  return coefficients.ready && values.size() == n && velocities.size() == n &&
         previous_inputs.size() == n && (input_velocities.empty() || input_velocities.size() == n);
}

bool DynamicsBatchJob::Run() const {
  if (!Validate()) return false;
  if (!coefficients.advances) return true;  // no time passes
  const DynamicsCoefficients c = coefficients;
  const double dt = c.dt;
  const std::size_t n = inputs.size();
  const bool given_velocity = !input_velocities.empty();
  for (std::size_t i = 0; i < n; ++i) {
    const float held = previous_inputs[i];
    const float x = std::isfinite(inputs[i]) ? inputs[i] : held;
    double start = held;
    if (given_velocity && std::isfinite(input_velocities[i])) {
      start = static_cast<double>(x) - static_cast<double>(input_velocities[i]) * dt;
    }
    double value = values[i];
    double velocity = velocities[i];
    advance_exact(c, start, static_cast<double>(x) - start, value, velocity);
    const float new_value = static_cast<float>(value);
    const float new_velocity = static_cast<float>(velocity);
    const bool finite = std::isfinite(new_value) && std::isfinite(new_velocity);
    values[i] = finite ? new_value : x;
    velocities[i] = finite ? new_velocity : 0.0f;
    previous_inputs[i] = x;
  }
  return true;
}

}  // namespace skitter::anim
