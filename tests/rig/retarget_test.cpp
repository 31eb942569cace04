// Retargeting: a hand-built two-bone leg with hand-worked rotations (a bone turned by 90 degrees,
// its twist kept; the body moved and turned), and on every Blender rig and Fox the property that
// matters: after walking the hills, every solved joint of the retargeted rig stands where the
// solver put it, and the body joint where the simulated body carries it.

#include "skitter/rig/retarget.hpp"

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "expect_math.hpp"
#include "skitter/anim/spider.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/terrain.hpp"
#include "skitter/rig/rig_creature.hpp"

namespace skitter::rig {
namespace {

const std::filesystem::path kRigsDir = SKITTER_RIGS_DIR;
const std::filesystem::path kFox =
    std::filesystem::path(SKITTER_SHARED_DIR) / "testdata/models/Fox.glb";
constexpr float kHalfPi = 1.57079632679f;

// body (root, at (0,1,0)) -> hip (1,0,0) -> knee (1,0,0 along the hip) -> foot 1 below the knee,
// plus an unbound tail. The hip's bind rotation is a 90 degree twist about its bone (+X), so its
// local +Y points along world +Z: the twist a retargeter must keep.
struct TwoBoneLeg {
  assets::Model model;
  BoundRig rig;
};

TwoBoneLeg make_two_bone_leg() {
  TwoBoneLeg t;
  assets::Model& m = t.model;
  auto add = [&](const std::string& name, int parent, glm::vec3 translation, glm::quat rotation) {
    assets::Node node;
    node.name = name;
    node.parent = parent;
    node.trs.translation = translation;
    node.trs.rotation = rotation;
    m.nodes.push_back(node);
    const int index = static_cast<int>(m.nodes.size()) - 1;
    if (parent >= 0) m.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
    return index;
  };
  const glm::quat id(1.0f, 0.0f, 0.0f, 0.0f);
  const glm::quat twist = glm::angleAxis(kHalfPi, glm::vec3(1, 0, 0));
  const int body = add("body", -1, {0, 1, 0}, id);
  const int hip = add("hip", body, {1, 0, 0}, twist);
  const int knee = add("knee", hip, {1, 0, 0}, id);
  // In the twisted frame, local +Z is world -Y: the foot hangs 1 below the knee.
  const int foot = add("foot", knee, {0, 0, 1}, id);
  const glm::quat tail_rotation = glm::angleAxis(0.3f, glm::vec3(0, 0, 1));
  const int tail = add("tail", body, {-1, 0, 0}, tail_rotation);
  assets::Skin skin;
  skin.joints = {body, hip, knee, foot, tail};
  skin.inverse_bind_matrices.assign(5, glm::mat4(1.0f));
  m.skins.push_back(skin);
  assets::Scene scene;
  scene.root_nodes = {body};
  m.scenes.push_back(scene);
  assets::order_scene_nodes(m);

  BoundRig& r = t.rig;
  r.model = "two_bone_leg";
  r.skin = 0;
  r.body_node = body;
  r.body_origin = {0, 1, 0};
  BoundLeg leg;
  leg.nodes = {hip, knee, foot};
  leg.joints = {"hip", "knee", "foot"};
  leg.solved = {0, 1, 2};
  r.legs.push_back(leg);
  return t;
}

// The one leg's solved joints hip, knee, foot, under the body at (0, 1, 0), unturned.
anim::CreaturePose one_leg_pose(const glm::vec3& hip, const glm::vec3& knee,
                                const glm::vec3& foot) {
  anim::CreaturePose pose;
  pose.body_position = {0, 1, 0};
  pose.leg_count = 1;
  pose.legs[0].joint_count = 3;
  pose.legs[0].joints[0] = hip;
  pose.legs[0].joints[1] = knee;
  pose.legs[0].joints[2] = foot;
  return pose;
}

glm::vec3 world_position(const Retargeter& r, int node) {
  return glm::vec3(r.globals()[static_cast<std::size_t>(node)][3]);
}

TEST(Retarget, TheBindPoseGivesTheBindLocals) {
  const TwoBoneLeg t = make_two_bone_leg();
  Retargeter r(t.model, t.rig);
  r.apply(one_leg_pose({1, 1, 0}, {2, 1, 0}, {2, 0, 0}));
  for (std::size_t i = 0; i < t.model.nodes.size(); ++i) {
    const assets::Trs& want = t.model.nodes[i].trs;
    const assets::Trs& got = r.pose().local[i];
    EXPECT_NEAR(std::abs(glm::dot(got.rotation, want.rotation)), 1.0f, 1e-6f) << i;
    EXPECT_VEC3_WITHIN(got.translation, want.translation, 1e-6f) << t.model.nodes[i].name;
  }
}

TEST(Retarget, ABoneTurnedBy90DegreesKeepsItsTwist) {
  const TwoBoneLeg t = make_two_bone_leg();
  Retargeter r(t.model, t.rig);
  // The thigh turns from +X to +Z (90 degrees about -Y); the shin still hangs straight down.
  r.apply(one_leg_pose({1, 1, 0}, {1, 1, 1}, {1, 0, 1}));
  // Hand-worked: hip = rot(-Y, 90) * rot(X, 90): local X -> world +Z (the bone), local Y (bind
  // world +Z, the twist) -> world -X, local Z (bind world -Y) -> world -Y.
  const glm::quat hip = r.pose().local[1].rotation;
  EXPECT_VEC3_WITHIN(hip * glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), 1e-6f) << "hip x";
  EXPECT_VEC3_WITHIN(hip * glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0), 1e-6f) << "hip y";
  EXPECT_VEC3_WITHIN(hip * glm::vec3(0, 0, 1), glm::vec3(0, -1, 0), 1e-6f) << "hip z";
  // The knee's bone already points where the solver wants it under the turned hip: no turn.
  EXPECT_NEAR(std::abs(r.pose().local[2].rotation.w), 1.0f, 1e-6f);
  EXPECT_VEC3_WITHIN(world_position(r, 2), glm::vec3(1, 1, 1), 1e-6f) << "knee";
  EXPECT_VEC3_WITHIN(world_position(r, 3), glm::vec3(1, 0, 1), 1e-6f) << "foot";
  // The leaf (the foot) keeps its bind orientation relative to the (unturned) body: world
  // rotation twist, so its local rotation undoes the hip's turn.
  const glm::quat foot_world = hip * r.pose().local[2].rotation * r.pose().local[3].rotation;
  EXPECT_NEAR(std::abs(glm::dot(foot_world, glm::angleAxis(kHalfPi, glm::vec3(1, 0, 0)))), 1.0f,
              1e-6f);
  // The unbound tail keeps its bind pose.
  EXPECT_NEAR(std::abs(glm::dot(r.pose().local[4].rotation, t.model.nodes[4].trs.rotation)), 1.0f,
              1e-6f);
}

TEST(Retarget, TheBodyJointFollowsTheSimulatedBody) {
  const TwoBoneLeg t = make_two_bone_leg();
  Retargeter r(t.model, t.rig);
  // Moved to (5, 1.5, 0) and turned 90 degrees about +Y; the leg moves along rigidly: +X -> -Z.
  anim::CreaturePose pose = one_leg_pose({5, 1.5f, -1}, {5, 1.5f, -2}, {5, 0.5f, -2});
  pose.body_position = {5, 1.5f, 0};
  pose.body_orientation = glm::angleAxis(kHalfPi, glm::vec3(0, 1, 0));
  r.apply(pose);
  const glm::quat body = r.pose().local[0].rotation;
  EXPECT_NEAR(std::abs(glm::dot(body, pose.body_orientation)), 1.0f, 1e-6f);
  EXPECT_VEC3_WITHIN(r.pose().local[0].translation, glm::vec3(5, 1.5f, 0), 1e-6f)
      << "body translation";
  // The leg only rode along: its locals are the bind ones.
  for (int i = 1; i <= 4; ++i) {
    EXPECT_NEAR(std::abs(glm::dot(r.pose().local[static_cast<std::size_t>(i)].rotation,
                                  t.model.nodes[static_cast<std::size_t>(i)].trs.rotation)),
                1.0f, 1e-6f)
        << i;
  }
  EXPECT_VEC3_WITHIN(world_position(r, 3), glm::vec3(5, 0.5f, -2), 1e-6f) << "foot";
  EXPECT_VEC3_WITHIN(world_position(r, 4), glm::vec3(5, 1.5f, 1), 1e-6f) << "tail";
}

struct WalkCase {
  std::filesystem::path file;
};

class RetargetWalk : public ::testing::TestWithParam<WalkCase> {};

// Walks the hills for 5 s at 60 Hz and checks every step: the core correctness property.
TEST_P(RetargetWalk, SolvedJointsAndBodyJointMatchTheSimulation) {
  const assets::Model model = assets::load_gltf(GetParam().file);
  const RigCreature c = bind_creature(model);
  const physics::MeshCollider ground(
      physics::Heightfield(physics::terrain_desc_from_name("hills", 3)));
  anim::Spider spider(c.creature, ground, glm::vec3(0.0f), 0.0f);
  Retargeter r(model, c.rig);
  const float tol = 1e-4f * c.rig.leg_length_mean;
  const float dt = 1.0f / 60.0f;
  float worst = 0.0f;
  for (int step = 1; step <= 300; ++step) {
    const float s = static_cast<float>(step) * dt;
    // Ahead and curving, so legs turn in every direction.
    spider.controller().set_target(
        glm::vec3(std::sin(0.3f * s), 0.0f, s) * c.creature->config.walk_speed, 0.3f * s);
    spider.step(dt);
    const anim::CreaturePose& pose = spider.pose();
    r.apply(pose);
    for (std::size_t l = 0; l < c.rig.legs.size(); ++l) {
      const BoundLeg& leg = c.rig.legs[l];
      ASSERT_EQ(pose.legs[l].joint_count, static_cast<int>(leg.solved.size()));
      for (std::size_t k = 0; k < leg.solved.size(); ++k) {
        const int node = leg.nodes[static_cast<std::size_t>(leg.solved[k])];
        const float d = glm::distance(world_position(r, node), pose.legs[l].joints[k]);
        worst = std::max(worst, d);
        ASSERT_LE(d, tol) << "step " << step << " leg " << l << " joint " << leg.joints[k];
      }
    }
    const glm::vec3 body = pose.body_position + pose.body_orientation * c.rig.body_joint_local;
    ASSERT_LE(glm::distance(world_position(r, c.rig.body_node), body), tol) << "step " << step;
  }
  RecordProperty("worst_joint_error_over_leg_length",
                 std::to_string(worst / c.rig.leg_length_mean));
}

INSTANTIATE_TEST_SUITE_P(Models, RetargetWalk,
                         ::testing::Values(WalkCase{kRigsDir / "hexapod_cm.glb"},
                                           WalkCase{kRigsDir / "quadruped_tail.glb"},
                                           WalkCase{kRigsDir / "octopod_ik.glb"}, WalkCase{kFox}),
                         [](const auto& info) { return info.param.file.stem().string(); });

}  // namespace
}  // namespace skitter::rig
