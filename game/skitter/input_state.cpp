#include "input_state.hpp"

#include <cmath>

namespace skitter::game {

void InputState::key_down(Key key) {
  const auto k = static_cast<std::size_t>(key);
  const bool was_held = held_[k];
  held_[k] = true;
  if (was_held) return;  // toggles fire on the press, not on key repeat
  if (key == Key::kF1) overlay_ = !overlay_;
  if (key == Key::kF2) debug_lines_ = !debug_lines_;
  if (key == Key::kEscape) quit_ = true;
}

void InputState::key_up(Key key) {
  held_[static_cast<std::size_t>(key)] = false;
}

void InputState::apply(const InputEvent& event) {
  switch (event.type) {
    case InputEventType::kKeyDown:
      key_down(event.key);
      break;
    case InputEventType::kKeyUp:
      key_up(event.key);
      break;
    case InputEventType::kKeyTap:
      key_down(event.key);
      key_up(event.key);
      break;
    case InputEventType::kDrag:
      add_drag(event.dx, event.dy);
      break;
    case InputEventType::kWheel:
      add_wheel(event.dy);
      break;
    case InputEventType::kQuit:
      quit_ = true;
      break;
  }
}

anim::SpiderInput InputState::spider_input() const {
  auto axis = [&](Key plus, Key minus) {
    return (held(plus) ? 1.0f : 0.0f) - (held(minus) ? 1.0f : 0.0f);
  };
  return anim::SpiderInput{axis(Key::kW, Key::kS), axis(Key::kD, Key::kA), axis(Key::kE, Key::kQ),
                           held(Key::kShift)};
}

void InputState::add_drag(float dx, float dy) {
  if (std::isfinite(dx)) camera_.orbit_x += dx;
  if (std::isfinite(dy)) camera_.orbit_y += dy;
}

void InputState::add_wheel(float notches) {
  if (std::isfinite(notches)) camera_.zoom += notches;
}

InputState::CameraDelta InputState::take_camera_delta() {
  const CameraDelta d = camera_;
  camera_ = {};
  return d;
}

}  // namespace skitter::game
