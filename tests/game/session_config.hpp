#pragma once
// The game session config of the built-in spider, shared by the game's session tests.

#include <cstdint>
#include <filesystem>

#include "game_session.hpp"

namespace skitter::game::testing {

inline GameConfig spider_config(int legs, std::uint64_t seed, const std::filesystem::path& assets,
                                bool demo) {
  GameConfig c;
  c.legs = legs;
  c.seed = seed;
  c.asset_dir = assets;
  c.demo = demo;
  return c;
}

}  // namespace skitter::game::testing
