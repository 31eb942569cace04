#include "skitter/anim/creature_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace skitter::anim {
namespace {

namespace fs = std::filesystem;

const fs::path kCreaturesDir = SKITTER_CREATURES_DIR;

// Every field the simulation reads, compared exactly (legs and bones up to their counts).
void expect_same_config(const SpiderConfig& a, const SpiderConfig& b) {
  ASSERT_EQ(a.leg_count, b.leg_count);
  EXPECT_EQ(a.body_radius, b.body_radius);
  EXPECT_EQ(a.rest_height, b.rest_height);
  for (int i = 0; i < a.leg_count; ++i) {
    SCOPED_TRACE("leg " + std::to_string(i));
    const LegLayout& la = a.legs[static_cast<std::size_t>(i)];
    const LegLayout& lb = b.legs[static_cast<std::size_t>(i)];
    EXPECT_EQ(la.hip_local, lb.hip_local);
    EXPECT_EQ(la.home_local, lb.home_local);
    EXPECT_EQ(la.knee_direction, lb.knee_direction);
    EXPECT_EQ(la.coxa, lb.coxa);
    EXPECT_EQ(la.tip_clearance, lb.tip_clearance);
    ASSERT_EQ(la.bone_count, lb.bone_count);
    for (int k = 0; k < la.bone_count; ++k) {
      EXPECT_EQ(la.bone_lengths[static_cast<std::size_t>(k)],
                lb.bone_lengths[static_cast<std::size_t>(k)]);
    }
  }
  const auto same_dynamics = [](const DynamicsParams& x, const DynamicsParams& y) {
    EXPECT_EQ(x.frequency_hz, y.frequency_hz);
    EXPECT_EQ(x.damping, y.damping);
    EXPECT_EQ(x.response, y.response);
  };
  same_dynamics(a.position_dynamics, b.position_dynamics);
  same_dynamics(a.height_dynamics, b.height_dynamics);
  same_dynamics(a.orientation_dynamics, b.orientation_dynamics);
  EXPECT_EQ(a.step.threshold, b.step.threshold);
  EXPECT_EQ(a.step.height, b.step.height);
  EXPECT_EQ(a.step.duration, b.step.duration);
  EXPECT_EQ(a.step.min_duration, b.step.min_duration);
  EXPECT_EQ(a.step.speed_for_half_duration, b.step.speed_for_half_duration);
  EXPECT_EQ(a.step.lead_seconds, b.step.lead_seconds);
  EXPECT_EQ(a.step.lead_max_fraction, b.step.lead_max_fraction);
  EXPECT_EQ(a.step.overreach_fraction, b.step.overreach_fraction);
  EXPECT_EQ(a.step.cast_up, b.step.cast_up);
  EXPECT_EQ(a.step.cast_down, b.step.cast_down);
  EXPECT_EQ(a.gait.max_airborne_fraction, b.gait.max_airborne_fraction);
  EXPECT_EQ(a.gait.group_join_fraction, b.gait.group_join_fraction);
  EXPECT_EQ(a.gait.rest_tolerance, b.gait.rest_tolerance);
  EXPECT_EQ(a.gait.rest_speed, b.gait.rest_speed);
  EXPECT_EQ(a.gait.rest_angular_speed, b.gait.rest_angular_speed);
  EXPECT_EQ(a.walk_speed, b.walk_speed);
  EXPECT_EQ(a.run_speed, b.run_speed);
  EXPECT_EQ(a.turn_speed, b.turn_speed);
}

void expect_same_creature(const CreatureDefinition& a, const CreatureDefinition& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.rig.model, b.rig.model);
  EXPECT_EQ(a.rig.body_joint, b.rig.body_joint);
  EXPECT_EQ(a.rig.leg_joints, b.rig.leg_joints);
  expect_same_config(a.config, b.config);
}

CreatureHandle round_trip(const CreatureDefinition& creature) {
  return parse_creature_json(creature_to_json(creature), "round_trip.json");
}

std::string spider4_text() {
  return creature_to_json(*make_creature(default_spider_config(4), "spider4"));
}

// `text` with the n-th (0-based) occurrence of `from` replaced by `to`.
std::string replaced(std::string text, std::string_view from, std::string_view to, int n = 0) {
  std::size_t at = text.find(from);
  for (int i = 0; i < n && at != std::string::npos; ++i) at = text.find(from, at + 1);
  EXPECT_NE(at, std::string::npos) << "no occurrence " << n << " of " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Parses `text` as crab.json and expects exactly this key path and a reason containing `reason`.
void expect_error(const std::string& text, const std::string& key_path, const std::string& reason) {
  try {
    parse_creature_json(text, "crab.json");
    ADD_FAILURE() << "accepted; expected " << key_path << ": " << reason;
  } catch (const CreatureFileError& e) {
    EXPECT_EQ(e.file(), "crab.json");
    EXPECT_EQ(e.key_path(), key_path) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    const std::string prefix = key_path.empty() ? "crab.json: " : "crab.json: " + key_path + ": ";
    EXPECT_EQ(std::string(e.what()), prefix + e.reason());
  }
}

bool printable_ascii(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return static_cast<unsigned char>(c) >= 0x20 && c < 0x7f; });
}

// A file in a fresh temporary folder, removed with it.
class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("skitter_creature_file_test_" + unique())) {
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  static std::string unique() {
    return std::to_string(std::random_device{}()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
  }
  fs::path path_;
};

// --- Round trips ---

TEST(CreatureFile, BuiltInSpidersRoundTripExactly) {
  for (const int legs : {4, 6, 8}) {
    SCOPED_TRACE(legs);
    const CreatureHandle spider = make_creature(default_spider_config(legs), "spider");
    const CreatureHandle back = round_trip(*spider);
    expect_same_creature(*spider, *back);
    EXPECT_EQ(creature_to_json(*back), creature_to_json(*spider));
  }
}

TEST(CreatureFile, RoundTripKeepsEveryFieldNameAndRig) {
  SpiderConfig c = default_spider_config(6);
  c.legs[0].bone_count = 2;
  c.legs[0].bone_lengths = {0.31f, 0.43f, 0.0f, 0.0f, 0.0f};
  c.legs[0].coxa = false;
  c.legs[1].bone_count = 5;
  c.legs[1].bone_lengths = {0.05f, 0.2f, 0.15f, 0.12f, 0.1f};
  c.legs[2].knee_direction = {0.1f, 0.7f, -0.3f};
  c.legs[3].tip_clearance = 0.0375f;
  c.body_radius = 0.2345678f;
  c.step.threshold = 0.2f + 1e-7f;
  c.step.lead_seconds = 0.0f;
  c.gait.max_airborne_fraction = 1.0f / 3.0f;
  c.position_dynamics.response = -0.75f;
  c.turn_speed = 0.0f;
  RigBinding rig{
      "spider.glb",
      "Body*",
      {{"hip_0", "knee_0", "foot_0"}, {"a"}, {"b"}, {"c"}, {"d"}, {"e", "f", "g", "h", "i", "j"}}};
  const CreatureHandle creature = make_creature(c, "odd \"one\" \\ \xc3\xa4", rig);
  const CreatureHandle back = round_trip(*creature);
  expect_same_creature(*creature, *back);
  EXPECT_EQ(creature_to_json(*back), creature_to_json(*creature));
}

TEST(CreatureFile, RoundTripIsExactForRandomFloats) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> any(-3.0f, 3.0f);
  std::uniform_real_distribution<float> positive(1e-4f, 5.0f);
  std::uniform_int_distribution<int> exponent(-140, 18);  // subnormals to 3 * 2^18 < 1e6
  const auto wide = [&] { return std::ldexp(any(rng), exponent(rng)); };
  for (int round = 0; round < 200; ++round) {
    SpiderConfig c = default_spider_config(4);
    for (int i = 0; i < c.leg_count; ++i) {
      LegLayout& leg = c.legs[static_cast<std::size_t>(i)];
      leg.knee_direction = {wide(), wide(), wide()};
      leg.hip_local += glm::vec3(any(rng), any(rng), any(rng)) * 0.01f;
      leg.bone_lengths[1] = 0.30f + positive(rng) * 0.01f;
    }
    c.position_dynamics = {positive(rng), positive(rng), any(rng)};
    c.height_dynamics = {positive(rng), positive(rng), any(rng)};
    c.walk_speed = positive(rng);
    c.turn_speed = positive(rng);
    const CreatureHandle creature = make_creature(c);
    expect_same_config(creature->config, round_trip(*creature)->config);
    if (HasFailure()) return;
  }
}

TEST(CreatureFile, WritesEveryKeyIndentedByTwoSpaces) {
  const std::string text = spider4_text();
  for (const char* key : {"format",
                          "version",
                          "name",
                          "body",
                          "radius",
                          "rest_height",
                          "legs",
                          "hip",
                          "home",
                          "bones",
                          "length",
                          "knee",
                          "coxa",
                          "step",
                          "threshold",
                          "height",
                          "duration",
                          "min_duration",
                          "speed_for_half_duration",
                          "lead_seconds",
                          "lead_max_fraction",
                          "overreach_fraction",
                          "cast_up",
                          "cast_down",
                          "gait",
                          "max_airborne_fraction",
                          "group_join_fraction",
                          "rest_tolerance",
                          "rest_speed",
                          "rest_angular_speed",
                          "dynamics",
                          "position",
                          "orientation",
                          "frequency_hz",
                          "damping",
                          "response",
                          "speeds",
                          "walk",
                          "run",
                          "turn",
                          "rig",
                          "model"}) {
    EXPECT_NE(text.find(std::string("\"").append(key).append("\":")), std::string::npos) << key;
  }
  EXPECT_EQ(text.substr(0, 32), "{\n  \"format\": \"skitter-creature\"");
  EXPECT_NE(text.find("\n  \"step\": {\n    \"threshold\": 0.22,\n"), std::string::npos);
  EXPECT_NE(text.find("\"radius\": 0.22,"), std::string::npos) << "shortest float text";
  EXPECT_EQ(text.back(), '\n');
}

// --- Shipped files ---

TEST(CreatureFile, ShippedSpidersEqualTheBuiltIns) {
  for (const int legs : {4, 6, 8}) {
    const fs::path file = kCreaturesDir / ("spider" + std::to_string(legs) + ".json");
    SCOPED_TRACE(file.string());
    const CreatureHandle loaded = load_creature_file(file);
    EXPECT_EQ(loaded->name, "spider" + std::to_string(legs));
    expect_same_config(loaded->config, default_spider_config(legs));
  }
}

TEST(CreatureFile, EveryShippedFileLoadsAndRoundTrips) {
  struct Expected {
    int legs;
    std::vector<int> bones;  // per leg
  };
  const std::map<std::string, Expected> expected = {
      {"spider4.json", {4, std::vector<int>(4, 3)}},
      {"spider6.json", {6, std::vector<int>(6, 3)}},
      {"spider8.json", {8, std::vector<int>(8, 3)}},
      {"starfish5.json", {5, std::vector<int>(5, 3)}},
      {"harvestman8.json", {8, std::vector<int>(8, 4)}},
      {"fiddler6.json", {6, {3, 2, 3, 2, 3, 2}}},
  };
  std::set<std::string> seen;
  for (const auto& entry : fs::directory_iterator(kCreaturesDir)) {
    if (entry.path().extension() != ".json") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    seen.insert(name);
    const CreatureHandle creature = load_creature_file(entry.path());
    EXPECT_NO_THROW(creature->config.validate());
    EXPECT_EQ(creature->name + ".json", name);
    expect_same_creature(*creature, *round_trip(*creature));
    const auto it = expected.find(name);
    if (it == expected.end()) continue;  // a new file: loading and round-tripping is enough
    ASSERT_EQ(creature->config.leg_count, it->second.legs);
    for (int i = 0; i < it->second.legs; ++i) {
      EXPECT_EQ(creature->config.legs[static_cast<std::size_t>(i)].bone_count,
                it->second.bones[static_cast<std::size_t>(i)])
          << "leg " << i;
    }
    // Shipped creatures are about 1 m across, like the spider, so they walk the same terrain.
    float max_home = 0.0f;
    for (int i = 0; i < creature->config.leg_count; ++i) {
      max_home = std::max(
          max_home,
          glm::length(glm::vec2(creature->config.legs[static_cast<std::size_t>(i)].home_local.x,
                                creature->config.legs[static_cast<std::size_t>(i)].home_local.z)));
    }
    EXPECT_GT(max_home, 0.35f);
    EXPECT_LT(max_home, 0.7f);
    EXPECT_GE(creature->config.rest_height, 0.2f);
    EXPECT_LE(creature->config.rest_height, 0.3f);
  }
  for (const auto& [name, unused] : expected) EXPECT_TRUE(seen.count(name)) << name << " missing";
}

TEST(CreatureFile, TheReadmeExampleParses) {
  std::ifstream in(kCreaturesDir / "README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t begin = readme.find("```json\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = readme.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const CreatureHandle tripod =
      parse_creature_json(readme.substr(begin + 8, end - begin - 8), "README.md");
  EXPECT_EQ(tripod->name, "tripod");
  EXPECT_EQ(tripod->config.leg_count, 3);
  EXPECT_EQ(tripod->config.step.threshold, 0.2f);
  EXPECT_EQ(tripod->config.legs[2].knee_direction, glm::vec3(0.0f, 1.0f, 0.0f));
}

// --- Defaults and numbers ---

const char* const kMinimal = R"({
  "format": "skitter-creature", "version": 1,
  "legs": [
    {"hip": [0.15, 0, 0.15], "home": [0.35, -0.26, 0.35], "bones": [{"length": 0.3}, {"length": 0.4}]},
    {"hip": [-0.15, 0, 0.15], "home": [-0.35, -0.26, 0.35], "bones": [{"length": 0.3}, {"length": 0.4}]},
    {"hip": [0.15, 0, -0.15], "home": [0.35, -0.26, -0.35], "bones": [{"length": 0.3}, {"length": 0.4}]},
    {"hip": [-0.15, 0, -0.15], "home": [-0.35, -0.26, -0.35], "bones": [{"length": 0.3}, {"length": 0.4}]}
  ]
})";

TEST(CreatureFile, OptionalKeysTakeTheStructDefaults) {
  const CreatureHandle creature = parse_creature_json(kMinimal, "minimal.json");
  SpiderConfig expected;  // the struct defaults, with the file's legs
  expected.leg_count = 4;
  for (int i = 0; i < 4; ++i) {
    LegLayout& leg = expected.legs[static_cast<std::size_t>(i)];
    const float sx = i % 2 == 0 ? 1.0f : -1.0f;
    const float sz = i < 2 ? 1.0f : -1.0f;
    leg.hip_local = {sx * 0.15f, 0.0f, sz * 0.15f};
    leg.home_local = {sx * 0.35f, -0.26f, sz * 0.35f};
    leg.bone_count = 2;
    leg.bone_lengths = {0.3f, 0.4f, 0.0f, 0.0f, 0.0f};
  }
  expect_same_config(creature->config, expected);
  EXPECT_TRUE(creature->config.legs[0].coxa);
  EXPECT_EQ(creature->name, "");
  EXPECT_TRUE(creature->rig.empty());
  EXPECT_EQ(creature->gait.leg_count, 4);
}

TEST(CreatureFile, IntegersAreFineWhereNumbersAreExpected) {
  std::string text = replaced(kMinimal, "\"version\": 1,",
                              R"("version": 1, "speeds": {"walk": 1, "run": 2, "turn": 0},)");
  const CreatureHandle creature = parse_creature_json(text, "ints.json");
  EXPECT_EQ(creature->config.walk_speed, 1.0f);
  EXPECT_EQ(creature->config.run_speed, 2.0f);
  EXPECT_EQ(creature->config.turn_speed, 0.0f);
  EXPECT_EQ(creature->config.legs[0].hip_local.y, 0.0f);
}

TEST(CreatureFile, HugeNumbersAreRefused) {
  const std::string text = spider4_text();
  expect_error(replaced(text, "\"threshold\": 0.22", "\"threshold\": 1e300"), "/step/threshold",
               "must be a number from -1e6 to 1e6 (got 1e+300)");
  expect_error(replaced(text, "\"walk\": 0.8", "\"walk\": 20000000"), "/speeds/walk",
               "must be a number from -1e6 to 1e6");
  expect_error(replaced(text, "\"walk\": 0.8", "\"walk\": 18446744073709551615"), "/speeds/walk",
               "must be a number from -1e6 to 1e6");
  expect_error(replaced(text, "\"hip\": [0.15556349", "\"hip\": [-1e7"), "/legs/0/hip/0",
               "must be a number from -1e6 to 1e6");
  // Beyond double: nlohmann's parser refuses it as a syntax error.
  expect_error(R"({"format": "skitter-creature", "version": 1, "legs": 1e400})", "",
               "line 1, column 58: number overflow parsing '1e400'");
}

// --- Structure errors ---

TEST(CreatureFile, UnknownKeysAreRefusedAtEveryLevel) {
  const std::string text = spider4_text();
  expect_error(replaced(text, "\"threshold\"", "\"treshold\""), "/step/treshold",
               "unknown key (expected one of: threshold, height, duration, min_duration, "
               "speed_for_half_duration, lead_seconds, lead_max_fraction, overreach_fraction, "
               "cast_up, cast_down)");
  expect_error(replaced(text, "\"name\"", "\"nmae\""), "/nmae",
               "unknown key (expected one of: format, version, name, body, legs, step, gait, "
               "dynamics, speeds, climbing, rig)");
  expect_error(replaced(text, "\"radius\"", "\"Radius\""), "/body/Radius", "unknown key");
  expect_error(replaced(text, "\"knee\"", "\"knees\"", 2), "/legs/2/knees",
               "unknown key (expected one of: hip, home, bones, knee, coxa, tip_clearance)");
  expect_error(replaced(text, "{\"length\": 0.3}", "{\"length\": 0.3, \"width\": 0.1}", 1),
               "/legs/1/bones/1/width", "unknown key (expected one of: length)");
  expect_error(replaced(text, "\"rest_speed\"", "\"rest_sped\""), "/gait/rest_sped", "unknown key");
  expect_error(replaced(text, "\"orientation\"", "\"rotation\""), "/dynamics/rotation",
               "unknown key (expected one of: position, height, orientation)");
  expect_error(replaced(text, "\"damping\"", "\"dampening\"", 1), "/dynamics/height/dampening",
               "unknown key (expected one of: frequency_hz, damping, response)");
  expect_error(replaced(text, "\"turn\"", "\"yaw\""), "/speeds/yaw",
               "unknown key (expected one of: walk, run, turn)");
  expect_error(replaced(text, "\"model\"", "\"mesh\""), "/rig/mesh",
               "unknown key (expected one of: model, body, legs)");
  // Keys are JSON pointer tokens: ~ and / escaped, other bytes shown printable.
  expect_error(replaced(text, "\"rest_speed\"", "\"a/b~c\""), "/gait/a~1b~0c", "unknown key");
  expect_error(replaced(text, "\"rest_speed\"", "\"\xc3\xa4\""), "/gait/\\xc3\\xa4", "unknown key");
}

TEST(CreatureFile, WrongTypesNameTheKeyPath) {
  const std::string text = spider4_text();
  expect_error(replaced(text, "[0.15556349, 0.0, 0.15556349]", "\"left\""), "/legs/0/hip",
               "must be an array of 3 numbers (got the string \"left\")");
  expect_error(replaced(text, "[0.15556349, 0.0, 0.15556349]", "[0.15, 0.0]"), "/legs/0/hip",
               "must be an array of 3 numbers (got an array of 2 values)");
  expect_error(replaced(text, "[0.15556349, 0.0, 0.15556349]", "[0.15, 0.0, 0.1, 0.2]"),
               "/legs/0/hip", "must be an array of 3 numbers");
  expect_error(replaced(text, "[0.15556349, 0.0, 0.15556349]", "[0.15, null, 0.1]"),
               "/legs/0/hip/1", "must be a number (got null)");
  expect_error(replaced(text, "\"threshold\": 0.22", "\"threshold\": \"0.22\""), "/step/threshold",
               "must be a number (got the string \"0.22\")");
  expect_error(replaced(text, "\"threshold\": 0.22", "\"threshold\": true"), "/step/threshold",
               "must be a number (got true)");
  expect_error(replaced(text, "\"coxa\": true", "\"coxa\": 1", 3), "/legs/3/coxa",
               "must be true or false (got 1)");
  expect_error(replaced(text, "\"name\": \"spider4\"", "\"name\": 4"), "/name",
               "must be a string (got 4)");
  expect_error(replaced(text, "\"body\": {\"radius\": 0.22, \"rest_height\": 0.26}",
                        "\"body\": [0.22, 0.26]"),
               "/body", "must be an object (got an array of 2 values)");
  expect_error(replaced(text, "{\"length\": 0.38}", "0.38", 2), "/legs/2/bones/2",
               "must be an object (got 0.38)");
  expect_error(replaced(text, "\"rig\": {\"model\": \"\", \"body\": \"\", \"legs\": []}",
                        "\"rig\": {\"legs\": [[\"a\"], [\"b\"], [\"c\"], [\"d\", 5]]}"),
               "/rig/legs/3/1", "must be a string (got 5)");
  expect_error(replaced(text, "\"legs\": []}", "\"legs\": [[\"a\"], [], [\"c\"], [\"d\"]]}"),
               "/rig/legs/1", "must hold 1 to 6 joint names (got 0)");
  expect_error(replaced(text, "\"legs\": []}", "\"legs\": [[\"a\"], [\"\"], [\"c\"], [\"d\"]]}"),
               "/rig/legs/1/0", "must not be empty");
  expect_error(replaced(text, "\"legs\": []}", "\"legs\": [[\"a\"], [\"b\"]]}"), "/rig/legs",
               "must be empty or hold one joint chain per leg (4) (got 2)");
  expect_error(replaced(text, "\"legs\": []}", "\"legs\": {}}"), "/rig/legs",
               "must be an array of joint name arrays (got an object)");
  expect_error("[1, 2]", "", "must be a JSON object (got an array of 2 values)");
  expect_error("\"spider\"", "", "must be a JSON object (got the string \"spider\")");
}

TEST(CreatureFile, MissingRequiredKeys) {
  const std::string text = kMinimal;
  expect_error(replaced(text, "\"format\": \"skitter-creature\", ", ""), "/format",
               "required key is missing");
  expect_error(replaced(text, "\"version\": 1,", ""), "/version", "required key is missing");
  expect_error(R"({"format": "skitter-creature", "version": 1})", "/legs",
               "required key is missing");
  expect_error(replaced(text, "\"hip\": [0.15, 0, 0.15], ", ""), "/legs/0/hip",
               "required key is missing");
  expect_error(replaced(text, "\"home\": [-0.35, -0.26, 0.35], ", ""), "/legs/1/home",
               "required key is missing");
  expect_error(replaced(text, ", \"bones\": [{\"length\": 0.3}, {\"length\": 0.4}]", "", 3),
               "/legs/3/bones", "required key is missing");
  expect_error(replaced(text, "{\"length\": 0.4}", "{}", 2), "/legs/2/bones/1/length",
               "required key is missing");
}

TEST(CreatureFile, FormatAndVersionAreChecked) {
  const std::string text = kMinimal;
  expect_error(replaced(text, "\"skitter-creature\"", "\"skitter-spider\""), "/format",
               "must be \"skitter-creature\" (got the string \"skitter-spider\")");
  expect_error(replaced(text, "\"version\": 1", "\"version\": 2"), "/version",
               "unsupported version 2 (this build reads version 1)");
  expect_error(replaced(text, "\"version\": 1", "\"version\": 1.5"), "/version",
               "must be the integer 1 (got 1.5)");
  // The version is checked before the keys: a newer file's new keys are not the problem.
  expect_error(replaced(text, "\"version\": 1,", "\"version\": 2, \"tail\": {},"), "/version",
               "unsupported version 2");
}

TEST(CreatureFile, LegAndBoneCountsOutOfRange) {
  const std::string leg =
      R"({"hip": [0, 0, 0], "home": [0.3, -0.26, 0], "bones": [{"length": 0.3}, {"length": 0.4}]})";
  const auto with_legs = [&](int count) {
    std::string legs;
    for (int i = 0; i < count; ++i) legs += (i ? ", " : "") + leg;
    return R"({"format": "skitter-creature", "version": 1, "legs": [)" + legs + "]}";
  };
  EXPECT_NO_THROW(parse_creature_json(with_legs(2), "two.json"));
  EXPECT_NO_THROW(parse_creature_json(with_legs(16), "sixteen.json"));
  expect_error(with_legs(1), "/legs", "must hold 2 to 16 legs (got 1)");
  expect_error(with_legs(0), "/legs", "must hold 2 to 16 legs (got 0)");
  expect_error(with_legs(17), "/legs", "must hold 2 to 16 legs (got 17)");
  expect_error(R"({"format": "skitter-creature", "version": 1, "legs": {}})", "/legs",
               "must hold 2 to 16 legs (got an object)");
  const std::string text = kMinimal;
  expect_error(replaced(text, "[{\"length\": 0.3}, {\"length\": 0.4}]", "[{\"length\": 0.7}]", 1),
               "/legs/1/bones", "must hold 2 to 5 bones (got 1)");
  expect_error(replaced(text, "[{\"length\": 0.3}, {\"length\": 0.4}]",
                        "[{\"length\": 0.1}, {\"length\": 0.1}, {\"length\": 0.1}, {\"length\": "
                        "0.1}, {\"length\": 0.1}, {\"length\": 0.1}]",
                        1),
               "/legs/1/bones", "must hold 2 to 5 bones (got 6)");
  expect_error(replaced(text, "[{\"length\": 0.3}, {\"length\": 0.4}]", "{\"length\": 0.3}", 1),
               "/legs/1/bones", "must hold 2 to 5 bones (got an object)");
}

TEST(CreatureFile, RangeErrorsComeFromValidateWithTheSameKeyPaths) {
  const std::string text = spider4_text();
  expect_error(replaced(text, "{\"length\": 0.3}", "{\"length\": -0.2}", 3),
               "/legs/3/bones/1/length", "must be > 0 (got -0.2)");
  expect_error(replaced(text, "\"threshold\": 0.22", "\"threshold\": 0"), "/step/threshold",
               "must be > 0 (got 0)");
  expect_error(replaced(text, "\"frequency_hz\": 0.5", "\"frequency_hz\": -1"),
               "/dynamics/position/frequency_hz", "must be > 0 (got -1)");
  expect_error(replaced(text, "\"radius\": 0.22", "\"radius\": 0"), "/body/radius", "must be > 0");
  expect_error(replaced(text, "\"walk\": 0.8", "\"walk\": 0"), "/speeds/walk", "must be > 0");
  expect_error(replaced(text, "\"rest_tolerance\": 0.03", "\"rest_tolerance\": 0.5"),
               "/gait/rest_tolerance", "must be below /step/threshold");
  expect_error(
      replaced(text, "\"home\": [0.35355338, -0.26, 0.35355338]", "\"home\": [3, 0, 0]", 0),
      "/legs/0/home", "must be within 0.96 of the leg's reach");
  // The reason is validate()'s own, word for word.
  SpiderConfig c = default_spider_config(4);
  c.step.overreach_fraction = 0.3f;
  try {
    c.validate();
    FAIL();
  } catch (const ConfigError& e) {
    expect_error(replaced(text, "\"overreach_fraction\": 0.96", "\"overreach_fraction\": 0.3"),
                 e.key_path(), e.reason());
  }
}

TEST(CreatureFile, DuplicateKeysAreRefused) {
  const std::string text = spider4_text();
  expect_error(replaced(text, "\"threshold\": 0.22,", "\"threshold\": 0.22, \"threshold\": 0.3,"),
               "/step/threshold", "duplicate key");
  expect_error(replaced(text, "\"name\": \"spider4\",", "\"name\": \"a\", \"name\": \"b\","),
               "/name", "duplicate key");
  expect_error(replaced(text, "\"coxa\": true", "\"coxa\": true, \"coxa\": false", 2),
               "/legs/2/coxa", "duplicate key");
}

// --- Broken files ---

TEST(CreatureFile, SyntaxErrorsGiveLineAndColumn) {
  expect_error("{\n  \"format\": \"skitter-creature\",\n  \"a\":x\n}", "",
               "line 3, column 7: syntax error while parsing value - invalid literal");
  try {
    parse_creature_json("{\n  \"format\": \"skitter-creature\",\n  \"a\":x\n}", "crab.json");
    FAIL();
  } catch (const CreatureFileError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 46),
              "crab.json: line 3, column 7: syntax error whil");
  }
  expect_error(replaced(spider4_text(), "\"height\": 0.1,", "\"height\": 0.1,,"), "",
               "line 42, column 19: syntax error while parsing object key - unexpected ','");
  expect_error(R"({"format": "skitter-creature"} trailing)", "", "expected end of input");
  expect_error("{\"format\": 'skitter-creature'}", "", "line 1, column 12: syntax error");
}

TEST(CreatureFile, TruncatedFileIsASyntaxErrorAtItsEnd) {
  const std::string text = spider4_text();
  for (const std::size_t size :
       {std::size_t{1}, text.size() / 3, text.size() / 2, text.size() - 2}) {
    SCOPED_TRACE(size);
    expect_error(text.substr(0, size), "", "unexpected end of input");
  }
  expect_error("{\"format\": \"skitter-crea", "", "line 1, column 25");
}

TEST(CreatureFile, BinaryGarbageIsNotEchoed) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int round = 0; round < 50; ++round) {
    std::string garbage(1000, '\0');
    for (char& c : garbage) c = static_cast<char>(byte(rng));
    if (round % 2 == 1) garbage = "{\"name\": \"" + garbage;  // garbage inside a string
    try {
      parse_creature_json(garbage, "garbage.bin");
      ADD_FAILURE() << "accepted garbage";
    } catch (const CreatureFileError& e) {
      EXPECT_TRUE(printable_ascii(e.what())) << e.what();
      EXPECT_LT(std::string(e.what()).size(), 300u) << e.what();
    }
  }
  expect_error("{\"name\": \"\xff\xfe\"}", "",
               "line 1, column 11: syntax error while parsing value - invalid string: ill-formed "
               "UTF-8 byte; last read: '\"\\xff'");
  // nlohmann's parser would stop at a NUL byte and ignore the rest: it is refused first.
  expect_error(std::string("{\"name\"\0: 1}", 12), "",
               "line 1, column 8: a NUL byte: this is not a JSON text file");
  expect_error(std::string("{}\0{\"anything\": 1}", 18), "", "line 1, column 3: a NUL byte");
}

TEST(CreatureFile, EmptyFileIsRefused) {
  expect_error("", "", "the file is empty");
  expect_error(" \n\t ", "", "unexpected end of input");
  const TempDir dir;
  const fs::path empty = dir.write("empty.json", "");
  try {
    load_creature_file(empty);
    FAIL();
  } catch (const CreatureFileError& e) {
    EXPECT_EQ(std::string(e.what()), empty.string() + ": the file is empty");
  }
}

TEST(CreatureFile, MissingFilesDirectoriesAndLargeFilesAreRefused) {
  const auto expect_load_error = [](const fs::path& path, const std::string& message) {
    try {
      load_creature_file(path);
      ADD_FAILURE() << "loaded " << path;
    } catch (const CreatureFileError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_EQ(std::string(e.what()), path.string() + ": " + message);
    }
  };
  const TempDir dir;
  expect_load_error(dir.path() / "no" / "such" / "crab.json", "no such file");
  expect_load_error(fs::path("crab-that-is-not-here.json"), "no such file");
  expect_load_error(dir.path(), "is a directory, not a file");
  const std::string large(kMaxCreatureFileBytes + 1, ' ');
  expect_load_error(dir.write("large.json", large),
                    "is 1048577 bytes; creature files are at most 1048576 bytes");
  expect_error(large, "", "is 1048577 bytes; creature files are at most 1048576 bytes");
  // A file of exactly the limit is read.
  std::string at_limit = spider4_text();
  at_limit.resize(kMaxCreatureFileBytes, ' ');
  EXPECT_EQ(load_creature_file(dir.write("at_limit.json", at_limit))->config.leg_count, 4);
  // A good file on disk, named in errors as given.
  const fs::path crab =
      dir.write("crab.json", replaced(spider4_text(), "\"walk\": 0.8", "\"walk\": -1"));
  expect_load_error(crab, "/speeds/walk: must be > 0 (got -1)");
}

TEST(CreatureFile, DeepNestingIsRefusedWithoutRecursion) {
  try {
    parse_creature_json(std::string(100000, '['), "deep.json");
    FAIL();
  } catch (const CreatureFileError& e) {
    EXPECT_EQ(e.reason(), "nested deeper than 64 arrays and objects");
    std::string path;
    for (int i = 0; i < 64; ++i) path += "/0";
    EXPECT_EQ(e.key_path(), path);
  }
  std::string deep_objects = R"({"format": "skitter-creature", "version": 1, "name": )";
  for (int i = 0; i < 5000; ++i) deep_objects += "{\"a\": ";
  std::string deep_path = "/name";  // the root is the first level, /name the second
  for (int level = 3; level <= 65; ++level) deep_path += "/a";
  expect_error(deep_objects, deep_path, "nested deeper than 64 arrays and objects");
  // 64 levels are fine as JSON (and then not a creature).
  expect_error(std::string(64, '[') + std::string(64, ']'), "",
               "must be a JSON object (got an array of 1 value)");
}

TEST(CreatureFile, ObjectsWithTooManyKeysAreRefused) {
  std::string text = R"({"format": "skitter-creature", "version": 1, "name": {)";
  for (int i = 0; i < 70; ++i) text += (i ? ", \"k" : "\"k") + std::to_string(i) + "\": 0";
  expect_error(text + "}}", "/name/k64", "more than 64 keys in one object");
}

TEST(CreatureFile, ErrorTextIsFileKeyPathReason) {
  const CreatureFileError with_path("crab.json", "/legs/3/bones/1/length",
                                    "must be > 0 (got -0.2)");
  EXPECT_STREQ(with_path.what(), "crab.json: /legs/3/bones/1/length: must be > 0 (got -0.2)");
  const CreatureFileError without_path("crab.json", "", "the file is empty");
  EXPECT_STREQ(without_path.what(), "crab.json: the file is empty");
  EXPECT_EQ(without_path.file(), "crab.json");
  EXPECT_EQ(without_path.reason(), "the file is empty");
}

// Flipped, inserted, deleted and truncated bytes of a valid file: each either parses or throws
// CreatureFileError with printable text, nothing else.
TEST(CreatureFile, RandomMutationsParseOrThrowCreatureFileError) {
  const std::string original = spider4_text();
  std::mt19937 rng(20261216);
  std::uniform_int_distribution<int> byte(0, 255);
  int parsed = 0;
  int refused = 0;
  for (int round = 0; round < 2000; ++round) {
    std::string text = original;
    const int edits = 1 + round % 4;
    for (int e = 0; e < edits && !text.empty(); ++e) {
      std::uniform_int_distribution<std::size_t> at(0, text.size() - 1);
      switch (rng() % 5) {
        case 0:
          text[at(rng)] = static_cast<char>(byte(rng));
          break;
        case 1:
          text[at(rng)] ^= static_cast<char>(1 << (rng() % 8));
          break;
        case 2:
          text.insert(at(rng), 1, "{}[],:\"0e-."[rng() % 11]);
          break;
        case 3:
          text.erase(at(rng), 1 + rng() % 8);
          break;
        default:
          text.resize(at(rng));
          break;
      }
    }
    try {
      const CreatureHandle creature = parse_creature_json(text, "mutated.json");
      EXPECT_NO_THROW(creature->config.validate());
      ++parsed;
    } catch (const CreatureFileError& e) {
      EXPECT_TRUE(printable_ascii(e.what())) << e.what();
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "round " << round << ": " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_EQ(parsed + refused, 2000);
  EXPECT_GT(refused, 1000);
}

}  // namespace
}  // namespace skitter::anim
