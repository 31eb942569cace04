#pragma once
/// @file
/// splitmix64: a tiny, well-mixed generator, so crowd layouts, wandering and generated test worlds
/// depend on the seed alone (the same sequence on every platform, unlike
/// std::uniform_real_distribution).

#include <cstdint>

namespace skitter::core {

struct SplitMix64 {
  std::uint64_t state;

  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// In [0, 1), 24 bits.
  float uniform() { return static_cast<float>(next() >> 40) / static_cast<float>(1ull << 24); }
  /// lo + (hi - lo) * uniform(): in [lo, hi), but for rounding at hi.
  float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
};

}  // namespace skitter::core
