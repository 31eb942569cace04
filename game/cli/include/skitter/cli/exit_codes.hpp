#pragma once
// The exit codes of every Skitter tool (skitter, skitter-sim, skitter-view, skitter-spider-gen).

namespace skitter::cli {

inline constexpr int kExitOk = 0;
// The run failed: an output could not be written ("cannot write FILE: reason"), the simulation
// went non-finite, or a render failed.
inline constexpr int kExitFailure = 1;
inline constexpr int kExitWriteFailed = kExitFailure;
inline constexpr int kExitUsage = 2;       // bad arguments (--help is not one: it exits 0)
inline constexpr int kExitBadInput = 3;    // a file that cannot be used (model, creature, script)
inline constexpr int kExitNoDevice = 4;    // no usable Vulkan device, or no display for a window
inline constexpr int kExitValidation = 5;  // --validate: the Vulkan layers reported problems

}  // namespace skitter::cli
