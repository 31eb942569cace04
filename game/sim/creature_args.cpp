#include "creature_args.hpp"

#include "skitter/anim/creature_file.hpp"

namespace skitter::sim {

anim::CreatureHandle creature_from_args(const cli::Args& cli) {
  if (cli.has("creature")) {
    if (cli.has("legs")) throw cli::UsageError("give --legs or --creature, not both");
    return anim::load_creature_file(cli.required_text("creature"));
  }
  const long long legs = cli.integer("legs", 4, 4, 8);
  if (legs != 4 && legs != 6 && legs != 8) {
    throw cli::UsageError(
        "--legs must be 4, 6 or 8 (the built-in spider; use --creature for others)");
  }
  return anim::make_creature(anim::default_spider_config(static_cast<int>(legs)),
                             "spider" + std::to_string(legs));
}

}  // namespace skitter::sim
