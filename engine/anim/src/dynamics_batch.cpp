#include "skitter/anim/dynamics_batch.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

namespace skitter::anim {

bool DynamicsBatchJob::Validate() const {
  const std::size_t n = inputs.size();
  return coefficients.ready && values.size() == n && velocities.size() == n &&
         previous_inputs.size() == n && (input_velocities.empty() || input_velocities.size() == n);
}

namespace {

// NaN compares false and inf exceeds max: a finiteness test without a branch or a libm call.
inline bool finite(float v) {
  return std::abs(v) <= std::numeric_limits<float>::max();
}

// One lane of the exact step, written branch-free so the loops below vectorise.
inline void advance_lane(const DynamicsCoefficients& c, float x_in, double start_override,
                         bool use_override, float& value, float& velocity, float& previous) {
  const float held = previous;
  const float x = finite(x_in) ? x_in : held;
  const double start = use_override ? static_cast<double>(x) - start_override : held;
  const double offset = static_cast<double>(value) - start;
  const double change = static_cast<double>(x) - start;
  const double v = velocity;
  const auto new_value =
      static_cast<float>(start + c.value_from_offset * offset + c.value_from_velocity * v +
                         c.value_from_change * change);
  const auto new_velocity =
      static_cast<float>(c.velocity_from_offset * offset + c.velocity_from_velocity * v +
                         c.velocity_from_change * change);
  const bool ok = finite(new_value) & finite(new_velocity);
  value = ok ? new_value : x;
  velocity = ok ? new_velocity : 0.0f;
  previous = x;
}

}  // namespace

bool DynamicsBatchJob::Run() const {
  if (!Validate()) return false;
  if (!coefficients.advances) return true;  // no time passes
  const DynamicsCoefficients c = coefficients;
  const std::size_t n = inputs.size();
  const float* x = inputs.data();
  float* y = values.data();
  float* yd = velocities.data();
  float* xp = previous_inputs.data();
  if (input_velocities.empty()) {
    for (std::size_t i = 0; i < n; ++i) advance_lane(c, x[i], 0.0, false, y[i], yd[i], xp[i]);
  } else {
    const float* xd = input_velocities.data();
    for (std::size_t i = 0; i < n; ++i) {
      // The line through x with slope x' starts x' * dt before x; a non-finite x' is ignored.
      const bool given = finite(xd[i]);
      advance_lane(c, x[i], given ? static_cast<double>(xd[i]) * c.dt : 0.0, given, y[i], yd[i],
                   xp[i]);
    }
  }
  return true;
}

}  // namespace skitter::anim
