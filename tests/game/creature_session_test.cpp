// GameSession with creature files and a crowd: a creature file walks and draws (a generated mesh
// where the built-in glb does not fit, legs as lines where the rig cannot drive them), edits of the
// file are re-applied where the creature stands, a broken edit keeps the old creature and exposes
// its error, and a crowd is stepped by the systems on one registry and drawn instanced.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>

#include "game_session.hpp"
#include "process_runner.hpp"
#include "render_fixture.hpp"
#include "session_config.hpp"
#include "skitter/anim/creature_file.hpp"
#include "skitter/rig/rig_creature.hpp"

namespace skitter::game {
namespace {

using testing::spider_config;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Rewrites a file and moves its last-write time on, so the change shows whatever the file
// system's time resolution.
void rewrite(const std::filesystem::path& path, const std::string& text) {
  const auto before = std::filesystem::last_write_time(path);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  std::filesystem::last_write_time(path, before + std::chrono::seconds(2));
}

std::size_t skinned_instances(const render::Scene& scene) {
  std::size_t n = 0;
  for (const auto& instance : scene.instances()) n += instance.joint_count > 0 ? 1 : 0;
  return n;
}

class CreatureSessionTest : public render::testing::RenderTest {
 protected:
  void SetUp() override {
    RenderTest::SetUp();
    dir = skitter::testing::temp_path("creature_session");
    std::filesystem::create_directories(dir);
  }
  void TearDown() override {
    session.reset();  // its meshes belong to the renderer the fixture tears down
    RenderTest::TearDown();
    std::filesystem::remove_all(dir);
  }

  std::filesystem::path copy_creature(const std::string& name) {
    const std::filesystem::path to = dir / name;
    std::filesystem::copy_file(std::filesystem::path(SKITTER_CREATURES_DIR) / name, to,
                               std::filesystem::copy_options::overwrite_existing);
    return to;
  }

  GameConfig config_with(const std::filesystem::path& creature, bool demo) {
    GameConfig c = spider_config(4, 1, SKITTER_ASSETS_DIR, demo);
    c.creature_file = creature;
    c.threads = 2;
    return c;
  }

  void run_frames(int frames) {
    for (int i = 0; i < frames; ++i) session->update(1.0 / 30.0, input);
  }

  render::Scene draw(bool debug_lines = false) {
    render::Scene scene;
    session->fill_scene(scene, 1.0f, debug_lines);
    EXPECT_TRUE(renderer->draw(*target, scene));
    return scene;
  }

  std::filesystem::path dir;
  InputState input;
  std::unique_ptr<GameSession> session;
};

TEST_F(CreatureSessionTest, AStarfishFromACreatureFileWalksAndDraws) {
  session =
      std::make_unique<GameSession>(*renderer, config_with(copy_creature("starfish5.json"), true));
  EXPECT_EQ(session->config().leg_count, 5);
  EXPECT_FALSE(uses_builtin_spider_mesh(session->config()));
  EXPECT_TRUE(rig_supports(session->config()));
  const glm::vec3 start = session->pose().body_position;
  run_frames(90);
  EXPECT_GT(glm::distance(session->pose().body_position, start), 0.3f);
  EXPECT_TRUE(anim::creature_finite(session->registry(), session->player()));
  const render::Scene scene = draw();
  EXPECT_GE(skinned_instances(scene), 1u);  // the generated, rigged mesh
  EXPECT_TRUE(session->creature_error().empty());
  // An edit that keeps body and legs reuses the generated mesh: nothing is uploaded again.
  const render::ResourceCounts uploaded = renderer->resource_counts();
  const std::filesystem::path file = dir / "starfish5.json";
  anim::SpiderConfig edited = session->config();
  edited.walk_speed += 0.2f;
  rewrite(file, anim::creature_to_json(*anim::make_creature(edited, session->creature().name)));
  run_frames(10);
  EXPECT_EQ(session->creature_reloads(), 1);
  EXPECT_FLOAT_EQ(session->config().walk_speed, edited.walk_speed);
  EXPECT_EQ(renderer->resource_counts(), uploaded);
  draw();
}

// Without --model, the creature file's rig.model names the model the player walks as.
TEST_F(CreatureSessionTest, ACreatureFileNamingAModelWalksThatModel) {
  const std::filesystem::path fox = std::string(SKITTER_SHARED_DIR) + "/testdata/models/Fox.glb";
  const std::filesystem::path file = dir / "fox_named.json";
  std::ofstream(file) << R"({"rig": {"model": ")" << fox.string() << R"("}})";
  GameConfig c = spider_config(4, 1, SKITTER_ASSETS_DIR, true);
  c.creature_file = file;
  c.threads = 1;
  session = std::make_unique<GameSession>(*renderer, c);
  ASSERT_NE(session->bound_rig(), nullptr);
  EXPECT_EQ(session->bound_rig()->legs.size(), 4u);
  EXPECT_GT(session->camera_scale(), 1.0f);
  run_frames(5);
  EXPECT_GE(skinned_instances(draw(true)), 1u);
}

// --model: Fox.glb bound into a creature walks the demo course, drawn skinned from the retargeted
// rig; a creature file is merged over the derived creature, and its edits re-bind it.
TEST_F(CreatureSessionTest, ARiggedModelWalksSkinnedWithItsCreatureFileMergedOver) {
  const std::filesystem::path fox = std::string(SKITTER_SHARED_DIR) + "/testdata/models/Fox.glb";
  const std::filesystem::path file = dir / "fox.json";
  std::ofstream(file) << R"({"speeds": {"walk": 0.9}})";
  GameConfig c = spider_config(4, 1, SKITTER_ASSETS_DIR, true);
  c.model_file = fox;
  c.creature_file = file;
  c.threads = 2;
  session = std::make_unique<GameSession>(*renderer, c);
  ASSERT_NE(session->bound_rig(), nullptr);
  EXPECT_EQ(session->config().leg_count, 4);
  EXPECT_FLOAT_EQ(session->config().walk_speed, 0.9f);
  EXPECT_FLOAT_EQ(session->camera_scale(), rig::size_scale(*session->bound_rig()));
  EXPECT_GT(session->camera_scale(), 1.0f);  // Fox's legs are longer than the spider's
  const glm::vec3 start = session->pose().body_position;
  run_frames(90);
  EXPECT_GT(glm::distance(session->pose().body_position, start), 0.3f);
  EXPECT_TRUE(anim::creature_finite(session->registry(), session->player()));
  const render::Scene scene = draw(true);
  EXPECT_GE(skinned_instances(scene), 1u);
  // The camera stands back by the scaled distance: farther than the spider's 3.2 m.
  EXPECT_GT(glm::distance(scene.camera.position, session->pose().body_position), 3.5f);
  rewrite(file, R"({"speeds": {"walk": 0.7}})");
  run_frames(10);
  EXPECT_EQ(session->creature_reloads(), 1);
  EXPECT_FLOAT_EQ(session->config().walk_speed, 0.7f);
  EXPECT_TRUE(session->creature_error().empty());
  draw();
}

TEST_F(CreatureSessionTest, FourBoneLegsWalkWithABodyMeshAndLegLines) {
  session = std::make_unique<GameSession>(*renderer,
                                          config_with(copy_creature("harvestman8.json"), true));
  EXPECT_FALSE(rig_supports(session->config()));
  const glm::vec3 start = session->pose().body_position;
  run_frames(60);
  EXPECT_GT(glm::distance(session->pose().body_position, start), 0.2f);
  const render::Scene scene = draw();
  EXPECT_EQ(skinned_instances(scene), 0u);
  // Every leg: four bones, two line vertices each.
  EXPECT_GE(scene.line_vertices().size(), std::size_t{8 * 4 * 2});
}

TEST_F(CreatureSessionTest, AnEditIsAppliedWithinASecondWhereTheCreatureStands) {
  const std::filesystem::path file = copy_creature("spider6.json");
  session = std::make_unique<GameSession>(*renderer, config_with(file, true));
  run_frames(30);
  const float old_speed = session->config().walk_speed;
  const std::string text = read_text(file);
  anim::CreatureHandle edited = anim::parse_creature_json(text, "spider6.json");
  anim::SpiderConfig faster = edited->config;
  faster.walk_speed = old_speed + 0.4f;
  rewrite(file, anim::creature_to_json(*anim::make_creature(faster, edited->name, edited->rig)));
  glm::vec3 last = session->pose().body_position;
  for (int i = 0; i < 30; ++i) {  // one second of frames
    session->update(1.0 / 30.0, input);
    const glm::vec3 now = session->pose().body_position;
    EXPECT_LT(glm::distance(now, last), 0.1f) << "frame " << i << ": the body jumped";
    last = now;
  }
  EXPECT_FLOAT_EQ(session->config().walk_speed, old_speed + 0.4f);
  EXPECT_EQ(session->creature_reloads(), 1);
  EXPECT_TRUE(session->creature_error().empty());
  draw();
}

TEST_F(CreatureSessionTest, AnEditWithAnotherLegCountRespawnsInPlace) {
  const std::filesystem::path file = copy_creature("spider6.json");
  session = std::make_unique<GameSession>(*renderer, config_with(file, true));
  run_frames(45);
  const glm::vec3 before = session->pose().body_position;
  rewrite(file, read_text(std::filesystem::path(SKITTER_CREATURES_DIR) / "starfish5.json"));
  run_frames(10);
  EXPECT_EQ(session->config().leg_count, 5);
  EXPECT_LT(glm::distance(session->pose().body_position, before), 0.5f);
  draw();
}

TEST_F(CreatureSessionTest, ABrokenEditKeepsTheOldCreatureAndShowsTheError) {
  const std::filesystem::path file = copy_creature("spider6.json");
  session = std::make_unique<GameSession>(*renderer, config_with(file, true));
  run_frames(10);
  const float speed = session->config().walk_speed;
  const std::string good = read_text(file);
  // The first leg's femur (bone 1) gets a negative length.
  const std::size_t femur = good.find("{\"length\"", good.find("{\"length\"") + 1);
  ASSERT_NE(femur, std::string::npos);
  std::string broken = good;
  broken.replace(femur, broken.find('}', femur) + 1 - femur, "{\"length\": -0.2}");
  rewrite(file, broken);
  const glm::vec3 before = session->pose().body_position;
  run_frames(12);
  EXPECT_NE(session->creature_error().find("/legs/0/bones/1/length"), std::string::npos)
      << session->creature_error();
  EXPECT_NE(session->creature_error().find("spider6.json"), std::string::npos);
  EXPECT_EQ(session->creature_reloads(), 0);
  EXPECT_FLOAT_EQ(session->config().walk_speed, speed);
  EXPECT_LT(glm::distance(session->pose().body_position, before), 0.5f);
  draw();
  // Then a good edit clears it.
  anim::CreatureHandle parsed = anim::parse_creature_json(good, "spider6.json");
  anim::SpiderConfig slower = parsed->config;
  slower.walk_speed = 0.5f;
  rewrite(file, anim::creature_to_json(*anim::make_creature(slower, parsed->name, parsed->rig)));
  run_frames(12);
  EXPECT_TRUE(session->creature_error().empty()) << session->creature_error();
  EXPECT_EQ(session->creature_reloads(), 1);
  EXPECT_FLOAT_EQ(session->config().walk_speed, 0.5f);
}

TEST_F(CreatureSessionTest, AMissingCreatureFileThrowsTheFileError) {
  EXPECT_THROW(GameSession(*renderer, config_with(dir / "nope.json", false)),
               anim::CreatureFileError);
}

TEST_F(CreatureSessionTest, ACrowdIsSteppedByTheSystemsAndDrawnInstanced) {
  GameConfig lone = spider_config(4, 1, SKITTER_ASSETS_DIR, true);
  session = std::make_unique<GameSession>(*renderer, lone);
  render::Scene one;
  session->fill_scene(one, 1.0f, false);
  const std::size_t per_spider = skinned_instances(one);
  ASSERT_GE(per_spider, 1u);
  const render::ResourceCounts lone_resources = renderer->resource_counts();
  session.reset();

  GameConfig crowded = lone;
  crowded.crowd = 16;
  crowded.threads = 2;
  session = std::make_unique<GameSession>(*renderer, crowded);
  EXPECT_EQ(session->creature_count(), 17);
  EXPECT_EQ(session->crowd().size(), 16u);
  EXPECT_EQ(session->registry().alive_count(), 17u);  // one registry holds them all
  std::vector<glm::vec3> start;
  for (const core::Entity e : session->crowd()) {
    start.push_back(session->registry().get<anim::CreaturePose>(e).body_position);
  }
  run_frames(60);
  for (std::size_t k = 0; k < start.size(); ++k) {
    const auto& pose = session->registry().get<anim::CreaturePose>(session->crowd()[k]);
    EXPECT_GT(glm::distance(pose.body_position, start[k]), 0.3f) << "crowd member " << k;
    EXPECT_TRUE(anim::creature_finite(session->registry(), session->crowd()[k]));
  }
  const render::Scene scene = draw();
  EXPECT_EQ(skinned_instances(scene), 17u * per_spider);
  // The crowd shares the player's uploaded spider: the second session uploaded what the first did.
  EXPECT_EQ(renderer->resource_counts().meshes, 2 * lone_resources.meshes);
}

TEST_F(CreatureSessionTest, TheCrowdIsTheSameForAnyThreadCount) {
  auto run = [&](int threads) {
    GameConfig c = spider_config(6, 3, SKITTER_ASSETS_DIR, true);
    c.crowd = 24;
    c.threads = threads;
    session = std::make_unique<GameSession>(*renderer, c);
    run_frames(40);
    core::StateHash hash;
    anim::hash_creature(session->registry(), session->player(), hash);
    std::string hashes = std::to_string(hash.value());  // one per creature, to show who differs
    for (const core::Entity e : session->crowd()) {
      core::StateHash h;
      anim::hash_creature(session->registry(), e, h);
      hashes += " " + std::to_string(h.value());
    }
    session.reset();
    return hashes;
  };
  const std::string one = run(1);
  EXPECT_EQ(one, run(1));
  EXPECT_EQ(one, run(2));
  EXPECT_EQ(one, run(3));
}

}  // namespace
}  // namespace skitter::game
