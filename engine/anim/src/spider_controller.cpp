#include "skitter/anim/spider_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "skitter/anim/error.hpp"
#include "skitter/core/math.hpp"

namespace skitter::anim {

namespace {
float axis(float v) {
  return std::isfinite(v) ? std::clamp(v, -1.0f, 1.0f) : 0.0f;
}
}  // namespace

glm::vec3 forward_from_yaw(float yaw) {
  return glm::vec3(std::sin(yaw), 0.0f, std::cos(yaw));
}

SpiderController::SpiderController(const SpiderConfig& config, const glm::vec3& start_position,
                                   float start_yaw)
    : walk_speed_(config.walk_speed),
      run_speed_(config.run_speed),
      turn_speed_(config.turn_speed),
      target_position_(start_position),
      target_yaw_(start_yaw),
      planar_(config.position_dynamics, glm::vec2(start_position.x, start_position.z)) {
  config.validate();
  if (!core::is_finite(start_position) || !std::isfinite(start_yaw)) {
    throw Error("skitter::anim::SpiderController: start position and yaw must be finite");
  }
}

void SpiderController::apply_input(const SpiderInput& input, float dt) {
  if (!std::isfinite(dt) || dt <= 0.0f) return;
  const float speed = input.run ? run_speed_ : walk_speed_;
  // Turning clockwise seen from above is a negative rotation about +Y.
  const float turn_rate = -axis(input.turn) * turn_speed_;
  glm::vec2 move(axis(input.forward), axis(input.strafe));
  const float len = glm::length(move);
  if (len > 1.0f) move /= len;  // diagonal input is not faster
  // Constant input over the step moves the target along a circular arc; its displacement is the
  // chord: dt * sinc(w dt / 2) along the heading at mid-step. Exact, so the target's path does not
  // depend on the step size.
  const float half_turn = 0.5f * turn_rate * dt;
  const float sinc = std::abs(half_turn) < 1e-4f ? 1.0f - half_turn * half_turn / 6.0f
                                                 : std::sin(half_turn) / half_turn;
  const glm::vec3 forward = forward_from_yaw(target_yaw_ + half_turn);
  const glm::vec3 right(-forward.z, 0.0f, forward.x);  // forward rotated -90 degrees about +Y
  target_position_ += (forward * move.x + right * move.y) * (speed * dt * sinc);
  target_yaw_ += turn_rate * dt;
}

void SpiderController::set_speeds(const SpiderConfig& config) {
  walk_speed_ = config.walk_speed;
  run_speed_ = config.run_speed;
  turn_speed_ = config.turn_speed;
}

void SpiderController::set_target(const glm::vec3& position, float yaw) {
  const bool finite_position = core::is_finite(position), finite_yaw = std::isfinite(yaw);
  if (finite_position) target_position_ = position;
  if (finite_yaw) target_yaw_ = yaw;
  if (finite_position || finite_yaw) ++target_revision_;
}

void SpiderController::reset(const glm::vec3& position, float yaw) {
  if (core::is_finite(position)) target_position_ = position;
  if (std::isfinite(yaw)) target_yaw_ = yaw;
  planar_.reset(glm::vec2(target_position_.x, target_position_.z));
}

void SpiderController::update(float dt) {
  planar_.update(dt, glm::vec2(target_position_.x, target_position_.z));
}

}  // namespace skitter::anim
