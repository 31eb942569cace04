#pragma once
// The creature a skitter-sim command walks: `--creature FILE` (a creature file) or `--legs N`
// (the built-in spider with 4, 6 or 8 legs; 4 when neither is given).

#include "cli_args.hpp"
#include "skitter/anim/creature.hpp"

namespace skitter::sim {

// Throws CliError for bad or conflicting arguments and anim::CreatureFileError for a file that
// cannot be used.
anim::CreatureHandle creature_from_args(const CliArgs& cli);

}  // namespace skitter::sim
