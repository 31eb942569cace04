#pragma once
// Runs the built skitter-sim binary as a user would, capturing stdout, stderr and the exit code.

#include <string>

#include "process_runner.hpp"

namespace skitter::sim::testing {

using RunResult = skitter::testing::ProcessResult;
using skitter::testing::temp_path;

inline RunResult run_sim(const std::string& args) {
  return skitter::testing::run_tool("skitter-sim", args);
}

}  // namespace skitter::sim::testing
