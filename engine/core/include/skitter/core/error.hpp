#pragma once
/// @file
/// The root of Skitter's error types. Every module throws one type, derived from this one, at
/// construction, load and configuration time (see README, "Errors"); per-step code never throws.
/// Catch `core::Error` for "any Skitter error", or a module's own type for that module's.

#include <stdexcept>

namespace skitter::core {

/// An input (argument, file, setting) that cannot be used, or an environment that cannot give
/// what was asked for. what() says which and why. core's own calls throw it directly.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace skitter::core
