#pragma once
// The command line of `skitter`:
//   skitter [--headless] [--frames N] [--size WxH] [--out-dir DIR] [--video FILE.mp4|.webm]
//           [--discard] [--demo] [--script FILE] [--legs N] [--seed K] [--validate] [--overlay]
//           [--assets DIR]
//           [--model FILE.glb] [--creature FILE] [--crowd N] [--threads T] [--shadows on|off]
//           [--help]

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace skitter::game {

struct GameOptions {
  bool help = false;  // --help: print the usage, nothing else
  bool headless = false;
  std::optional<int> frames;  // headless: how many to render; windowed: quit after
  std::uint32_t width = 1280, height = 720;
  std::filesystem::path out_dir = "skitter-frames";
  bool write_pngs =
      true;  // headless: PNGs into out_dir (not with --video unless --out-dir is given)
  std::optional<std::filesystem::path> video;  // headless: the frames as a video too
  bool discard = false;                        // headless: render and read back, write nothing
  bool demo = false;
  std::optional<std::filesystem::path> script;
  int legs = 4;
  std::uint64_t seed = 1;
  bool validate = false;
  bool overlay = false;  // start with the F1 overlay shown
  std::optional<std::filesystem::path> asset_dir;
  std::optional<std::filesystem::path> model;     // a rigged glTF the player walks as
  std::optional<std::filesystem::path> creature;  // the player's creature file, watched for edits
  int crowd = 0;                                  // built-in spiders around the player, 0..4096
  int threads = 0;                                // locomotion worker threads, 0: the hardware's
  bool shadows = true;                            // the sun's shadows
};

// Throws cli::UsageError naming the bad argument.
GameOptions parse_game_options(const std::vector<std::string>& args);

inline constexpr int kDefaultHeadlessFrames = 240;
inline constexpr double kHeadlessFps = 30.0;

}  // namespace skitter::game
