#include "skitter/core/state_hash.hpp"

#include <cstdio>
#include <cstring>

namespace skitter::core {

void StateHash::add_bytes(std::span<const std::byte> bytes) {
  for (const std::byte b : bytes) {
    state_ ^= static_cast<std::uint64_t>(b);
    state_ *= 0x100000001b3ull;
  }
}

void StateHash::add(float v) {
  if (v == 0.0f) v = 0.0f;  // -0 and +0 are the same state
  add_bytes(std::as_bytes(std::span<const float, 1>(&v, 1)));
}

void StateHash::add(double v) {
  if (v == 0.0) v = 0.0;
  add_bytes(std::as_bytes(std::span<const double, 1>(&v, 1)));
}

void StateHash::add(std::uint64_t v) {
  add_bytes(std::as_bytes(std::span<const std::uint64_t, 1>(&v, 1)));
}

std::string StateHash::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(state_));
  return buf;
}

}  // namespace skitter::core
