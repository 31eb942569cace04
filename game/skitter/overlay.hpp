#pragma once
// The F1 overlay's content (Dear ImGui widgets; drawn by render::ImGuiLayer): sliders for the
// body's dynamics (f, zeta, r) and the gait (step threshold, height, duration, leg count), a plot
// of the target (input x) and the body (output y) along one world axis over the last 5 s, and
// frame and step timings.

#include <array>
#include <cstddef>

#include "game_session.hpp"

namespace skitter::game {

// Slider ranges; clamp_tuning() keeps a Tuning inside them, where Spider::set_dynamics and
// set_step_settings accept every value (f > 0, zeta >= 0, threshold above the rest tolerance,
// duration >= min_duration).
struct TuningRanges {
  static constexpr float kFrequencyMin = 0.1f, kFrequencyMax = 5.0f;  // Hz
  static constexpr float kDampingMin = 0.0f, kDampingMax = 2.0f;
  static constexpr float kResponseMin = -2.0f, kResponseMax = 3.0f;
  static constexpr float kThresholdMin = 0.05f, kThresholdMax = 0.6f;  // m
  static constexpr float kHeightMin = 0.0f, kHeightMax = 0.4f;         // m
  static constexpr float kDurationMin = 0.1f, kDurationMax = 1.0f;     // s
};

// Clamps every slider field into TuningRanges (NaN goes to the range's low end), snaps the leg
// count to 4, 6 or 8, and keeps the fields the sliders do not show consistent with them
// (min_duration <= duration; GameSession::apply_tuning keeps the gait's rest_tolerance below the
// threshold).
Tuning clamp_tuning(const Tuning& tuning);

// What the timings line shows. `wall_clock` false (headless) hides measured times, which would
// make frames differ between runs.
struct OverlayStats {
  double frame_ms = 0.0;   // time since the previous frame (headless: the fixed 1/30 s)
  int fixed_steps = 0;     // fixed simulation steps run this frame
  double update_ms = 0.0;  // wall time of GameSession::update this frame
  bool wall_clock = true;
};

// A fixed-size history of two series sampled at kSampleHz of simulated time.
class PlotHistory {
 public:
  static constexpr std::size_t kSamples = 150;
  static constexpr double kSampleHz = 30.0;  // 150 samples: the last 5 s

  // Adds samples for every 1/kSampleHz of simulated time passed since the last one.
  void record(double simulated_seconds, float target, float body);
  std::size_t size() const { return count_; }
  // Oldest first; i < size().
  float target(std::size_t i) const { return target_[index(i)]; }
  float body(std::size_t i) const { return body_[index(i)]; }
  // For ImGui::PlotLines: the raw ring and the offset of the oldest sample.
  const float* target_ring() const { return target_.data(); }
  const float* body_ring() const { return body_.data(); }
  std::size_t oldest() const { return count_ < kSamples ? 0 : next_; }

 private:
  std::size_t index(std::size_t i) const { return (oldest() + i) % kSamples; }
  std::array<float, kSamples> target_{};
  std::array<float, kSamples> body_{};
  std::size_t next_ = 0, count_ = 0;
  double next_time_ = 0.0;
};

class Overlay {
 public:
  // Once per frame after GameSession::update, shown or not, so the plot has history when shown.
  void sample(const GameSession& session);
  // The overlay's ImGui window, between ImGui::NewFrame() and ImGui::Render(). Applies slider
  // changes to the session (a leg count change respawns the spider where it stands).
  void build(GameSession& session, const OverlayStats& stats);

  int plot_axis() const { return axis_; }  // 0: world X, 2: world Z
  bool built_once() const { return built_once_; }

 private:
  PlotHistory history_;
  int axis_ = 0;
  int history_axis_ = 0;  // the axis history_ was recorded along
  bool built_once_ = false;
};

}  // namespace skitter::game
