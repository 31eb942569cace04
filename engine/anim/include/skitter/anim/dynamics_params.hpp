#pragma once
/// @file
/// The designer's parameters of a second-order dynamics system (the seed thesis, section 3)
///
///   y + k1*y' + k2*y'' = x + k3*x'
///
/// x is the input (a target), y the output that follows it. f, zeta and r are what a designer
/// tunes; k1, k2 and k3 follow from them.

#include <string>

#include "skitter/anim/error.hpp"

namespace skitter::anim {

/// A designer's second-order dynamics parameters: frequency f, damping zeta, response r.
struct DynamicsParams {
  float frequency_hz = 0.5f;  ///< f: natural frequency, how fast y responds (Hz, > 0)
  float damping = 0.5f;       ///< zeta: 0 undamped, < 1 rings, 1 critical, > 1 sluggish (>= 0)
  float response = 1.0f;      ///< r: 0 eases in, 1 follows at once, > 1 anticipates, < 0 winds up

  /// k1 = zeta / (pi*f), k2 = 1 / (2*pi*f)^2, k3 = r*zeta / (2*pi*f), computed in double.
  double k1() const;
  double k2() const;
  double k3() const;

  /// f finite and > 0, zeta finite and >= 0, r finite. Allocates nothing.
  bool valid() const;
  /// An empty string when valid, otherwise what is wrong (names the field and its value).
  std::string invalid_reason() const;
  /// Throws anim::Error with invalid_reason() when not valid.
  void validate() const;
};

enum class DynamicsMethod {
  kExact,  ///< matrix exponential, exact for input linear between steps; the default
  kSeed,   ///< the thesis's semi-implicit Euler, as written there; kept for comparison
};

const char* to_string(DynamicsMethod method);

}  // namespace skitter::anim
