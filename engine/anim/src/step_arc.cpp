#include "skitter/anim/step_arc.hpp"

#include <algorithm>
#include <cmath>

#include "skitter/core/math.hpp"

namespace skitter::anim {

namespace {
float clamp_phase(float phase) {
  return std::isfinite(phase) ? std::clamp(phase, 0.0f, 1.0f) : 0.0f;
}
}  // namespace

float step_arc_horizontal_progress(float phase) {
  const float t = clamp_phase(phase);
  const float u =
      std::clamp((t - kStepArcLiftPhase) / (1.0f - 2.0f * kStepArcLiftPhase), 0.0f, 1.0f);
  return u * u * (3.0f - 2.0f * u);
}

glm::vec3 StepArc::position(float phase) const {
  const float t = clamp_phase(phase);
  if (t <= 0.0f) return start;
  if (t >= 1.0f) return end;
  const float s = step_arc_horizontal_progress(t);
  glm::vec3 p = start + (end - start) * s;
  // The bump is measured from the straight line, so add what the line lacks below the higher end:
  // at mid-swing the foot is lift_height above max(start.y, end.y).
  const float line_y = start.y + (end.y - start.y) * s;
  const float top = std::max(start.y, end.y) + lift_height;
  const float bump = std::sin(core::kPi * t);
  p.y = line_y + (top - line_y) * bump;
  return p;
}

}  // namespace skitter::anim
