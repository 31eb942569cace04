// The walk bake: written into a copy of each Blender rig and Fox, read back by Skitter's loader,
// the clip skitter_walk sampled at every step's time must put every joint where the simulation
// had it (the solved leg joints where the solver put them), and the rest of the file survives.

#include "skitter/rig/walk_bake.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "skitter/anim/spider.hpp"
#include "skitter/assets/animation_sampling.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/core/atomic_file.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/terrain.hpp"
#include "skitter/rig/rig_creature.hpp"

namespace skitter::rig {
namespace {

const std::filesystem::path kRigsDir = SKITTER_RIGS_DIR;
const std::filesystem::path kFox =
    std::filesystem::path(SKITTER_SHARED_DIR) / "testdata/models/Fox.glb";

class WalkBake : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(WalkBake, ReadsBackAsTheSimulatedWalk) {
  const std::filesystem::path source = GetParam();
  const assets::Model model = assets::load_gltf(source);
  const RigCreature c = bind_creature(model);
  const physics::MeshCollider ground(
      physics::Heightfield(physics::terrain_desc_from_name("hills", 5)));
  anim::Spider spider(c.creature, ground, glm::vec3(0.0f), 0.0f);
  Retargeter r(model, c.rig);
  constexpr int kSteps = 120;
  const float dt = 1.0f / 60.0f;
  WalkClip clip(r, kSteps + 1);
  const std::vector<int>& joints = model.skins[static_cast<std::size_t>(c.rig.skin)].joints;
  std::vector<std::vector<glm::vec3>> simulated;  // per key: every skin joint, then solved joints
  auto keep = [&](float time) {
    r.apply(spider.pose());
    clip.record(r, time);
    std::vector<glm::vec3> p;
    for (const int j : joints) p.emplace_back(r.globals()[static_cast<std::size_t>(j)][3]);
    for (std::size_t l = 0; l < c.rig.legs.size(); ++l)
      for (int k = 0; k < spider.pose().legs[l].joint_count; ++k)
        p.push_back(spider.pose().legs[l].joints[static_cast<std::size_t>(k)]);
    simulated.push_back(p);
  };
  keep(0.0f);
  for (int step = 1; step <= kSteps; ++step) {
    const float s = static_cast<float>(step) * dt;
    spider.controller().set_target(glm::vec3(0.0f, 0.0f, s * c.creature->config.walk_speed),
                                   0.5f * s);
    spider.step(dt);
    keep(s);
  }
  const auto out =
      std::filesystem::temp_directory_path() / ("skitter_bake_" + source.stem().string() + ".glb");
  core::write_file_atomically(out, bake_walk_glb(source, clip));

  const assets::Model baked = assets::load_gltf(out);
  ASSERT_EQ(baked.animations.size(), model.animations.size() + 1);
  EXPECT_EQ(baked.animations[0].name, kWalkClipName);
  for (std::size_t a = 0; a < model.animations.size(); ++a)
    EXPECT_EQ(baked.animations[a + 1].name, model.animations[a].name);
  EXPECT_EQ(baked.nodes.size(), model.nodes.size());
  EXPECT_EQ(baked.meshes.size(), model.meshes.size());
  EXPECT_EQ(baked.materials.size(), model.materials.size());
  EXPECT_EQ(baked.images.size(), model.images.size());
  EXPECT_EQ(baked.skins.size(), model.skins.size());
  EXPECT_NEAR(baked.animations[0].end_time, static_cast<float>(kSteps) * dt, 1e-6f);

  const float tol = 1e-4f * c.rig.leg_length_mean;
  const int scene = baked.default_scene >= 0 ? baked.default_scene : 0;
  for (int key = 0; key <= kSteps; ++key) {
    assets::Pose pose = assets::make_rest_pose(baked);
    assets::sample_animation(baked, 0, static_cast<float>(key) * dt, pose);
    const std::vector<glm::mat4> globals = assets::compute_global_transforms(baked, scene, pose);
    const std::vector<glm::vec3>& want = simulated[static_cast<std::size_t>(key)];
    std::size_t i = 0;
    for (const int j : joints) {
      const glm::vec3 got(globals[static_cast<std::size_t>(j)][3]);
      ASSERT_LE(glm::distance(got, want[i++]), tol)
          << "key " << key << " joint " << baked.nodes[static_cast<std::size_t>(j)].name;
    }
    for (const BoundLeg& leg : c.rig.legs) {
      for (const int k : leg.solved) {
        const int node = leg.nodes[static_cast<std::size_t>(k)];
        const glm::vec3 got(globals[static_cast<std::size_t>(node)][3]);
        ASSERT_LE(glm::distance(got, want[i++]), tol)
            << "key " << key << " solved joint " << leg.joints[static_cast<std::size_t>(k)];
      }
    }
  }
  std::filesystem::remove(out);
}

INSTANTIATE_TEST_SUITE_P(Models, WalkBake,
                         ::testing::Values(kRigsDir / "hexapod_cm.glb",
                                           kRigsDir / "quadruped_tail.glb",
                                           kRigsDir / "octopod_ik.glb", kFox),
                         [](const auto& info) { return info.param.stem().string(); });

TEST(WalkBake, AnUnreadableSourceIsNamed) {
  const assets::Model model = assets::load_gltf(kRigsDir / "octopod_ik.glb");
  const RigCreature c = bind_creature(model);
  const Retargeter r(model, c.rig);
  try {
    (void)bake_walk_glb(kRigsDir / "no_such_model.glb", WalkClip(r));
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no_such_model.glb"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skitter::rig
