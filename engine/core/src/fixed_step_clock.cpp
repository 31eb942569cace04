#include "skitter/core/fixed_step_clock.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "skitter/core/error.hpp"

namespace skitter::core {

bool FixedStepConfig::valid() const {
  return std::isfinite(step_seconds) && step_seconds > 0.0 && max_steps_per_frame >= 1;
}

FixedStepClock::FixedStepClock(FixedStepConfig config) : config_(config) {
  if (!config_.valid()) {
    throw Error(
        "skitter::core::FixedStepClock: step_seconds must be finite and > 0 and "
        "max_steps_per_frame >= 1");
  }
}

int FixedStepClock::advance(double frame_seconds) {
  if (!std::isfinite(frame_seconds) || frame_seconds < 0.0) frame_seconds = 0.0;
  accumulator_ += frame_seconds;
  const double step = config_.step_seconds;
  // A small tolerance so that frames of exactly one step (1/50 s summed in floating point) do not
  // alternate between 0 and 2 steps.
  const double epsilon = step * 1e-9;
  double whole = std::floor((accumulator_ + epsilon) / step);
  const double cap = static_cast<double>(config_.max_steps_per_frame);
  if (whole > cap) {
    const double kept = accumulator_ - cap * step;
    const double remainder = std::fmod(kept, step);
    dropped_seconds_ += kept - remainder;
    accumulator_ = cap * step + remainder;
    whole = cap;
  }
  accumulator_ = std::max(0.0, accumulator_ - whole * step);
  const int steps = static_cast<int>(whole);
  total_steps_ += static_cast<std::uint64_t>(steps);
  return steps;
}

}  // namespace skitter::core
