#pragma once
// The skitter-sim subcommands. Each takes the arguments after its name, writes its result to out,
// and returns the process exit code; bad arguments throw CliError.

#include <ostream>
#include <string>
#include <vector>

namespace skitter::sim {

int run_response(const std::vector<std::string>& args, std::ostream& out);
int run_walk(const std::vector<std::string>& args, std::ostream& out);
int run_crowd(const std::vector<std::string>& args, std::ostream& out);

}  // namespace skitter::sim
