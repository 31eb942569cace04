#include "game_options.hpp"

#include <cctype>

#include "skitter/cli/args.hpp"
#include "skitter/cli/limits.hpp"
#include "skitter/core/worker_pool.hpp"

namespace skitter::game {

GameOptions parse_game_options(const std::vector<std::string>& args) {
  const cli::Args a(args,
                    {"frames", "size", "out-dir", "video", "script", "legs", "seed", "assets",
                     "model", "creature", "crowd", "threads", "shadows"},
                    {"headless", "demo", "validate", "overlay", "discard"});
  GameOptions o;
  if (a.help()) {
    o.help = true;
    return o;
  }
  o.headless = a.has("headless");
  if (a.has("frames")) o.frames = static_cast<int>(a.integer("frames", 0, 1, cli::kMaxFrames));
  const cli::ImageSize size = a.image_size("size", {o.width, o.height});
  o.width = size.width;
  o.height = size.height;
  if (a.has("out-dir")) o.out_dir = a.required_text("out-dir");
  o.discard = a.has("discard");
  if (a.has("video")) {
    o.video = a.required_text("video");
    // The same rule as video::codec_for, checked here so a wrong name is a usage error.
    std::string extension = o.video->extension().string();
    for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".mp4" && extension != ".webm")
      throw cli::UsageError("--video needs a .mp4 (H.264) or .webm (VP9) file name");
    if (o.width % 2 != 0 || o.height % 2 != 0)
      throw cli::UsageError("--video needs an even --size (4:2:0 chroma)");
  }
  if (o.discard && (o.video || a.has("out-dir")))
    throw cli::UsageError("--discard writes nothing: give it without --out-dir and --video");
  o.write_pngs = !o.discard && (!o.video || a.has("out-dir"));
  // Only headless runs write frames; asking for them means headless.
  if (o.discard || o.video) o.headless = true;
  o.demo = a.has("demo");
  if (a.has("script")) o.script = a.required_text("script");
  o.legs = static_cast<int>(a.integer("legs", o.legs, 4, 8));
  if (o.legs % 2 != 0) throw cli::UsageError("--legs must be 4, 6 or 8");
  o.seed = static_cast<std::uint64_t>(a.integer("seed", 1, 0, cli::kMaxSeed));
  o.validate = a.has("validate");
  o.overlay = a.has("overlay");
  if (a.has("assets")) o.asset_dir = a.required_text("assets");
  if (a.has("model")) {
    if (a.has("legs")) throw cli::UsageError("give --legs or --model, not both");
    o.model = a.required_text("model");
  }
  if (a.has("creature")) o.creature = a.required_text("creature");
  o.crowd = static_cast<int>(a.integer("crowd", 0, 0, 4096));
  o.threads = static_cast<int>(a.integer("threads", 0, 0, core::WorkerPool::kMaxThreads));
  o.shadows = a.choice("shadows", {"off", "on"}, 1) == 1;
  return o;
}

}  // namespace skitter::game
