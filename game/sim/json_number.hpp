#pragma once
// Numbers in skitter-sim's JSON output: 9 significant digits, null for NaN and infinities.

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace skitter::sim {

inline std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s << std::setprecision(9) << v;
  return s.str();
}

}  // namespace skitter::sim
