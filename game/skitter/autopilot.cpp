#include "autopilot.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace skitter::game {

namespace {
constexpr float kPi = 3.14159265358979323846f;

float wrap_angle(float a) {
  a = std::fmod(a + kPi, 2.0f * kPi);
  if (a < 0.0f) a += 2.0f * kPi;
  return a - kPi;
}
}  // namespace

Autopilot::Autopilot(std::vector<Waypoint> course) : course_(std::move(course)) {}

anim::SpiderInput Autopilot::steer(const anim::SpiderController& controller) {
  const glm::vec3 t = controller.target_position();
  const glm::vec2 here(t.x, t.z);
  while (next_ < course_.size() && glm::length(course_[next_].position - here) < kReachedDistance)
    ++next_;
  if (finished()) return {};
  const glm::vec2 to = course_[next_].position - here;
  const float wanted = std::atan2(to.x, to.y);  // yaw that faces the waypoint
  const float error = wrap_angle(wanted - controller.target_yaw());
  // Positive error: the waypoint is to the left (yaw grows leftwards), which is turn < 0 (Q).
  const float turn = std::clamp(-error * 2.5f, -1.0f, 1.0f);
  const float forward = std::clamp(1.0f - std::abs(error) / (0.5f * kPi), 0.15f, 1.0f);
  return anim::SpiderInput{forward, 0.0f, turn, course_[next_].run && std::abs(error) < 0.3f};
}

glm::vec2 demo_start() {
  return glm::vec2(-9.0f, -14.0f);
}
float demo_start_yaw() {
  return 0.5f * kPi;
}  // facing +X, up the ramp

std::vector<Waypoint> demo_course() {
  // Ramp: along +X from x = -4 to 6 at z = -14, 5 m wide; staircase: risers every 1.5 m along +Z
  // from z = 6; boxes near (-6, -6) and (4, -4) (see world.cpp).
  return {
      {{3.0f, -14.0f}, false},                           // up the ramp
      {{3.0f, -12.8f}, false},                           // turn on the ramp
      {{-6.0f, -12.8f}, false},                          // back down
      {{-6.0f, -2.0f}, true},                            // across the hills, over the low box
      {{0.0f, 3.0f}, false},    {{0.0f, 15.0f}, false},  // up the staircase
      {{5.0f, 15.0f}, false},                            // along the top
      {{5.0f, 2.0f}, false},                             // down the staircase
      {{4.0f, -7.0f}, true},                             // past the boxes
  };
}

}  // namespace skitter::game
