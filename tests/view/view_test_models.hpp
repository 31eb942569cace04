#pragma once
// The real models the skitter-view tests open (../shared/testdata/models), as shell arguments.

#include <string>

namespace skitter::testing {

// The model file `name` of the shared test data, single-quoted for a command line.
inline std::string model_argument(const char* name) {
  return "'" + std::string(SKITTER_SHARED_DIR) + "/testdata/models/" + name + "'";
}

}  // namespace skitter::testing
