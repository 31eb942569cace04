// `skitter-sim walk --model`: each Blender rig and Fox.glb walk the hills on their solved legs,
// with the issue's bars relative to their mean leg length, and models that cannot be bound exit 3.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_runner.hpp"

namespace {

using skitter::sim::testing::json_field;
using skitter::sim::testing::run_sim;
using skitter::sim::testing::RunResult;
using skitter::sim::testing::temp_path;

const std::string kRigs = SKITTER_RIGS_DIR;
const std::string kFox = std::string(SKITTER_SHARED_DIR) + "/testdata/models/Fox.glb";

double number(const std::string& json, const std::string& key) {
  const std::string text = json_field(json, key);
  EXPECT_FALSE(text.empty()) << "missing " << key << " in " << json;
  return std::strtod(text.c_str(), nullptr);
}

struct ModelCase {
  std::string file;
  int legs;
  std::string joints_per_leg;
  std::string body_joint;
};

void PrintTo(const ModelCase& c, std::ostream* os) {
  *os << c.file;
}

class WalkModel : public ::testing::TestWithParam<ModelCase> {};

TEST_P(WalkModel, WalksTheHillsWithinTheBars) {
  const ModelCase c = GetParam();
  for (const char* path : {"line", "circle"}) {
    const RunResult r = run_sim("walk --model " + c.file + " --terrain hills --path " + path +
                                " --seconds 40 --hz 60 --seed 3 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json_field(r.out, "nan"), "false");
    EXPECT_NE(r.out.find("\"rig\": {\"legs\": " + std::to_string(c.legs) +
                         ", \"joints_per_leg\": [" + c.joints_per_leg + "]"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(json_field(r.out, "body_joint"), "\"" + c.body_joint + "\"");
    const double leg = number(r.out, "leg_length_mean");
    ASSERT_GT(leg, 0.0);
    EXPECT_EQ(json_field(r.out, "course_finished"), "true") << path << ": " << r.out;
    EXPECT_LE(number(r.out, "max_planted_slide"), 0.01 * leg) << path << ": " << r.out;
    // The mesh's foot tips too, skinned from the retargeted joints.
    EXPECT_LE(number(r.out, "max_skinned_planted_slide"), 0.01 * leg) << path << ": " << r.out;
    EXPECT_EQ(number(r.out, "adjacent_swing_overlaps"), 0.0) << path << ": " << r.out;
    EXPECT_LE(number(r.out, "foot_penetration_max"), 0.02 * leg) << path << ": " << r.out;
    // ...and the mesh's feet stand on the ground, not in it (Fox's front paws hang 0.17 m below
    // their leaf joints, the wrists, and sank that deep before tip_clearance held the wrists up).
    EXPECT_LE(number(r.out, "max_skinned_foot_penetration"), 0.02 * leg) << path << ": " << r.out;
    EXPECT_GT(number(r.out, "leg_steps"), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Models, WalkModel,
    ::testing::Values(ModelCase{kRigs + "/hexapod_cm.glb", 6, "3, 3, 3, 3, 3, 3", "Thorax"},
                      ModelCase{kRigs + "/quadruped_tail.glb", 4, "4, 4, 4, 4", "body"},
                      ModelCase{kRigs + "/octopod_ik.glb", 8, "4, 4, 4, 4, 4, 4, 4, 4", "body"},
                      ModelCase{kFox, 4, "3, 3, 4, 4", "b_Hip"}));

TEST(WalkModel, ExplainSaysWhatWasBound) {
  const RunResult r = run_sim("walk --model " + kRigs +
                              "/octopod_ik.glb --terrain flat --path line --seconds 1 --explain");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("body joint: body"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("L1_femur, L1_tibia, L1_tarsus, L1_tip"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ignored (no vertex weighted to them): root, IK_L1"), std::string::npos);
}

TEST(WalkModel, TheCourseScalesWithTheCreature) {
  // The hexapod's legs are about a quarter of the spider's: its line is as much shorter, so after
  // the same time it stands at the same fraction of its course.
  const RunResult r = run_sim("walk --model " + kRigs +
                              "/hexapod_cm.glb --terrain flat --path line --seconds 5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double scale = number(r.out, "leg_length_mean") / 0.76;
  const std::string body = json_field(r.out, "final_body");
  const double x = std::strtod(body.c_str() + 1, nullptr);
  // Target at -12 s + 0.8 s * 5 s; the body trails by the ramp lag 0.8 s / (2 pi).
  EXPECT_NEAR(x, scale * (-12.0 + 4.0 - 0.8 / (2 * 3.14159265358979)), 0.05 * scale);
}

// A copy of a GLB whose node `node` has its scale multiplied by `factor` (the JSON chunk rewritten,
// the binary chunk kept): the same creature at another size, as a file any tool would write.
std::string scaled_glb(const std::string& source, const std::string& node, double factor,
                       const std::string& out) {
  std::ifstream in(source, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  std::uint32_t json_length = 0;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  nlohmann::json doc = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
  bool found = false;
  for (auto& n : doc["nodes"]) {
    if (n.value("name", "") != node) continue;
    for (auto& v : n["scale"]) v = v.get<double>() * factor;
    found = true;
  }
  EXPECT_TRUE(found) << node;
  std::string json = doc.dump();
  while (json.size() % 4 != 0) json += ' ';
  const std::vector<char> rest(bytes.begin() + 20 + json_length, bytes.end());
  const auto new_json_length = static_cast<std::uint32_t>(json.size());
  const auto total = static_cast<std::uint32_t>(20 + json.size() + rest.size());
  std::ofstream o(out, std::ios::binary);
  o.write(bytes.data(), 8);  // magic, version
  o.write(reinterpret_cast<const char*>(&total), 4);
  o.write(reinterpret_cast<const char*>(&new_json_length), 4);
  o.write(bytes.data() + 16, 4);  // "JSON"
  o.write(json.data(), static_cast<std::streamsize>(json.size()));
  o.write(rest.data(), static_cast<std::streamsize>(rest.size()));
  return out;
}

// The issue's two examples: the hexapod scaled to 5 cm and to 2 m legs walks its course over the
// (unscaled) hills within the bars relative to its own leg length. The 2 m one's course is 63 m
// long, so the hills grow to hold it (its rear feet used to start off the 64 m square).
TEST(WalkModel, FiveCentimetreAndTwoMetreCreaturesWalkTheirCourse) {
  for (const double target_leg : {0.05, 2.0}) {
    const double factor = target_leg / 0.196;  // the hexapod's mean leg length
    const std::string file = scaled_glb(
        kRigs + "/hexapod_cm.glb", "HexapodArmature", factor,
        temp_path("hexapod_" + std::to_string(static_cast<int>(target_leg * 100)) + "cm.glb"));
    const RunResult r =
        run_sim("walk --model " + file +
                " --terrain hills --path line --seconds 40 --hz 60 --seed 3 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const double leg = number(r.out, "leg_length_mean");
    EXPECT_NEAR(leg, target_leg, 0.02 * target_leg);
    EXPECT_EQ(json_field(r.out, "course_finished"), "true") << target_leg << ": " << r.out;
    EXPECT_LE(number(r.out, "max_planted_slide"), 0.01 * leg) << target_leg << ": " << r.out;
    EXPECT_LE(number(r.out, "max_skinned_planted_slide"), 0.01 * leg) << r.out;
    EXPECT_EQ(number(r.out, "adjacent_swing_overlaps"), 0.0) << r.out;
    EXPECT_LE(number(r.out, "foot_penetration_max"), 0.02 * leg) << r.out;
    std::filesystem::remove(file);
  }
}

TEST(WalkModel, ModelsThatCannotBeBoundExit3) {
  // A missing file (the loader's error) and a glTF with no skin (the fuzz seed triangle).
  const RunResult missing = run_sim("walk --model /nonexistent.glb --seconds 1 --json");
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
  const std::string triangle =
      std::string(SKITTER_SOURCE_DIR) + "/tests/assets/fuzz/seeds/triangle.gltf";
  const RunResult unskinned = run_sim("walk --model " + triangle + " --seconds 1 --json");
  EXPECT_EQ(unskinned.exit_code, 3) << unskinned.err;
  EXPECT_NE(unskinned.err.find("triangle.gltf: cannot bind a creature: no skin"), std::string::npos)
      << unskinned.err;
  EXPECT_TRUE(unskinned.out.empty());
}

// A creature file's rig.model, relative to the file, names the model when --model does not; its
// other keys are merged over the derived creature as with --model.
TEST(WalkModel, ACreatureFileNamesItsModel) {
  const std::filesystem::path dir = temp_path("named_model");
  std::filesystem::create_directories(dir / "rigs");
  std::filesystem::copy_file(kRigs + "/octopod_ik.glb", dir / "rigs/octopod.glb",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "octopod.json") << R"({"rig": {"model": "rigs/octopod.glb"}})";
  const RunResult named = run_sim("walk --creature " + (dir / "octopod.json").string() +
                                  " --terrain flat --path line --seconds 2 --json");
  ASSERT_EQ(named.exit_code, 0) << named.err;
  const RunResult direct = run_sim("walk --model " + kRigs +
                                   "/octopod_ik.glb --terrain flat --path line --seconds 2 --json");
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  EXPECT_EQ(json_field(named.out, "legs"), "8");
  EXPECT_EQ(json_field(named.out, "state_hash"), json_field(direct.out, "state_hash"));
  // A model that is not there is the loader's error, exit 3.
  std::ofstream(dir / "missing.json") << R"({"rig": {"model": "rigs/none.glb"}})";
  const RunResult missing = run_sim("walk --creature " + (dir / "missing.json").string() +
                                    " --terrain flat --path line --seconds 2 --json");
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
  EXPECT_NE(missing.err.find("none.glb"), std::string::npos) << missing.err;
  std::filesystem::remove_all(dir);
}

TEST(WalkModel, BadCombinationsAreUsageErrors) {
  EXPECT_EQ(run_sim("walk --model " + kFox + " --legs 6 --seconds 1").exit_code, 2);
  EXPECT_EQ(run_sim("walk --model " + kFox + " --path demo --seconds 1").exit_code, 2);
  EXPECT_EQ(run_sim("walk --legs 4 --explain --seconds 1").exit_code, 2);
  EXPECT_EQ(run_sim("walk --legs 4 --seconds 1 --export-gltf " + temp_path("x.glb")).exit_code, 2);
}

TEST(WalkModel, ExportGltfBakesAWalkThatSkitterViewPlays) {
  const std::string out = temp_path("fox_walk.glb");
  std::filesystem::remove(out);
  const RunResult r = run_sim("walk --model " + kFox +
                              " --terrain hills --path circle --seconds 3 --hz 60 --seed 3 --json "
                              "--export-gltf '" +
                              out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::is_regular_file(out));
  if (!SKITTER_VIEW_BUILT) GTEST_SKIP() << "skitter-view is not built (no graphics modules)";
  // skitter-view plays the first clip, which is the bake's skitter_walk.
  const std::string png = temp_path("fox_walk.png");
  std::filesystem::remove(png);
  const RunResult view = skitter::testing::run_tool(
      "skitter-view", "'" + out + "' --time 1.0 --size 96x64 --out '" + png + "'");
  EXPECT_EQ(view.exit_code, 0) << view.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(png));
  std::filesystem::remove(out);
  std::filesystem::remove(png);
}

TEST(WalkModel, AnUnwritableBakeExits1BeforeWalking) {
  const RunResult r = run_sim("walk --model " + kFox +
                              " --seconds 1 --json --export-gltf /nonexistent/dir/out.glb");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot write /nonexistent/dir/out.glb"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
