#include "game_options.hpp"

#include <gtest/gtest.h>

namespace skitter::game {
namespace {

TEST(GameOptions, ParsesEveryOption) {
  const GameOptions o = parse_game_options({"--headless", "--frames", "12", "--size", "320x200",
                                            "--out-dir", "d", "--demo", "--legs", "6", "--seed",
                                            "9", "--validate", "--overlay", "--assets", "a"});
  EXPECT_TRUE(o.headless);
  EXPECT_EQ(o.frames, 12);
  EXPECT_EQ(o.width, 320u);
  EXPECT_EQ(o.height, 200u);
  EXPECT_EQ(o.out_dir, "d");
  EXPECT_TRUE(o.demo);
  EXPECT_EQ(o.legs, 6);
  EXPECT_EQ(o.seed, 9u);
  EXPECT_TRUE(o.validate);
  EXPECT_TRUE(o.overlay);
  EXPECT_EQ(o.asset_dir, std::filesystem::path("a"));
}

TEST(GameOptions, RejectsBadArgumentsNamingThem) {
  const std::vector<std::vector<std::string>> bad = {
      {"--frames", "0"}, {"--frames", "x"},          {"--size", "10x10"}, {"--size", "640"},
      {"--legs", "5"},   {"--legs", "10"},           {"--seed", "-1"},    {"--frames"},
      {"--bogus"},       {"--demo", "--script", "s"}};
  for (const auto& args : bad) {
    EXPECT_THROW(parse_game_options(args), OptionsError) << args[0];
  }
  try {
    parse_game_options({"--legs", "5"});
  } catch (const OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("--legs"), std::string::npos);
  }
}

}  // namespace
}  // namespace skitter::game
