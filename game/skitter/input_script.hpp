#pragma once
// Timed key and mouse events that replay a play session, for headless runs and windowed tests.
//
// Format: one event per line, `TIME EVENT [ARGS]`, TIME in seconds from the start and never
// decreasing; `#` starts a comment; blank lines are ignored.
//
//   0.0   down W          hold a key (W A S D Q E Shift F1 F2 Esc)
//   2.5   up W            release it
//   3.0   tap F2          press and release (toggles)
//   4.0   drag 120 -30    orbit the camera, as a mouse drag of dx dy pixels
//   5.0   wheel 2         zoom the camera, in wheel notches (positive zooms in)
//   9.0   quit            end the run
//
// A malformed line is rejected with one error naming the file, the line and what is wrong.

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace skitter::game {

enum class Key : std::uint8_t { kW, kA, kS, kD, kQ, kE, kShift, kF1, kF2, kEscape, kCount };

// "W", "Shift", "F1", "Esc", ...; throws std::invalid_argument for an unknown name.
Key key_from_name(std::string_view name);
const char* key_name(Key key);

enum class InputEventType : std::uint8_t { kKeyDown, kKeyUp, kKeyTap, kDrag, kWheel, kQuit };

struct InputEvent {
  double time = 0.0;
  InputEventType type = InputEventType::kQuit;
  Key key = Key::kW;           // for key events
  float dx = 0.0f, dy = 0.0f;  // drag pixels, or dy = wheel notches
};

struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses a script's text; `source` names it in errors ("FILE:LINE: reason").
std::vector<InputEvent> parse_input_script(std::string_view text, const std::string& source);
// Reads and parses a script file (at most 1 MiB).
std::vector<InputEvent> load_input_script(const std::filesystem::path& path);

// Hands out the events due by a given time, in order.
class InputScriptPlayer {
 public:
  explicit InputScriptPlayer(std::vector<InputEvent> events) : events_(std::move(events)) {}
  // The events with time <= now not handed out before.
  std::span<const InputEvent> due(double now);
  bool finished() const { return next_ >= events_.size(); }

 private:
  std::vector<InputEvent> events_;
  std::size_t next_ = 0;
};

}  // namespace skitter::game
