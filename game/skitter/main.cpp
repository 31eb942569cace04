// skitter: the game. A robot spider the player steers over uneven ground, in a window or headless.
//   skitter [--headless] [--frames N] [--size WxH] [--out-dir DIR] [--demo] [--script FILE]
//           [--legs N] [--seed K] [--validate] [--overlay] [--assets DIR]
//           [--creature FILE] [--crowd N] [--threads T]
// With no display and no flags it says so and renders the demo headless.

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "game_app.hpp"
#include "game_options.hpp"
#include "game_session.hpp"
#include "input_script.hpp"
#include "skitter/anim/creature_file.hpp"

namespace {

constexpr const char* kUsage =
    "usage: skitter [--headless] [--frames N] [--size WxH] [--out-dir DIR] [--demo] [--script "
    "FILE]\n"
    "               [--legs 4|6|8] [--seed K] [--validate] [--overlay] [--assets DIR]\n"
    "               [--creature FILE] [--crowd 0..4096] [--threads T]\n";

bool have_display() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wayland && *wayland);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace skitter::game;
  const std::vector<std::string> args(argv + 1, argv + argc);
  GameOptions options;
  try {
    options = parse_game_options(args);
  } catch (const OptionsError& e) {
    std::cerr << "skitter: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    const std::filesystem::path assets = options.asset_dir.value_or(default_asset_dir());
    if (!options.headless && !have_display()) {
      if (!args.empty()) {
        std::cerr
            << "skitter: no display (neither DISPLAY nor WAYLAND_DISPLAY is set); use --headless\n";
        return 4;
      }
      options.headless = true;
      options.demo = true;
      std::cout << "skitter: no display found (DISPLAY is not set): rendering the demo headless to "
                << std::filesystem::absolute(options.out_dir).string() << "\n";
    }
    return options.headless ? run_headless(options, assets) : run_windowed(options, assets);
  } catch (const ScriptError& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return 3;
  } catch (const AssetError& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const skitter::anim::CreatureFileError& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return 1;
  }
}
