#pragma once
// What the player is doing right now, whether the events come from a window or a script: held
// keys, toggles, and the camera's accumulated orbit and zoom since the last frame.

#include <array>

#include "input_script.hpp"
#include "skitter/anim/spider_controller.hpp"

namespace skitter::game {

class InputState {
 public:
  void apply(const InputEvent& event);
  void key_down(Key key);
  void key_up(Key key);

  bool held(Key key) const { return held_[static_cast<std::size_t>(key)]; }
  // WASD moves, Q/E turn, Shift runs.
  anim::SpiderInput spider_input() const;

  bool overlay_visible() const { return overlay_; }          // F1
  bool debug_lines_visible() const { return debug_lines_; }  // F2
  bool quit_requested() const { return quit_; }              // Esc or a script's quit
  void set_overlay_visible(bool visible) { overlay_ = visible; }
  void request_quit() { quit_ = true; }

  // Orbit (pixels of drag) and zoom (wheel notches) gathered since the last take.
  struct CameraDelta {
    float orbit_x = 0.0f, orbit_y = 0.0f, zoom = 0.0f;
  };
  void add_drag(float dx, float dy);
  void add_wheel(float notches);
  CameraDelta take_camera_delta();

 private:
  std::array<bool, static_cast<std::size_t>(Key::kCount)> held_{};
  bool overlay_ = false;
  bool debug_lines_ = false;
  bool quit_ = false;
  CameraDelta camera_{};
};

}  // namespace skitter::game
