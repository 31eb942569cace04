#pragma once
/// @file
/// An entity is an index into the registry plus the generation that index had when the entity was
/// created: destroying an entity bumps the generation, so a stale handle never aliases a new one.

#include <compare>
#include <cstdint>
#include <functional>

namespace skitter::core {

/// A handle to an entity: registry index plus generation (see the file comment).
struct Entity {
  static constexpr std::uint32_t kInvalidIndex = 0xFFFFFFFFu;

  std::uint32_t index = kInvalidIndex;
  std::uint32_t generation = 0;

  constexpr bool is_null() const { return index == kInvalidIndex; }
  friend constexpr auto operator<=>(const Entity&, const Entity&) = default;
};

inline constexpr Entity kNullEntity{};

}  // namespace skitter::core

template <>
struct std::hash<skitter::core::Entity> {
  std::size_t operator()(const skitter::core::Entity& e) const noexcept {
    return std::hash<std::uint64_t>{}((std::uint64_t{e.generation} << 32) | e.index);
  }
};
