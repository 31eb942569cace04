// Temporary stand-in for the dynamics branch: the walk subcommand is written by the integrator,
// who replaces this file.

#include "cli_args.hpp"
#include "commands.hpp"

namespace skitter::sim {

int run_walk(const std::vector<std::string>&, std::ostream&) {
  throw CliError("walk is not built in this branch");
}

}  // namespace skitter::sim
