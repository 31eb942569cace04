#pragma once
/// @file
/// A 64-bit FNV-1a digest for fingerprinting simulation state: equal inputs give equal digests on
/// one machine, which is what the determinism checks compare.

#include <cstdint>
#include <span>
#include <string>

namespace skitter::core {

/// FNV-1a 64-bit digest of simulation state, fed field by field.
class StateHash {
 public:
  void add_bytes(std::span<const std::byte> bytes);
  void add(float v);
  void add(double v);
  void add(std::uint64_t v);
  std::uint64_t value() const { return state_; }
  /// 16 lowercase hex digits.
  std::string hex() const;

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ull;
};

}  // namespace skitter::core
