#pragma once
// Runs the built skitter-sim binary as a user would, capturing stdout, stderr and the exit code,
// and reads fields of its JSON report.

#include <array>
#include <optional>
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

// The three numbers of "key": [x, y, z] in the report (final_body), or nullopt when absent.
inline std::optional<std::array<double, 3>> json_vec3(const std::string& json,
                                                      const std::string& key) {
  const std::regex pattern("\"" + key + "\": \\[([^,\\]]+), ([^,\\]]+), ([^,\\]]+)\\]");
  std::smatch m;
  if (!std::regex_search(json, m, pattern)) return std::nullopt;
  return std::array<double, 3>{std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
}

}  // namespace skitter::sim::testing
