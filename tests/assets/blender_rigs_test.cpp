// The Blender-made test rigs (assets/rigs) load, and what assets/rigs/expected_bindings.json says
// about them holds in the files themselves: the rig binding tests assert against that JSON, so it
// is checked here against the bind pose, independently of any binding code.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "skitter/assets/animation_sampling.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/assets/scene_pose.hpp"

namespace skitter::assets {
namespace {

const std::filesystem::path kRigsDir = SKITTER_RIGS_DIR;

nlohmann::json load_expected() {
  std::ifstream in(kRigsDir / "expected_bindings.json");
  return nlohmann::json::parse(in);
}

std::vector<std::string> strings(const nlohmann::json& array) {
  return array.get<std::vector<std::string>>();
}

class BlenderRig : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const nlohmann::json doc = load_expected();
    for (const auto& r : doc.at("rigs")) {
      if (r.at("file") == GetParam()) rig_ = r;
    }
    ASSERT_FALSE(rig_.is_null()) << GetParam() << " is not in expected_bindings.json";
    model_ = load_gltf(kRigsDir / GetParam());
    ASSERT_GE(model_.default_scene, 0);
    global_ = compute_global_transforms(model_, model_.default_scene, make_rest_pose(model_));
    for (const auto& pair : rig_.at("legs")) {
      legs_.push_back(strings(pair.at("left")));
      legs_.push_back(strings(pair.at("right")));
    }
  }

  // Node index by name; at() below turns a missing name into a failed test, not a crash.
  int node(const std::string& name) const {
    const int i = model_.find_node(name);
    EXPECT_GE(i, 0) << "no node named " << name;
    return i;
  }
  const Node& node_ref(const std::string& name) const {
    return model_.nodes.at(static_cast<std::size_t>(node(name)));
  }
  glm::vec3 world(const std::string& name) const {
    return glm::vec3(global_.at(static_cast<std::size_t>(node(name)))[3]);
  }
  float leg_length(const std::vector<std::string>& leg) const {
    float length = 0.0f;
    for (std::size_t i = 1; i < leg.size(); ++i)
      length += glm::distance(world(leg[i - 1]), world(leg[i]));
    return length;
  }
  float mean_leg_length() const {
    float sum = 0.0f;
    for (const auto& leg : legs_) sum += leg_length(leg);
    return sum / static_cast<float>(legs_.size());
  }
  const Skin& skin() const {
    const Node& mesh_node = node_ref(rig_.at("skinned_mesh_node"));
    return model_.skins.at(static_cast<std::size_t>(mesh_node.skin));
  }
  // Total vertex weight each node receives from every skinned primitive in the file.
  std::map<int, double> weight_per_joint() const {
    std::map<int, double> sums;
    for (const Node& n : model_.nodes) {
      if (n.mesh < 0 || n.skin < 0) continue;
      const Skin& s = model_.skins.at(static_cast<std::size_t>(n.skin));
      for (const Primitive& p : model_.meshes.at(static_cast<std::size_t>(n.mesh)).primitives) {
        for (std::size_t v = 0; v < p.joints.size(); ++v) {
          for (int k = 0; k < 4; ++k) {
            if (p.weights[v][k] > 0.0f) sums[s.joints.at(p.joints[v][k])] += p.weights[v][k];
          }
        }
      }
    }
    return sums;
  }

  nlohmann::json rig_;
  Model model_;
  std::vector<glm::mat4> global_;
  std::vector<std::vector<std::string>> legs_;  // left, right of each pair, front to back
};

TEST_P(BlenderRig, HasOneSkinnedMeshAndItsJoints) {
  ASSERT_EQ(model_.skins.size(), 1u);
  const Node& mesh_node = node_ref(rig_.at("skinned_mesh_node"));
  ASSERT_GE(mesh_node.mesh, 0);
  ASSERT_EQ(mesh_node.skin, 0);
  for (const Primitive& p : model_.meshes.at(static_cast<std::size_t>(mesh_node.mesh)).primitives) {
    EXPECT_TRUE(p.is_skinned());
  }
  const std::set<int> joints(skin().joints.begin(), skin().joints.end());
  std::vector<std::string> names = {rig_.at("body_joint")};
  for (const auto& leg : legs_) names.insert(names.end(), leg.begin(), leg.end());
  for (const char* key : {"weighted_decoys", "unweighted_decoys"}) {
    for (const auto& n : strings(rig_.at(key))) names.push_back(n);
  }
  for (const auto& n : names) EXPECT_TRUE(joints.count(node(n))) << n << " is not a skin joint";
}

TEST_P(BlenderRig, LegsAreChainsThatEndAtLeaves) {
  const int body = node(rig_.at("body_joint"));
  const int armature = node(rig_.at("armature_node"));
  const bool under_body = rig_.at("leg_roots_under_body");
  for (const auto& leg : legs_) {
    ASSERT_GE(leg.size(), 3u) << "a leg has at least two bones";
    for (std::size_t i = 1; i < leg.size(); ++i) {
      EXPECT_EQ(node_ref(leg[i]).parent, node(leg[i - 1])) << leg[i];
    }
    EXPECT_TRUE(node_ref(leg.back()).children.empty()) << leg.back() << " is not a leaf";
    // Separate roots: the leg hangs off the armature node beside the body, not under it.
    EXPECT_EQ(node_ref(leg.front()).parent, under_body ? body : armature) << leg.front();
  }
}

TEST_P(BlenderRig, LegTipsTouchTheGroundInTheBindPose) {
  EXPECT_GT(world(rig_.at("body_joint")).y, 0.3f * mean_leg_length());
  for (const auto& leg : legs_) {
    const float length = leg_length(leg);
    EXPECT_NEAR(world(leg.back()).y, 0.0f, 1e-3f * length) << leg.back();
    for (std::size_t i = 0; i + 1 < leg.size(); ++i) {
      EXPECT_GT(world(leg[i]).y, 0.05f * length) << leg[i] << " is not above the tip";
    }
  }
}

TEST_P(BlenderRig, LegsPairByMirroredHipsFromFrontToBack) {
  const float tolerance = 1e-3f * mean_leg_length();
  float previous_z = INFINITY;
  for (std::size_t pair = 0; pair < legs_.size(); pair += 2) {
    const glm::vec3 left = world(legs_[pair].front());
    const glm::vec3 right = world(legs_[pair + 1].front());
    EXPECT_GT(left.x, 0.0f) << legs_[pair].front() << ": glTF's +X is the creature's left";
    EXPECT_NEAR(left.x, -right.x, tolerance);
    EXPECT_NEAR(left.y, right.y, tolerance);
    EXPECT_NEAR(left.z, right.z, tolerance);
    EXPECT_LT(left.z, previous_z) << "pairs are listed front (+Z) to back";
    previous_z = left.z;
  }
}

TEST_P(BlenderRig, KneesBendAsListed) {
  std::size_t leg_index = 0;
  for (const auto& pair : rig_.at("legs")) {
    const std::string knee = pair.at("knee");
    for (int side = 0; side < 2; ++side, ++leg_index) {
      const auto& leg = legs_[leg_index];
      const glm::vec3 hip = world(leg.front());
      const glm::vec3 foot = world(leg.back());
      const glm::vec3 joint = world(leg[1]);
      // The knee's offset from the straight hip-to-foot line.
      const glm::vec3 line = foot - hip;
      const float t = glm::dot(joint - hip, line) / glm::dot(line, line);
      const glm::vec3 offset = joint - (hip + t * line);
      const float length = leg_length(leg);
      if (knee == "up") {
        EXPECT_GT(offset.y, 0.1f * length) << leg[1];
        EXPECT_GT(offset.y, std::abs(offset.z)) << leg[1];
      } else if (knee == "forward" || knee == "backward") {
        const float along = knee == "forward" ? offset.z : -offset.z;
        EXPECT_GT(along, 0.1f * length) << leg[1] << " does not bend " << knee;
        EXPECT_GT(along, std::abs(offset.y)) << leg[1];
      } else {
        ADD_FAILURE() << "unknown knee direction " << knee;
      }
    }
  }
}

TEST_P(BlenderRig, ArmatureNodeCarriesTheUnitScaleAndRotation) {
  const Node& armature = node_ref(rig_.at("armature_node"));
  EXPECT_EQ(armature.parent, -1);
  const float scale = rig_.at("armature_scale");
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(armature.trs.scale[k], scale, 1e-6f * scale);
  const auto q = rig_.at("armature_rotation_xyzw").get<std::vector<float>>();
  const glm::quat expected(q.at(3), q.at(0), q.at(1), q.at(2));
  EXPECT_NEAR(std::abs(glm::dot(armature.trs.rotation, expected)), 1.0f, 1e-5f);
  // The bones are in the armature's units: a leg bone's local offset times the scale is its
  // length in metres (100 centimetres to the metre in the centimetre rig).
  const auto& leg = legs_.front();
  const float local = glm::length(node_ref(leg[1]).trs.translation);
  EXPECT_NEAR(local * scale, glm::distance(world(leg[0]), world(leg[1])), 1e-4f * local * scale);
}

TEST_P(BlenderRig, LegsAndDecoysAreWeightedAsIntended) {
  const auto weights = weight_per_joint();
  const auto weight_of = [&](const std::string& name) {
    const auto it = weights.find(node(name));
    return it == weights.end() ? 0.0 : it->second;
  };
  for (const auto& leg : legs_) {
    for (const auto& joint : leg) EXPECT_GT(weight_of(joint), 0.5) << joint;
  }
  EXPECT_GT(weight_of(rig_.at("body_joint")), 0.5);
  for (const auto& n : strings(rig_.at("weighted_decoys"))) EXPECT_GT(weight_of(n), 0.5) << n;
  for (const auto& n : strings(rig_.at("unweighted_decoys"))) EXPECT_EQ(weight_of(n), 0.0) << n;
}

TEST_P(BlenderRig, WeightedDecoysStayOffTheGround) {
  const float clearance = 0.2f * mean_leg_length();
  for (const auto& n : strings(rig_.at("weighted_decoys"))) {
    EXPECT_GT(world(n).y, clearance) << n;
  }
}

TEST_P(BlenderRig, PropsAreNotSkinned) {
  for (const auto& name : strings(rig_.at("props"))) {
    const Node& prop = node_ref(name);
    EXPECT_EQ(prop.skin, -1) << name;
    ASSERT_GE(prop.mesh, 0) << name;
    for (const Primitive& p : model_.meshes.at(static_cast<std::size_t>(prop.mesh)).primitives) {
      EXPECT_FALSE(p.is_skinned()) << name;
    }
  }
}

TEST_P(BlenderRig, IdleClipStartsAtTheBindPoseAndKeepsTheFeetPlanted) {
  const std::string name = rig_.at("idle_animation");
  const auto it = std::find_if(model_.animations.begin(), model_.animations.end(),
                               [&](const Animation& a) { return a.name == name; });
  ASSERT_NE(it, model_.animations.end()) << name;
  EXPECT_NEAR(it->duration(), 1.0f, 1e-3f);  // 30 frames at 30 fps
  const int clip = static_cast<int>(it - model_.animations.begin());
  const float tolerance = 1e-3f * mean_leg_length();
  // The clip starts at the bind pose, so a binder may play it on the joints it does not bind.
  Pose pose = make_rest_pose(model_);
  sample_animation(model_, clip, it->start_time, pose);
  const auto start = compute_global_transforms(model_, model_.default_scene, pose);
  for (const int joint : skin().joints) {
    const auto j = static_cast<std::size_t>(joint);
    EXPECT_NEAR(glm::distance(glm::vec3(start[j][3]), glm::vec3(global_[j][3])), 0.0f, tolerance)
        << model_.nodes[j].name;
  }
  // Idling, the feet stay planted (the octopod's through its IK, the others' legs do not move).
  sample_animation(model_, clip, 0.5f * (it->start_time + it->end_time), pose);
  const auto middle = compute_global_transforms(model_, model_.default_scene, pose);
  for (const auto& leg : legs_) {
    const auto tip = static_cast<std::size_t>(node(leg.back()));
    EXPECT_NEAR(glm::distance(glm::vec3(middle[tip][3]), world(leg.back())), 0.0f, tolerance)
        << leg.back();
  }
}

INSTANTIATE_TEST_SUITE_P(Rigs, BlenderRig,
                         testing::Values("hexapod_cm.glb", "quadruped_tail.glb", "octopod_ik.glb"),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

TEST(BlenderRigs, ExpectedBindingsListEveryCommittedRig) {
  std::set<std::string> on_disk;
  for (const auto& entry : std::filesystem::directory_iterator(kRigsDir)) {
    if (entry.path().extension() == ".glb") on_disk.insert(entry.path().filename().string());
  }
  const nlohmann::json doc = load_expected();  // a named copy: the loop must not outlive it
  std::set<std::string> listed;
  for (const auto& r : doc.at("rigs")) listed.insert(r.at("file").get<std::string>());
  EXPECT_EQ(on_disk, listed);
  EXPECT_EQ(listed.size(), 3u);
}

}  // namespace
}  // namespace skitter::assets
