#include "input_script.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "skitter/core/quote.hpp"

namespace skitter::game {

namespace {

constexpr std::array<const char*, static_cast<std::size_t>(Key::kCount)> kKeyNames{
    "W", "A", "S", "D", "Q", "E", "Shift", "F1", "F2", "Esc"};

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

bool parse_double(std::string_view text, double& out) {
  // std::from_chars for double is in GCC 11+; it rejects "nan"/"inf" only by our finiteness check.
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out);
}

}  // namespace

Key key_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kKeyNames.size(); ++i) {
    if (name == kKeyNames[i]) return static_cast<Key>(i);
  }
  throw std::invalid_argument("unknown key " + core::quoted_excerpt(name) +
                              " (W A S D Q E Shift F1 F2 Esc)");
}

const char* key_name(Key key) {
  return kKeyNames[static_cast<std::size_t>(key)];
}

std::vector<InputEvent> parse_input_script(std::string_view text, const std::string& source) {
  std::vector<InputEvent> events;
  double last_time = 0.0;
  std::size_t line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const std::vector<std::string_view> words = split_words(line);
    if (words.empty()) continue;
    auto fail = [&](const std::string& why) -> void {
      throw ScriptError(source + ":" + std::to_string(line_number) + ": " + why);
    };
    InputEvent event;
    if (!parse_double(words[0], event.time) || event.time < 0.0) {
      fail(core::quoted_excerpt(words[0]) + " is not a time in seconds (a finite number >= 0)");
    }
    if (event.time < last_time) fail("time goes backwards");
    last_time = event.time;
    if (words.size() < 2) fail("missing event after the time");
    const std::string_view kind = words[1];
    auto expect_args = [&](std::size_t n) {
      if (words.size() != 2 + n) {
        fail(core::quoted_excerpt(kind) + " takes " + std::to_string(n) + " argument" +
             (n == 1 ? "" : "s"));
      }
    };
    auto number = [&](std::string_view w) {
      double v = 0.0;
      if (!parse_double(w, v) || std::abs(v) > 1e6)
        fail(core::quoted_excerpt(w) + " is not a number");
      return static_cast<float>(v);
    };
    if (kind == "down" || kind == "up" || kind == "tap") {
      expect_args(1);
      event.type = kind == "down" ? InputEventType::kKeyDown
                   : kind == "up" ? InputEventType::kKeyUp
                                  : InputEventType::kKeyTap;
      try {
        event.key = key_from_name(words[2]);
      } catch (const std::invalid_argument& e) {
        fail(e.what());
      }
    } else if (kind == "drag") {
      expect_args(2);
      event.type = InputEventType::kDrag;
      event.dx = number(words[2]);
      event.dy = number(words[3]);
    } else if (kind == "wheel") {
      expect_args(1);
      event.type = InputEventType::kWheel;
      event.dy = number(words[2]);
    } else if (kind == "quit") {
      expect_args(0);
      event.type = InputEventType::kQuit;
    } else {
      fail("unknown event " + core::quoted_excerpt(kind) + " (down, up, tap, drag, wheel, quit)");
    }
    events.push_back(event);
    if (end == text.size()) break;
  }
  return events;
}

std::vector<InputEvent> load_input_script(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw ScriptError(path.string() + ": cannot read the script (" + ec.message() + ")");
  if (size > (1u << 20)) throw ScriptError(path.string() + ": script is larger than 1 MiB");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw ScriptError(path.string() + ": cannot read the script");
  return parse_input_script(text.str(), path.string());
}

std::span<const InputEvent> InputScriptPlayer::due(double now) {
  const std::size_t first = next_;
  while (next_ < events_.size() && events_[next_].time <= now) ++next_;
  return std::span<const InputEvent>(events_).subspan(first, next_ - first);
}

}  // namespace skitter::game
