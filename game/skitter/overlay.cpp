#include "overlay.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace skitter::game {

namespace {

float clamp_finite(float value, float low, float high) {
  if (!std::isfinite(value)) return low;  // NaN and +-inf alike: a defined, valid value
  return std::clamp(value, low, high);
}

}  // namespace

Tuning clamp_tuning(const Tuning& in) {
  using R = TuningRanges;
  Tuning t = in;
  t.body.frequency_hz = clamp_finite(in.body.frequency_hz, R::kFrequencyMin, R::kFrequencyMax);
  t.body.damping = clamp_finite(in.body.damping, R::kDampingMin, R::kDampingMax);
  t.body.response = clamp_finite(in.body.response, R::kResponseMin, R::kResponseMax);
  t.step.threshold = clamp_finite(in.step.threshold, R::kThresholdMin, R::kThresholdMax);
  t.step.height = clamp_finite(in.step.height, R::kHeightMin, R::kHeightMax);
  t.step.duration = clamp_finite(in.step.duration, R::kDurationMin, R::kDurationMax);
  t.step.min_duration = std::min(t.step.min_duration, t.step.duration);
  t.legs = in.legs <= 4 ? 4 : in.legs <= 6 ? 6 : 8;
  return t;
}

void PlotHistory::record(double simulated_seconds, float target, float body) {
  // Bounded so a long pause cannot make one call loop for long: at most a full ring.
  for (std::size_t n = 0; simulated_seconds >= next_time_ && n < kSamples; ++n) {
    target_[next_] = target;
    body_[next_] = body;
    next_ = (next_ + 1) % kSamples;
    count_ = std::min(count_ + 1, kSamples);
    next_time_ += 1.0 / kSampleHz;
  }
  if (simulated_seconds >= next_time_) next_time_ = simulated_seconds + 1.0 / kSampleHz;
}

void Overlay::sample(const GameSession& session) {
  if (axis_ != history_axis_) {
    history_ = PlotHistory{};
    history_axis_ = axis_;
  }
  const auto axis = static_cast<glm::length_t>(axis_);
  history_.record(session.simulated_seconds(), session.target_position()[axis],
                  session.pose().body_position[axis]);
}

void Overlay::build(GameSession& session, const OverlayStats& stats) {
  using R = TuningRanges;
  built_once_ = true;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, 0), ImGuiCond_FirstUseEver);  // height: fit
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (!ImGui::Begin("Skitter (F1)", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  if (!session.creature_error().empty()) {
    // A broken edit of the creature file: the old creature walks on until a good edit arrives.
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
    ImGui::TextWrapped("creature file not applied:\n%s", session.creature_error().c_str());
    ImGui::PopStyleColor();
    ImGui::Separator();
  }
  const Tuning before = session.tuning();
  Tuning t = before;
  ImGui::TextUnformatted("Body dynamics (planar position)");
  ImGui::SliderFloat("f (Hz)", &t.body.frequency_hz, R::kFrequencyMin, R::kFrequencyMax, "%.2f");
  ImGui::SliderFloat("zeta", &t.body.damping, R::kDampingMin, R::kDampingMax, "%.2f");
  ImGui::SliderFloat("r", &t.body.response, R::kResponseMin, R::kResponseMax, "%.2f");
  ImGui::Separator();
  ImGui::TextUnformatted("Steps");
  ImGui::SliderFloat("threshold (m)", &t.step.threshold, R::kThresholdMin, R::kThresholdMax,
                     "%.2f");
  ImGui::SliderFloat("height (m)", &t.step.height, R::kHeightMin, R::kHeightMax, "%.2f");
  ImGui::SliderFloat("duration (s)", &t.step.duration, R::kDurationMin, R::kDurationMax, "%.2f");
  if (session.bound_rig()) {
    // The model's rig decides the legs.
    ImGui::Text("model: %s (%d legs)", session.creature().name.c_str(), session.config().leg_count);
  } else if (session.creature_file()) {
    // The creature file decides the legs; its edits are re-applied as they are saved.
    ImGui::Text("creature: %s (%d legs)", session.creature_file()->filename().string().c_str(),
                session.config().leg_count);
  } else {
    ImGui::TextUnformatted("legs");
    for (const int legs : {4, 6, 8}) {
      ImGui::SameLine();
      char label[8];
      std::snprintf(label, sizeof label, "%d", legs);
      if (ImGui::RadioButton(label, t.legs == legs)) t.legs = legs;
    }
  }
  Tuning clamped = clamp_tuning(t);  // Ctrl+click typing can leave a slider's range
  if (session.creature_file() || session.bound_rig()) clamped.legs = before.legs;
  if (clamped.body.frequency_hz != before.body.frequency_hz ||
      clamped.body.damping != before.body.damping ||
      clamped.body.response != before.body.response ||
      clamped.step.threshold != before.step.threshold ||
      clamped.step.height != before.step.height || clamped.step.duration != before.step.duration ||
      clamped.legs != before.legs) {
    session.apply_tuning(clamped);
  }

  ImGui::Separator();
  ImGui::TextUnformatted("Last 5 s along world");
  ImGui::SameLine();
  ImGui::RadioButton("X", &axis_, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Z", &axis_, 2);
  // Both series on one scale, the body's drawn over the target's: x is the dynamics' input, y its
  // output, as in the thesis's plots.
  float low = 0.0f, high = 0.0f;
  for (std::size_t i = 0; i < history_.size(); ++i) {
    const float a = history_.target(i), b = history_.body(i);
    low = i == 0 ? std::min(a, b) : std::min({low, a, b});
    high = i == 0 ? std::max(a, b) : std::max({high, a, b});
  }
  if (high - low < 0.5f) {  // keep a still spider's plot from magnifying noise
    const float mid = 0.5f * (low + high);
    low = mid - 0.25f;
    high = mid + 0.25f;
  }
  const ImVec2 plot_size(ImGui::GetContentRegionAvail().x, 90.0f);
  const int count = static_cast<int>(history_.size());
  const int offset = static_cast<int>(history_.oldest());
  const ImVec2 plot_at = ImGui::GetCursorPos();
  ImGui::PushStyleColor(ImGuiCol_PlotLines, ImVec4(1.0f, 0.6f, 0.1f, 1.0f));
  ImGui::PlotLines("##target", history_.target_ring(), count, offset, nullptr, low, high,
                   plot_size);
  ImGui::PopStyleColor();
  ImGui::SetCursorPos(plot_at);
  ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0, 0, 0, 0));
  ImGui::PushStyleColor(ImGuiCol_PlotLines, ImVec4(0.3f, 0.8f, 1.0f, 1.0f));
  ImGui::PlotLines("##body", history_.body_ring(), count, offset, nullptr, low, high, plot_size);
  ImGui::PopStyleColor(2);
  ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.1f, 1.0f), "target x");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.3f, 0.8f, 1.0f, 1.0f), "body y");
  ImGui::SameLine();
  ImGui::Text("(%.2f .. %.2f m)", static_cast<double>(low), static_cast<double>(high));

  ImGui::Separator();
  if (stats.wall_clock) {
    ImGui::Text("frame %.2f ms (%.0f fps)", stats.frame_ms,
                stats.frame_ms > 0.0 ? 1000.0 / stats.frame_ms : 0.0);
    ImGui::Text("fixed steps %d, update %.3f ms (%.3f ms/step)", stats.fixed_steps, stats.update_ms,
                stats.fixed_steps > 0 ? stats.update_ms / stats.fixed_steps : 0.0);
  } else {
    ImGui::Text("frame %.2f ms simulated, fixed steps %d", stats.frame_ms, stats.fixed_steps);
    ImGui::TextUnformatted("(headless: no wall-clock times)");
  }
  if (session.creature_count() > 1) {
    ImGui::Text("%d creatures, %d threads", session.creature_count(), session.thread_count());
  }
  ImGui::End();
}

}  // namespace skitter::game
