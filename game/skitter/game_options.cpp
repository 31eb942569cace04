#include "game_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace skitter::game {

namespace {

long long parse_integer(const std::string& option, const std::string& text, long long lo,
                        long long hi) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi) {
    throw OptionsError(option + ": '" + text + "' is not a whole number in " + std::to_string(lo) +
                       ".." + std::to_string(hi));
  }
  return v;
}

}  // namespace

GameOptions parse_game_options(const std::vector<std::string>& args) {
  GameOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw OptionsError(a + " needs a value");
      return args[++i];
    };
    if (a == "--headless") {
      o.headless = true;
    } else if (a == "--frames") {
      o.frames = static_cast<int>(parse_integer(a, value(), 1, 1000000));
    } else if (a == "--size") {
      const std::string& v = value();
      unsigned w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(v.c_str(), "%ux%u%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 ||
          h > 8192) {
        throw OptionsError("--size: '" + v + "' is not WxH with both in 16..8192");
      }
      o.width = w;
      o.height = h;
    } else if (a == "--out-dir") {
      o.out_dir = value();
    } else if (a == "--demo") {
      o.demo = true;
    } else if (a == "--script") {
      o.script = value();
    } else if (a == "--legs") {
      const long long legs = parse_integer(a, value(), 4, 8);
      if (legs % 2 != 0) throw OptionsError("--legs must be 4, 6 or 8");
      o.legs = static_cast<int>(legs);
    } else if (a == "--seed") {
      o.seed = static_cast<std::uint64_t>(parse_integer(a, value(), 0, 1ll << 53));
    } else if (a == "--validate") {
      o.validate = true;
    } else if (a == "--overlay") {
      o.overlay = true;
    } else if (a == "--assets") {
      o.asset_dir = value();
    } else if (a == "--creature") {
      const std::string& v = value();
      if (v.empty()) throw OptionsError("--creature needs a file");
      o.creature = v;
    } else if (a == "--crowd") {
      o.crowd = static_cast<int>(parse_integer(a, value(), 0, 4096));
    } else if (a == "--threads") {
      o.threads = static_cast<int>(parse_integer(a, value(), 0, 256));
    } else {
      throw OptionsError("unknown argument '" + a + "'");
    }
  }
  if (o.demo && o.script) throw OptionsError("--demo and --script exclude each other");
  return o;
}

}  // namespace skitter::game
