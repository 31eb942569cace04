// The creature a bound rig walks as: legs from the bind pose, the spider's settings scaled to the
// leg length, and creature files that name joints and override derived values.

#include "skitter/rig/rig_creature.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "skitter/anim/creature_file.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/rig/rig_bind_error.hpp"

namespace skitter::rig {
namespace {

const std::filesystem::path kRigsDir = SKITTER_RIGS_DIR;

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("skitter_rig_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(RigCreature, BuiltInLegLengthIsTheSpidersReach) {
  EXPECT_FLOAT_EQ(kBuiltInLegLength, anim::default_spider_config(4).legs[0].reach());
}

TEST(RigCreature, SettingsScaleWithTheLegLength) {
  const RigCreature c = bind_creature(assets::load_gltf(kRigsDir / "hexapod_cm.glb"));
  const anim::SpiderConfig& cfg = c.creature->config;
  const anim::SpiderConfig spider = anim::default_spider_config(4);
  const float s = c.rig.leg_length_mean / 0.76f;
  EXPECT_EQ(cfg.leg_count, 6);
  // The threshold is the spider's scaled, or less where the legs have less room to step.
  EXPECT_LE(cfg.step.threshold, 0.22f * s * 1.000001f);
  EXPECT_GE(cfg.step.threshold, 0.5f * 0.22f * s);
  EXPECT_FLOAT_EQ(cfg.step.cast_down, 0.9f * s);
  EXPECT_FLOAT_EQ(cfg.walk_speed, 0.8f * s);
  EXPECT_FLOAT_EQ(cfg.run_speed, 1.6f * s);
  EXPECT_FLOAT_EQ(cfg.step.duration, spider.step.duration);  // times are kept
  EXPECT_FLOAT_EQ(cfg.turn_speed, spider.turn_speed);
  EXPECT_LE(cfg.rest_height, c.rig.rest_height);
  EXPECT_GE(cfg.rest_height, 0.5f * c.rig.rest_height);
  EXPECT_EQ(c.creature->rig.body_joint, "Thorax");
  EXPECT_EQ(c.creature->rig.leg_joints.size(), 6u);
}

TEST(RigCreature, CreatureFileNamesJointsAndOverridesDerivedValues) {
  const auto file = write_file("override.json", R"({
    "format": "skitter-creature", "version": 1, "name": "hind-walker",
    "speeds": {"walk": 0.05},
    "step": {"height": 0.01},
    "rig": {"body": "Thorax", "legs": [["LegHind.L*"], ["LegHind.R*"]]}
  })");
  const RigCreature c = bind_creature(assets::load_gltf(kRigsDir / "hexapod_cm.glb"), file);
  const anim::SpiderConfig& cfg = c.creature->config;
  EXPECT_EQ(c.creature->name, "hind-walker");
  EXPECT_EQ(cfg.leg_count, 2);
  EXPECT_FLOAT_EQ(cfg.walk_speed, 0.05f);
  EXPECT_FLOAT_EQ(cfg.step.height, 0.01f);
  EXPECT_LE(cfg.step.threshold, 0.22f * c.rig.leg_length_mean / 0.76f * 1.000001f);  // derived
  EXPECT_EQ(c.creature->rig.leg_joints[0],
            (std::vector<std::string>{"LegHind.L", "LegHind.L.001", "LegHind.L.002"}));
}

TEST(RigCreature, CreatureFileErrorsNameTheFile) {
  const auto file = write_file("bad.json", R"({"format": "skitter-creature", "version": 1,
    "step": {"treshold": 0.1}})");
  EXPECT_THROW(bind_creature(assets::load_gltf(kRigsDir / "octopod_ik.glb"), file),
               anim::CreatureFileError);
  const auto syntax = write_file("syntax.json", R"({"format": )");
  EXPECT_THROW(bind_creature(assets::load_gltf(kRigsDir / "octopod_ik.glb"), syntax),
               anim::CreatureFileError);
}

TEST(RigCreature, ModelNamedInACreatureFileIsRelativeToItsFolder) {
  const auto none = write_file("no_model.json", R"({"format": "skitter-creature", "version": 1})");
  EXPECT_EQ(model_named_in(none), std::nullopt);
  const auto empty = write_file("empty_model.json", R"({"rig": {"model": ""}})");
  EXPECT_EQ(model_named_in(empty), std::nullopt);
  const auto relative = write_file("relative_model.json", R"({"rig": {"model": "rigs/fox.glb"}})");
  EXPECT_EQ(model_named_in(relative), relative.parent_path() / "rigs/fox.glb");
  const auto absolute = write_file("absolute_model.json", R"({"rig": {"model": "/srv/fox.glb"}})");
  EXPECT_EQ(model_named_in(absolute), std::filesystem::path("/srv/fox.glb"));
  const auto number = write_file("number_model.json", R"({"rig": {"model": 3}})");
  try {
    (void)model_named_in(number);
    ADD_FAILURE() << "expected CreatureFileError";
  } catch (const anim::CreatureFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/rig/model: must be a string"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)model_named_in(write_file("syntax2.json", "{")), anim::CreatureFileError);
  EXPECT_THROW((void)model_named_in("/nonexistent/creature.json"), anim::CreatureFileError);
}

}  // namespace
}  // namespace skitter::rig
