#pragma once
// The two front ends of the game over one GameSession: headless (offscreen frames to PNG files
// plus a contact sheet, at a fixed 30 frames per simulated second, deterministic) and windowed
// (GLFW, real time, keyboard and mouse). Both return the process exit code.

#include <string>

#include "game_options.hpp"

namespace skitter::game {

// Exit codes below 128: 0 ok, 2 bad arguments, 3 a file could not be read, 4 no usable Vulkan or
// display, 5 validation reported warnings or errors, 1 anything else.
int run_headless(const GameOptions& options, const std::filesystem::path& asset_dir);
int run_windowed(const GameOptions& options, const std::filesystem::path& asset_dir);

// Where the spider glbs are when --assets is not given: SKITTER_ASSETS in the environment, else
// ../share/skitter/assets beside the executable (an install's layout; the build tree has a copy
// there too).
std::filesystem::path default_asset_dir();

}  // namespace skitter::game
