#include "game_options.hpp"

#include <gtest/gtest.h>

#include "skitter/cli/args.hpp"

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

TEST(GameOptions, VideoAndDiscardChooseWhatIsWritten) {
  const GameOptions pngs = parse_game_options({"--headless"});
  EXPECT_TRUE(pngs.write_pngs);
  EXPECT_FALSE(pngs.video);
  EXPECT_FALSE(pngs.discard);
  const GameOptions video = parse_game_options({"--video", "run.MP4"});
  EXPECT_TRUE(video.headless);
  EXPECT_EQ(video.video, std::filesystem::path("run.MP4"));
  EXPECT_FALSE(video.write_pngs) << "a video alone writes no PNGs";
  const GameOptions both = parse_game_options({"--video", "run.webm", "--out-dir", "d"});
  EXPECT_TRUE(both.write_pngs);
  EXPECT_EQ(both.out_dir, "d");
  const GameOptions discard = parse_game_options({"--discard"});
  EXPECT_TRUE(discard.headless);
  EXPECT_TRUE(discard.discard);
  EXPECT_FALSE(discard.write_pngs);
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--video", "run.avi"},
                                             {"--video", "mp4"},
                                             {"--video", "run.mp4", "--size", "321x180"},
                                             {"--discard", "--out-dir", "d"},
                                             {"--discard", "--video", "run.mp4"}}) {
    EXPECT_THROW(parse_game_options(args), cli::UsageError) << args[0] << " " << args[1];
  }
}

TEST(GameOptions, ParsesCreatureCrowdAndThreads) {
  const GameOptions o =
      parse_game_options({"--creature", "c/starfish5.json", "--crowd", "16", "--threads", "3"});
  EXPECT_EQ(o.creature, std::filesystem::path("c/starfish5.json"));
  EXPECT_EQ(o.crowd, 16);
  EXPECT_EQ(o.threads, 3);
  const GameOptions d = parse_game_options({});
  EXPECT_FALSE(d.creature);
  EXPECT_EQ(d.crowd, 0);
  EXPECT_EQ(d.threads, 0);
  EXPECT_EQ(parse_game_options({"--crowd", "4096"}).crowd, 4096);
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--crowd", "4097"},
                                             {"--crowd", "-1"},
                                             {"--threads", "257"},
                                             {"--creature"},
                                             {"--creature", ""}}) {
    EXPECT_THROW(parse_game_options(args), cli::UsageError) << args[0];
  }
}

TEST(GameOptions, ShadowsOnByDefaultAndOnOrOff) {
  EXPECT_TRUE(parse_game_options({}).shadows);
  EXPECT_TRUE(parse_game_options({"--shadows", "on"}).shadows);
  EXPECT_FALSE(parse_game_options({"--shadows", "off"}).shadows);
  try {
    parse_game_options({"--shadows", "yes"});
    ADD_FAILURE() << "--shadows yes was accepted";
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--shadows"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("off or on"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_game_options({"--shadows"}), cli::UsageError);
}

TEST(GameOptions, ParsesAModelButNotWithLegs) {
  const GameOptions o = parse_game_options({"--model", "m/fox.glb", "--creature", "fox.json"});
  EXPECT_EQ(o.model, std::filesystem::path("m/fox.glb"));
  EXPECT_EQ(o.creature, std::filesystem::path("fox.json"));
  EXPECT_FALSE(parse_game_options({}).model);
  EXPECT_THROW(parse_game_options({"--model", "m/fox.glb", "--legs", "6"}), cli::UsageError);
  EXPECT_THROW(parse_game_options({"--model"}), cli::UsageError);
}

// With --demo the autopilot walks and a script's camera drags and zooms still apply (the
// climbing demo watched from the side, game/skitter/scripts/climb_view.script).
TEST(GameOptions, DemoTakesAScriptForTheCamera) {
  const GameOptions o = parse_game_options({"--demo", "--script", "s"});
  EXPECT_TRUE(o.demo);
  ASSERT_TRUE(o.script);
  EXPECT_EQ(*o.script, "s");
}

TEST(GameOptions, RejectsBadArgumentsNamingThem) {
  const std::vector<std::vector<std::string>> bad = {
      {"--frames", "0"}, {"--frames", "x"}, {"--size", "10x10"}, {"--size", "640"}, {"--legs", "5"},
      {"--legs", "10"},  {"--seed", "-1"},  {"--frames"},        {"--bogus"}};
  for (const auto& args : bad) {
    EXPECT_THROW(parse_game_options(args), cli::UsageError) << args[0];
  }
  try {
    parse_game_options({"--legs", "5"});
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--legs"), std::string::npos);
  }
}

}  // namespace
}  // namespace skitter::game
