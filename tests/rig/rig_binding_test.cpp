// Rig binding: the legs and body found on the Blender rigs (asserted against
// assets/rigs/expected_bindings.json), on Fox.glb (expectations from its node names), on tiny
// hand-built rigs, with names and globs, and the one error for every model that cannot be bound.

#include "skitter/rig/rig_binding.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rig_test_models.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/rig/rig_bind_error.hpp"

namespace skitter::rig {
namespace {

using testing::add_leg;
using testing::add_toed_leg;
using testing::add_vertex;
using testing::JointSpec;
using testing::make_rig_model;

const std::filesystem::path kRigsDir = SKITTER_RIGS_DIR;
const std::filesystem::path kFox =
    std::filesystem::path(SKITTER_SHARED_DIR) / "testdata/models/Fox.glb";

struct ExpectedLeg {
  std::vector<std::string> joints;
  int side;          // +1 left, -1 right
  std::string knee;  // up, forward, backward
};

// Checks the binding against legs listed as pairs front to back, left first.
void expect_legs(const BoundRig& rig, const std::vector<ExpectedLeg>& expected) {
  const std::string why = explain(rig);
  ASSERT_EQ(rig.legs.size(), expected.size()) << why;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const BoundLeg& leg = rig.legs[i];
    EXPECT_EQ(leg.joints, expected[i].joints) << "leg " << i << "\n" << why;
    EXPECT_EQ(leg.side, expected[i].side) << "leg " << i << "\n" << why;
    EXPECT_EQ(leg.pair, static_cast<int>(i ^ 1u)) << "leg " << i << "\n" << why;
    EXPECT_EQ(leg.layout.bone_count, static_cast<int>(expected[i].joints.size()) - 1);
    const glm::vec3 k = leg.layout.knee_direction;
    if (expected[i].knee == "up") {
      EXPECT_GT(k.y, 0.3f) << "leg " << i << "\n" << why;
    } else if (expected[i].knee == "forward") {
      EXPECT_GT(k.z, 0.3f) << "leg " << i << "\n" << why;
    } else {
      ASSERT_EQ(expected[i].knee, "backward");
      EXPECT_LT(k.z, -0.3f) << "leg " << i << "\n" << why;
    }
    // Body space: left legs at +X, the home point on the ground below the body.
    EXPECT_EQ(leg.layout.hip_local.x > 0.0f, expected[i].side > 0) << "leg " << i;
    EXPECT_LT(leg.layout.home_local.y, -0.5f * rig.rest_height) << "leg " << i;
    if (i >= 2) {
      EXPECT_GT(rig.legs[i - 2].layout.hip_local.z, leg.layout.hip_local.z) << "front to back";
    }
  }
}

class BlenderRigBinding : public ::testing::TestWithParam<std::string> {};

TEST_P(BlenderRigBinding, FindsExactlyTheExpectedLegs) {
  std::ifstream in(kRigsDir / "expected_bindings.json");
  const nlohmann::json doc = nlohmann::json::parse(in);
  nlohmann::json expected;
  for (const auto& r : doc.at("rigs"))
    if (r.at("file") == GetParam()) expected = r;
  ASSERT_FALSE(expected.is_null());
  const assets::Model model = assets::load_gltf(kRigsDir / GetParam());
  const BoundRig rig = bind_rig(model);
  EXPECT_EQ(rig.body_joint, expected.at("body_joint").get<std::string>()) << explain(rig);
  std::vector<ExpectedLeg> legs;
  for (const auto& pair : expected.at("legs")) {
    const std::string knee = pair.at("knee");
    legs.push_back({pair.at("left").get<std::vector<std::string>>(), 1, knee});
    legs.push_back({pair.at("right").get<std::vector<std::string>>(), -1, knee});
  }
  expect_legs(rig, legs);
  // Every weighted decoy is in a rejected chain or is the body's kin, never in a leg; the
  // unweighted ones are ignored.
  for (const auto& decoy : expected.at("weighted_decoys")) {
    for (const BoundLeg& leg : rig.legs)
      for (const std::string& j : leg.joints) EXPECT_NE(j, decoy.get<std::string>());
  }
  for (const auto& decoy : expected.at("unweighted_decoys")) {
    EXPECT_NE(
        std::find(rig.ignored_joints.begin(), rig.ignored_joints.end(), decoy.get<std::string>()),
        rig.ignored_joints.end())
        << decoy;
  }
  // The bind pose stands on y = 0 (README): the ground and the rest height come out in metres.
  EXPECT_NEAR(rig.ground_y, 0.0f, 1e-3f * rig.leg_length_mean);
  EXPECT_GT(rig.rest_height, 0.0f);
  for (const BoundLeg& leg : rig.legs)
    EXPECT_NEAR(leg.layout.home_local.y, -rig.rest_height, 1e-3f * leg.length);
}

INSTANTIATE_TEST_SUITE_P(Rigs, BlenderRigBinding,
                         ::testing::Values("hexapod_cm.glb", "quadruped_tail.glb",
                                           "octopod_ik.glb"),
                         [](const auto& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

// The hexapod is in centimetres under a 0.01 scale, about 24 cm across the feet: its legs are
// centimetres long in metres, not metres.
TEST(RigBinding, CentimetreRigIsMeasuredInMetres) {
  const BoundRig rig = bind_rig(assets::load_gltf(kRigsDir / "hexapod_cm.glb"));
  EXPECT_GT(rig.leg_length_mean, 0.03f);
  EXPECT_LT(rig.leg_length_mean, 0.3f);
  float span = 0.0f;
  for (const BoundLeg& leg : rig.legs) span = std::max(span, std::abs(leg.layout.home_local.x));
  EXPECT_NEAR(2.0f * span, 0.24f, 0.05f);
}

// Fox.glb (Khronos sample, re-exported by Blender): from its node names, the skeleton is
// b_Root > b_Hip > {b_Spine01 > b_Spine02 > {b_Neck > b_Head, b_LeftUpperArm > b_LeftForeArm >
// b_LeftHand, b_RightUpperArm > ...}, b_LeftLeg01 > b_LeftLeg02 > b_LeftFoot01 > b_LeftFoot02,
// b_RightLeg01 > ..., b_Tail01 > b_Tail02 > b_Tail03}. So the legs are the two arm chains (front,
// 2 bones to the hand) and the two leg chains (hind, digitigrade: thigh, shin, hock to the toe,
// 3 bones), and b_Hip is the deepest joint every leg hangs from. A fox's elbow points backwards and
// its hind knee (stifle) forwards; "Left" is the fox's own left. The tail, neck and head are not
// legs, nor are the four static display meshes.
TEST(RigBinding, FoxBindsItsFourLegs) {
  const BoundRig rig = bind_rig(assets::load_gltf(kFox));
  EXPECT_EQ(rig.body_joint, "b_Hip") << explain(rig);
  expect_legs(
      rig, {{{"b_LeftUpperArm", "b_LeftForeArm", "b_LeftHand"}, 1, "backward"},
            {{"b_RightUpperArm", "b_RightForeArm", "b_RightHand"}, -1, "backward"},
            {{"b_LeftLeg01", "b_LeftLeg02", "b_LeftFoot01", "b_LeftFoot02"}, 1, "forward"},
            {{"b_RightLeg01", "b_RightLeg02", "b_RightFoot01", "b_RightFoot02"}, -1, "forward"}});
  // Blender dropped the bone tails: the front leaves are wrists well above the paws they carry,
  // so the feet stand on the lowest skinned geometry, not on the lowest leaf joint.
  EXPECT_NEAR(rig.ground_y, rig.lowest_skinned_y, 1e-6f);
  EXPECT_GT(rig.legs[0].layout.tip_clearance, 0.1f * rig.legs[0].length);
  EXPECT_GT(rig.legs[1].layout.tip_clearance, 0.1f * rig.legs[1].length);
}

TEST(RigBinding, ExplainNamesTheBodyEveryLegAndEveryRejectedChain) {
  const BoundRig rig = bind_rig(assets::load_gltf(kRigsDir / "quadruped_tail.glb"));
  const std::string text = explain(rig);
  EXPECT_NE(text.find("body joint: body"), std::string::npos) << text;
  EXPECT_NE(text.find("leg_hr_1, leg_hr_2, leg_hr_3, leg_hr_4"), std::string::npos) << text;
  EXPECT_NE(text.find("tail_1, tail_2, tail_3, tail_4: does not"), std::string::npos) << text;
  EXPECT_NE(text.find("antenna_l_1"), std::string::npos) << text;
  EXPECT_NE(text.find("knee towards"), std::string::npos) << text;
}

// --- Names and globs ------------------------------------------------------------------------

TEST(RigBinding, NamesAndGlobsOverrideDetection) {
  const assets::Model model = assets::load_gltf(kRigsDir / "hexapod_cm.glb");
  anim::RigBinding names;
  names.body_joint = "Thor*";
  // Two legs only, one by a single glob for the whole chain, one by exact names.
  names.leg_joints = {{"LegHind.R*"}, {"LegHind.L", "LegHind.L.001", "LegHind.L.002"}};
  const BoundRig rig = bind_rig(model, names);
  EXPECT_EQ(rig.body_joint, "Thorax");
  expect_legs(rig, {{{"LegHind.L", "LegHind.L.001", "LegHind.L.002"}, 1, "up"},
                    {{"LegHind.R", "LegHind.R.001", "LegHind.R.002"}, -1, "up"}});
}

TEST(RigBinding, NamedLegsMayBeWhatDetectionWouldReject) {
  // The quadruped's mandible-like antennae are not legs, but a creature file may say otherwise;
  // here the tail and the front legs, to check the patterns are taken as given.
  const assets::Model model = assets::load_gltf(kRigsDir / "quadruped_tail.glb");
  anim::RigBinding names;
  names.body_joint = "body";
  names.leg_joints = {{"leg_fl_?"}, {"leg_fr_1", "leg_fr_[!]*"}};
  EXPECT_THROW(bind_rig(model, names), RigBindError);  // no character classes: no match
  names.leg_joints = {{"leg_fl_?"}, {"leg_fr_1", "leg_fr_*"}};
  const BoundRig rig = bind_rig(model, names);
  ASSERT_EQ(rig.legs.size(), 2u);
  EXPECT_EQ(rig.legs[0].joints,
            (std::vector<std::string>{"leg_fl_1", "leg_fl_2", "leg_fl_3", "leg_fl_4"}));
  EXPECT_EQ(rig.legs[1].joints,
            (std::vector<std::string>{"leg_fr_1", "leg_fr_2", "leg_fr_3", "leg_fr_4"}));
}

void expect_bind_error(const assets::Model& model, const anim::RigBinding& names,
                       const std::string& needle) {
  try {
    (void)bind_rig(model, names);
    ADD_FAILURE() << "no error for " << needle;
  } catch (const RigBindError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(model.source_name + ": cannot bind a creature: ", 0), 0u) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(RigBinding, BadNamesGiveOneErrorNamingTheModel) {
  const assets::Model model = assets::load_gltf(kRigsDir / "octopod_ik.glb");
  anim::RigBinding names;
  names.body_joint = "nobody";
  expect_bind_error(model, names, "rig body \"nobody\" matches no joint");
  names.body_joint = "L1_*";
  expect_bind_error(model, names, "matches 4 joints");
  names.body_joint = "";
  names.leg_joints = {{"L1_*"}, {"R1_femur", "L1_tip"}};
  expect_bind_error(model, names, "rig leg 1: the joints R1_femur, L1_tip are not one chain");
  names.leg_joints = {{"L1_*"}, {"R1_femur", "R1_tibia"}};
  expect_bind_error(model, names, "rig leg 1: a leg needs at least 3 joints");
}

// --- Hand-built rigs ------------------------------------------------------------------------

// A biped: pelvis with two legs, a spine, arms hanging halfway down. Only the legs are legs.
TEST(RigBinding, BipedHasTwoLegsAndNoArms) {
  std::vector<JointSpec> j{{"pelvis", "", {0.0f, 1.0f, 0.0f}},
                           {"thigh_l", "pelvis", {0.1f, 1.0f, 0.0f}},
                           {"shin_l", "thigh_l", {0.1f, 0.5f, 0.05f}},
                           {"foot_l", "shin_l", {0.1f, 0.0f, 0.0f}},
                           {"thigh_r", "pelvis", {-0.1f, 1.0f, 0.0f}},
                           {"shin_r", "thigh_r", {-0.1f, 0.5f, 0.05f}},
                           {"foot_r", "shin_r", {-0.1f, 0.0f, 0.0f}},
                           {"spine", "pelvis", {0.0f, 1.3f, 0.0f}},
                           {"chest", "spine", {0.0f, 1.5f, 0.0f}},
                           {"head", "chest", {0.0f, 1.7f, 0.0f}},
                           {"arm_l", "chest", {0.2f, 1.5f, 0.0f}},
                           {"forearm_l", "arm_l", {0.2f, 1.2f, -0.03f}},
                           {"hand_l", "forearm_l", {0.2f, 0.9f, 0.0f}},
                           {"arm_r", "chest", {-0.2f, 1.5f, 0.0f}},
                           {"forearm_r", "arm_r", {-0.2f, 1.2f, -0.03f}},
                           {"hand_r", "forearm_r", {-0.2f, 0.9f, 0.0f}}};
  const BoundRig rig = bind_rig(make_rig_model("biped", j));
  EXPECT_EQ(rig.body_joint, "pelvis");
  expect_legs(rig, {{{"thigh_l", "shin_l", "foot_l"}, 1, "forward"},
                    {{"thigh_r", "shin_r", "foot_r"}, -1, "forward"}});
  EXPECT_NEAR(rig.rest_height, 1.0f, 1e-5f);
  EXPECT_NEAR(rig.legs[0].length, 2.0f * std::sqrt(0.5f * 0.5f + 0.05f * 0.05f), 1e-5f);
  EXPECT_EQ(rig.rejected.size(), 3u) << explain(rig);  // two arms, the head
}

// Paws: the front legs' leaf joints (wrists) stand 0.1 m above the ground and each carries a
// paw vertex on it; the hind legs end on the ground. The front tips are held 0.1 m up, the
// ground is the paws' and the hind legs', and the contact point is the paw's.
TEST(RigBinding, APawBelowTheLeafJointIsTheTipClearance) {
  std::vector<JointSpec> j{{"body", "", {0.0f, 0.5f, 0.0f}}};
  add_leg(j, "front_l", "body", {0.1f, 0.5f, 0.3f}, 1.0f);
  add_leg(j, "front_r", "body", {-0.1f, 0.5f, 0.3f}, -1.0f);
  add_leg(j, "hind_l", "body", {0.1f, 0.5f, -0.3f}, 1.0f);
  add_leg(j, "hind_r", "body", {-0.1f, 0.5f, -0.3f}, -1.0f);
  for (JointSpec& s : j)
    if (s.name.rfind("front", 0) == 0 && s.name.back() == '3') s.world.y = 0.1f;
  assets::Model model = make_rig_model("pawed", j);
  add_vertex(model, "front_l_3", {0.45f, 0.0f, 0.32f});
  add_vertex(model, "front_r_3", {-0.45f, 0.0f, 0.32f});
  add_vertex(model, "hind_l_3", {0.45f, 0.004f, -0.3f});  // 4 mm: under 1% of the leg, ignored
  const BoundRig rig = bind_rig(model);
  ASSERT_EQ(rig.legs.size(), 4u) << explain(rig);
  EXPECT_NEAR(rig.ground_y, 0.0f, 1e-6f);
  EXPECT_NEAR(rig.rest_height, 0.5f, 1e-6f);
  for (const BoundLeg& leg : rig.legs) {
    const bool front = leg.joints[0].rfind("front", 0) == 0;
    EXPECT_NEAR(leg.layout.tip_clearance, front ? 0.1f : 0.0f, 1e-6f) << leg.joints[0];
    // The home point is the foothold under the tip: the tip's body-space y less the clearance.
    EXPECT_NEAR(leg.layout.home_local.y, -0.5f, 1e-6f) << leg.joints[0];
    EXPECT_NEAR(leg.rest_height, 0.5f, 1e-6f);
  }
  EXPECT_NE(explain(rig).find("its tip carries a paw reaching 0.1 m lower"), std::string::npos)
      << explain(rig);
}

// Branched feet: each foot's 3 toes lie on the ground. A leg is hip, knee, ankle and its lowest
// toe; the other two toes stay unbound and are listed with it, not rejected.
TEST(RigBinding, BranchedFeetBindThroughTheLowestToe) {
  std::vector<JointSpec> j{{"body", "", {0.0f, 0.5f, 0.0f}},
                           {"head", "body", {0.0f, 0.55f, 0.45f}}};
  // Front feet: the outer (shortest) toe's tip is lowest. Hind feet: all tips on the ground,
  // the tie goes to the longest toe, the middle one.
  const glm::vec3 front_tips(0.0f, 0.005f, 0.005f);
  add_toed_leg(j, "fl", "body", {0.15f, 0.5f, 0.3f}, 1.0f, front_tips);
  add_toed_leg(j, "fr", "body", {-0.15f, 0.5f, 0.3f}, -1.0f, front_tips);
  add_toed_leg(j, "hl", "body", {0.15f, 0.5f, -0.3f}, 1.0f);
  add_toed_leg(j, "hr", "body", {-0.15f, 0.5f, -0.3f}, -1.0f);
  const BoundRig rig = bind_rig(make_rig_model("toed", j));
  const std::string why = explain(rig);
  EXPECT_EQ(rig.body_joint, "body") << why;
  auto leg = [](const std::string& p, const std::string& toe) {
    return std::vector<std::string>{p + "_hip", p + "_knee", p + "_ankle", p + "_" + toe + "_1",
                                    p + "_" + toe + "_2"};
  };
  expect_legs(rig, {{leg("fl", "a"), 1, "forward"},
                    {leg("fr", "a"), -1, "forward"},
                    {leg("hl", "b"), 1, "forward"},
                    {leg("hr", "b"), -1, "forward"}});
  ASSERT_EQ(rig.legs.size(), 4u);
  using Toes = std::vector<std::vector<std::string>>;
  EXPECT_EQ(rig.legs[0].toes, (Toes{{"fl_b_1", "fl_b_2"}, {"fl_c_1", "fl_c_2"}})) << why;
  EXPECT_EQ(rig.legs[1].toes, (Toes{{"fr_b_1", "fr_b_2"}, {"fr_c_1", "fr_c_2"}})) << why;
  EXPECT_EQ(rig.legs[2].toes, (Toes{{"hl_a_1", "hl_a_2"}, {"hl_c_1", "hl_c_2"}})) << why;
  EXPECT_EQ(rig.legs[3].toes, (Toes{{"hr_a_1", "hr_a_2"}, {"hr_c_1", "hr_c_2"}})) << why;
  EXPECT_NEAR(rig.ground_y, 0.0f, 1e-6f);
  // Only the head is rejected: no toe is a chain of its own.
  ASSERT_EQ(rig.rejected.size(), 1u) << why;
  EXPECT_EQ(rig.rejected[0].joints, (std::vector<std::string>{"head"}));
  EXPECT_NE(why.find("toes of leg 0 (unbound, they follow the foot's joint): fl_b_1, fl_b_2; "
                     "fl_c_1, fl_c_2"),
            std::string::npos)
      << why;
}

// A biped with toed feet and fingered hands on arms held out level: the hands branch like feet,
// but the arm does not go down to the ground, so it is rejected with its fingers named.
TEST(RigBinding, FingersOnRaisedArmsAreNotFeet) {
  std::vector<JointSpec> j{{"pelvis", "", {0.0f, 1.0f, 0.0f}},
                           {"spine", "pelvis", {0.0f, 1.3f, 0.0f}},
                           {"chest", "spine", {0.0f, 1.5f, 0.0f}},
                           {"head", "chest", {0.0f, 1.7f, 0.0f}}};
  add_toed_leg(j, "l", "pelvis", {0.1f, 1.0f, 0.0f}, 1.0f);
  add_toed_leg(j, "r", "pelvis", {-0.1f, 1.0f, 0.0f}, -1.0f);
  for (const float side : {1.0f, -1.0f}) {
    const std::string p = side > 0 ? "arm_l" : "arm_r";
    j.push_back({p, "chest", {side * 0.2f, 1.5f, 0.0f}});
    j.push_back({p + "_fore", p, {side * 0.5f, 1.55f, -0.03f}});
    j.push_back({p + "_hand", p + "_fore", {side * 0.8f, 1.5f, 0.0f}});
    for (int f = 0; f < 3; ++f) {
      const std::string n = p + "_finger" + std::to_string(f);
      const float z = 0.03f * static_cast<float>(f - 1);
      j.push_back({n + "_1", p + "_hand", {side * 0.85f, 1.5f, z}});
      j.push_back({n + "_2", n + "_1", {side * 0.9f, 1.49f, z}});
    }
  }
  const BoundRig rig = bind_rig(make_rig_model("handed", j));
  const std::string why = explain(rig);
  ASSERT_EQ(rig.legs.size(), 2u) << why;
  EXPECT_EQ(rig.legs[0].joints.front(), "l_hip") << why;
  EXPECT_EQ(rig.legs[1].joints.front(), "r_hip") << why;
  for (const BoundLeg& leg : rig.legs) EXPECT_EQ(leg.toes.size(), 2u) << why;
  ASSERT_EQ(rig.rejected.size(), 3u) << why;  // two arms, the head
  int arms = 0;
  for (const RejectedChain& r : rig.rejected) {
    if (r.joints.front().rfind("arm_", 0) != 0) continue;
    ++arms;
    EXPECT_EQ(r.joints.size(), 5u) << why;  // arm, forearm, hand, one finger
    EXPECT_NE(r.reason.find("does not go down to the ground"), std::string::npos) << why;
    EXPECT_NE(r.reason.find("with the toe " + r.joints.front() + "_finger"), std::string::npos)
        << why;
  }
  EXPECT_EQ(arms, 2) << why;
}

// Legs that are separate roots beside the body (no joint above them) bind to the body.
TEST(RigBinding, SeparateRootLegsBindToTheNearestBody) {
  std::vector<JointSpec> j{{"tail_root", "", {0.0f, 0.4f, -0.6f}},
                           {"tail_tip", "tail_root", {0.0f, 0.5f, -0.9f}},
                           {"body", "", {0.0f, 0.4f, 0.0f}},
                           {"head", "body", {0.0f, 0.45f, 0.3f}}};
  add_leg(j, "fl", "", {0.1f, 0.4f, 0.2f}, 1.0f);
  add_leg(j, "fr", "", {-0.1f, 0.4f, 0.2f}, -1.0f);
  add_leg(j, "hl", "", {0.1f, 0.4f, -0.2f}, 1.0f);
  add_leg(j, "hr", "", {-0.1f, 0.4f, -0.2f}, -1.0f);
  const BoundRig rig = bind_rig(make_rig_model("roots", j));
  EXPECT_EQ(rig.body_joint, "body") << explain(rig);
  expect_legs(rig, {{{"fl_1", "fl_2", "fl_3"}, 1, "up"},
                    {{"fr_1", "fr_2", "fr_3"}, -1, "up"},
                    {{"hl_1", "hl_2", "hl_3"}, 1, "up"},
                    {{"hr_1", "hr_2", "hr_3"}, -1, "up"}});
}

// Seven bones to the ground: the solver gets 5 bones, merging the straightest interior joints;
// the binding keeps every joint and says which are solved.
TEST(RigBinding, ChainLongerThanFiveBonesIsMerged) {
  std::vector<JointSpec> j{{"body", "", {0.0f, 0.7f, 0.0f}}};
  for (const float side : {1.0f, -1.0f}) {
    const std::string p = side > 0 ? "l" : "r";
    // An arch of 7 bones: out and up, then five straight segments down (their middle joints on a
    // straight line are merged first), then the tip.
    j.push_back({p + "0", "body", {side * 0.1f, 0.7f, 0.0f}});
    j.push_back({p + "1", p + "0", {side * 0.3f, 0.9f, 0.0f}});
    for (int k = 2; k <= 6; ++k) {
      const float t = static_cast<float>(k - 1) / 5.0f;  // 0.2 .. 1.0 along a straight line
      j.push_back({p + std::to_string(k),
                   p + std::to_string(k - 1),
                   {side * (0.3f + 0.2f * t), 0.9f - 0.8f * t, 0.0f}});
    }
    j.push_back({p + "7", p + "6", {side * 0.55f, 0.0f, 0.0f}});
  }
  const BoundRig rig = bind_rig(make_rig_model("long", j));
  ASSERT_EQ(rig.legs.size(), 2u) << explain(rig);
  const BoundLeg& leg = rig.legs[0];
  EXPECT_EQ(leg.joints.size(), 8u);
  EXPECT_EQ(leg.layout.bone_count, 5);
  // Kept: the hip, the arch's top (a corner), the tip and the one before it (a corner too).
  EXPECT_EQ(leg.solved.front(), 0);
  EXPECT_EQ(leg.solved[1], 1);
  EXPECT_EQ(leg.solved.back(), 7);
  EXPECT_EQ(leg.solved[leg.solved.size() - 2], 6);
  // Merging joints on a straight line keeps the length.
  const float expected = std::sqrt(0.08f) + std::sqrt(0.2f * 0.2f + 0.8f * 0.8f) +
                         std::sqrt(0.05f * 0.05f + 0.1f * 0.1f);
  EXPECT_NEAR(leg.length, expected, 1e-4f);
}

// IK targets on the feet with no weights, under an unweighted control root, are not legs.
TEST(RigBinding, UnweightedControlBonesAreIgnored) {
  std::vector<JointSpec> j{{"ctrl", "", {0.0f, 0.0f, 0.0f}, false},
                           {"body", "ctrl", {0.0f, 0.4f, 0.0f}}};
  add_leg(j, "l", "body", {0.1f, 0.4f, 0.0f}, 1.0f);
  add_leg(j, "r", "body", {-0.1f, 0.4f, 0.0f}, -1.0f);
  j.push_back({"ik_l", "ctrl", {0.45f, 0.0f, 0.0f}, false});
  j.push_back({"ik_l_end", "ik_l", {0.45f, 0.0f, 0.1f}, false});
  j.push_back({"pole_l", "ctrl", {0.3f, 0.6f, 0.0f}, false});
  const BoundRig rig = bind_rig(make_rig_model("ik", j));
  EXPECT_EQ(rig.body_joint, "body");
  expect_legs(rig, {{{"l_1", "l_2", "l_3"}, 1, "up"}, {{"r_1", "r_2", "r_3"}, -1, "up"}});
  EXPECT_EQ(rig.ignored_joints, (std::vector<std::string>{"ctrl", "ik_l", "ik_l_end", "pole_l"}));
}

// --- Models that cannot be bound ------------------------------------------------------------

TEST(RigBindingErrors, NoSkin) {
  assets::Model model = assets::load_gltf(kRigsDir / "hexapod_cm.glb");
  for (assets::Node& n : model.nodes) n.skin = -1;
  expect_bind_error(model, {}, "no skin");
}

TEST(RigBindingErrors, NoWeights) {
  std::vector<JointSpec> j{{"body", "", {0.0f, 0.4f, 0.0f}, false}};
  add_leg(j, "l", "body", {0.1f, 0.4f, 0.0f}, 1.0f);
  add_leg(j, "r", "body", {-0.1f, 0.4f, 0.0f}, -1.0f);
  for (JointSpec& s : j) s.weighted = false;
  expect_bind_error(make_rig_model("unweighted", j), {}, "no vertex is weighted");
}

TEST(RigBindingErrors, NoLegs) {
  // A snake: one chain lying along the ground, and a head up.
  std::vector<JointSpec> j{{"s0", "", {0.0f, 0.05f, 0.0f}},
                           {"s1", "s0", {0.0f, 0.05f, -0.3f}},
                           {"s2", "s1", {0.0f, 0.05f, -0.6f}},
                           {"head", "s0", {0.0f, 0.2f, 0.1f}}};
  expect_bind_error(make_rig_model("snake", j), {}, "no legs found");
}

TEST(RigBindingErrors, LegsTooShort) {
  // Legs 1 mm long under a 2 m body.
  std::vector<JointSpec> j{{"body", "", {0.0f, 0.001f, 0.0f}},
                           {"nose", "body", {0.0f, 0.001f, 1.0f}},
                           {"tail", "body", {0.0f, 0.001f, -1.0f}}};
  for (const float side : {1.0f, -1.0f}) {
    const std::string p = side > 0 ? "l" : "r";
    j.push_back({p + "1", "body", {side * 0.01f, 0.001f, 0.0f}});
    j.push_back({p + "2", p + "1", {side * 0.0105f, 0.0015f, 0.0f}});
    j.push_back({p + "3", p + "2", {side * 0.011f, 0.0f, 0.0f}});
  }
  expect_bind_error(make_rig_model("tiny_legs", j), {}, "legs too short");
}

TEST(RigBindingErrors, DegenerateBindPose) {
  std::vector<JointSpec> j{{"body", "", {0.0f, 0.0f, 0.0f}},
                           {"a", "body", {0.0f, 0.0f, 0.0f}},
                           {"b", "a", {0.0f, 0.0f, 0.0f}},
                           {"c", "b", {0.0f, 0.0f, 0.0f}}};
  expect_bind_error(make_rig_model("point", j), {}, "degenerate bind pose");
}

TEST(RigBindingErrors, NanInABindMatrix) {
  assets::Model model = assets::load_gltf(kRigsDir / "quadruped_tail.glb");
  model.skins[0].inverse_bind_matrices[3][1][2] = std::numeric_limits<float>::quiet_NaN();
  expect_bind_error(model, {}, "non-finite inverse bind matrix");
  model = assets::load_gltf(kRigsDir / "quadruped_tail.glb");
  model.nodes[static_cast<std::size_t>(model.find_node("leg_fl_2"))].trs.translation.x =
      std::numeric_limits<float>::quiet_NaN();
  expect_bind_error(model, {}, "non-finite transform");
}

TEST(RigBindingErrors, OneLegIsNotACreature) {
  std::vector<JointSpec> j{{"body", "", {0.0f, 0.4f, 0.0f}}, {"head", "body", {0.0f, 0.5f, 0.3f}}};
  add_leg(j, "l", "body", {0.1f, 0.4f, 0.0f}, 1.0f);
  expect_bind_error(make_rig_model("pogo", j), {}, "found 1 leg(s)");
}

}  // namespace
}  // namespace skitter::rig
