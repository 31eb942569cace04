#pragma once
// The creature a skitter-sim command walks: `--creature FILE` (a creature file) or `--legs N`
// (the built-in spider with 4, 6 or 8 legs; 4 when neither is given).

#include "skitter/anim/creature.hpp"
#include "skitter/cli/args.hpp"

namespace skitter::sim {

// Throws cli::UsageError for bad or conflicting arguments and anim::CreatureFileError for a file
// that cannot be used.
anim::CreatureHandle creature_from_args(const cli::Args& cli);

}  // namespace skitter::sim
