#pragma once
// Runs the built skitter-sim binary as a user would, capturing stdout, stderr and the exit code,
// and reads fields of its JSON report.

#include <regex>
#include <string>

#include "process_runner.hpp"

namespace skitter::sim::testing {

using RunResult = skitter::testing::ProcessResult;
using skitter::testing::temp_path;

inline RunResult run_sim(const std::string& args) {
  return skitter::testing::run_tool("skitter-sim", args);
}

// The value of "key": in skitter-sim's flat, one-line JSON report, as text ("" when absent).
inline std::string json_field(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\": (\"[^\"]*\"|[^,}]+)");
  std::smatch m;
  if (!std::regex_search(json, m, pattern)) return "";
  return m[1].str();
}

}  // namespace skitter::sim::testing
