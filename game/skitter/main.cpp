// skitter: the game. A robot spider the player steers over uneven ground, in a window or headless.
//   skitter [--headless] [--frames N] [--size WxH] [--out-dir DIR] [--video FILE.mp4|.webm]
//           [--discard] [--demo] [--script FILE] [--legs N] [--seed K] [--validate] [--overlay]
//           [--assets DIR]
//           [--model FILE.glb] [--creature FILE] [--crowd N] [--threads T] [--help]
// With no display and no flags it says so and renders the demo headless.

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "game_app.hpp"
#include "game_options.hpp"
#include "game_session.hpp"
#include "input_script.hpp"
#include "skitter/anim/creature_file.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/cli/args.hpp"
#include "skitter/cli/exit_codes.hpp"
#include "skitter/cli/renderer_asan_options.hpp"
#include "skitter/cli/tool.hpp"
#include "skitter/core/atomic_file.hpp"
#include "skitter/rig/rig_bind_error.hpp"

namespace {

constexpr const char* kUsage =
    "usage: skitter [--headless] [--frames N] [--size WxH] [--out-dir DIR]\n"
    "               [--video FILE.mp4|.webm] [--discard] [--demo] [--script FILE]\n"
    "               [--legs 4|6|8] [--seed K] [--validate] [--overlay] [--assets DIR]\n"
    "               [--model FILE.glb] [--creature FILE] [--crowd 0..4096] [--threads T]\n"
    "               [--shadows on|off] [--help]\n";

bool have_display() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wayland && *wayland);
}

int run(int argc, char** argv) {
  using namespace skitter::game;
  using namespace skitter::cli;
  const std::vector<std::string> args(argv + 1, argv + argc);
  GameOptions options;
  try {
    options = parse_game_options(args);
  } catch (const UsageError& e) {
    std::cerr << "skitter: " << e.what() << "\n" << kUsage;
    return kExitUsage;
  }
  if (options.help) {
    std::cout << kUsage;
    return kExitOk;
  }
  try {
    const std::filesystem::path assets = options.asset_dir.value_or(default_asset_dir());
    if (!options.headless && !have_display()) {
      if (!args.empty()) {
        std::cerr
            << "skitter: no display (neither DISPLAY nor WAYLAND_DISPLAY is set); use --headless\n";
        return kExitNoDevice;
      }
      options.headless = true;
      options.demo = true;
      std::cout << "skitter: no display found (DISPLAY is not set): rendering the demo headless to "
                << std::filesystem::absolute(options.out_dir).string() << "\n";
    }
    return options.headless ? run_headless(options, assets) : run_windowed(options, assets);
  } catch (const ScriptError& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const AssetError& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const skitter::anim::CreatureFileError& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const skitter::rig::RigBindError& e) {  // "MODEL: cannot bind a creature: ..."
    std::cerr << "skitter: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const skitter::assets::LoadError& e) {  // the --model file
    std::cerr << "skitter: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const skitter::core::WriteError& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return kExitWriteFailed;
  } catch (const std::exception& e) {
    std::cerr << "skitter: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  skitter::cli::start_tool();
  const int code = run(argc, argv);
  return skitter::cli::finish_stdout("skitter", code);
}
