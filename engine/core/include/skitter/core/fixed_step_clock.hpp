#pragma once
/// @file
/// Fixed-step clock (the "fix your timestep" accumulator): frame time goes in, a whole number of
/// simulation steps comes out, plus the fraction of a step left over for interpolating the rendered
/// state between the last two steps. A cap on steps per frame keeps a long hitch from spiralling:
/// the time beyond the cap is dropped and counted.

#include <cstdint>

#include "skitter/core/error.hpp"

namespace skitter::core {

/// The step length and the cap on steps per frame of a FixedStepClock.
struct FixedStepConfig {
  double step_seconds = 1.0 / 50.0;  ///< Unity's FixedUpdate default
  int max_steps_per_frame = 8;

  /// True when step_seconds is finite and positive and max_steps_per_frame >= 1.
  bool valid() const;
};

/// Turns frame time into whole fixed steps plus an interpolation fraction.
class FixedStepClock {
 public:
  /// Throws core::Error for an invalid config.
  explicit FixedStepClock(FixedStepConfig config = {});

  /// Adds a frame's duration and returns how many fixed steps to run now (0..max_steps_per_frame).
  /// Negative, NaN or infinite durations count as zero.
  int advance(double frame_seconds);

  /// How far the present lies between the last step and the next, in [0, 1).
  double interpolation_alpha() const { return accumulator_ / config_.step_seconds; }
  double step_seconds() const { return config_.step_seconds; }
  std::uint64_t total_steps() const { return total_steps_; }
  /// Simulated time: total_steps * step_seconds.
  double simulated_seconds() const {
    return static_cast<double>(total_steps_) * config_.step_seconds;
  }
  /// Frame time thrown away by the per-frame cap.
  double dropped_seconds() const { return dropped_seconds_; }
  const FixedStepConfig& config() const { return config_; }

 private:
  FixedStepConfig config_;
  double accumulator_ = 0.0;
  double dropped_seconds_ = 0.0;
  std::uint64_t total_steps_ = 0;
};

}  // namespace skitter::core
