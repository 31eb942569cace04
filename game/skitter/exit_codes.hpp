#pragma once
// The exit codes of every Skitter tool (skitter, skitter-sim, skitter-view), in one place.

namespace skitter::game {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the run failed (NaN state, a failed render or write)
inline constexpr int kExitUsage = 2;     // bad arguments
inline constexpr int kExitBadInput = 3;  // a file that cannot be used (asset, creature, script)

}  // namespace skitter::game
