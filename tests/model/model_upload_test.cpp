// The bridge's device-free conversion (model_upload.hpp, pose_instances.hpp): the documented
// fallbacks for valid files the renderer cannot show as written (issue 9), one clear error for
// every index it follows that is out of range, and the instances of a pose.

#include "skitter/model/model_upload.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "skitter/assets/gltf_loader.hpp"
#include "skitter/assets/scene_pose.hpp"
#include "skitter/assets/skinning.hpp"
#include "skitter/model/pose_instances.hpp"

namespace skitter::model {
namespace {

// The regression seeds written by tests/assets/fuzz/make_seeds.py: a quad with base colour factor
// (0.2, 0.8, 0.2) and a 2x2 pure red texture.
assets::Model load_seed(const char* name) {
  return assets::load_gltf(std::string(SKITTER_FUZZ_SEEDS_DIR) + "/" + name);
}

const glm::vec4 kFactor(0.2f, 0.8f, 0.2f, 1.0f);

TEST(ModelUpload, TexCoord1TextureIsDroppedWithOneNote) {
  const ModelUpload upload = convert_model(load_seed("texcoord1.gltf"));
  ASSERT_EQ(upload.materials.size(), 1u);
  EXPECT_EQ(upload.materials[0].base_color_texture, -1);
  EXPECT_EQ(upload.materials[0].desc.base_color_factor, kFactor);
  EXPECT_TRUE(upload.textures.empty());  // nothing shows it, so nothing is uploaded
  ASSERT_EQ(upload.skipped.size(), 1u);
  EXPECT_NE(upload.skipped[0].find("TEXCOORD_1"), std::string::npos) << upload.skipped[0];
  ASSERT_EQ(upload.draws.size(), 1u);
  EXPECT_EQ(upload.draws[0].material, 0);
}

TEST(ModelUpload, TextureWithoutSourceIsNoTexture) {
  const ModelUpload upload = convert_model(load_seed("texture_no_source.gltf"));
  ASSERT_EQ(upload.materials.size(), 1u);
  EXPECT_EQ(upload.materials[0].base_color_texture, -1);
  EXPECT_EQ(upload.materials[0].desc.base_color_factor, kFactor);
  EXPECT_TRUE(upload.textures.empty());
  ASSERT_EQ(upload.skipped.size(), 1u);
  EXPECT_NE(upload.skipped[0].find("no image"), std::string::npos) << upload.skipped[0];
  EXPECT_EQ(upload.draws.size(), 1u);
}

// A sampler index past the file's samplers is not a minor issue but an invalid index (the Khronos
// validator reports it as an error): the loader refuses it, naming it, before the bridge sees it.
TEST(ModelUpload, TextureWithUnresolvedSamplerIsRefusedByTheLoaderNamingIt) {
  try {
    (void)load_seed("texture_unresolved_sampler.gltf");
    FAIL() << "loaded a texture whose sampler does not exist";
  } catch (const assets::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("/textures/0/sampler: 5 is not a valid index"),
              std::string::npos)
        << e.what();
  }
}

// A triangle under node 0 with material 0, texture 0 and image 0, for breaking one index at a time.
assets::Model triangle_model() {
  assets::Model model;
  assets::Primitive p;
  p.positions = {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
  p.uvs = {glm::vec2(0), glm::vec2(1, 0), glm::vec2(0, 1)};
  p.indices = {0, 1, 2};
  p.material = 0;
  model.meshes.push_back({"tri", {p}});
  model.images.push_back({"img", 1, 1, {255, 255, 255, 255}});
  model.textures.push_back({0});
  model.materials.push_back({});
  model.materials[0].base_color_texture = 0;
  model.nodes.emplace_back();
  model.nodes[0].mesh = 0;
  model.scenes.push_back({"", {0}, {0}});
  return model;
}

TEST(ModelUpload, EveryIndexItFollowsIsCheckedWithOneMessageNamingIt) {
  EXPECT_NO_THROW(convert_model(triangle_model()));
  struct Case {
    const char* says;
    void (*breaks)(assets::Model&);
  };
  const Case cases[] = {
      {"texture 7", [](assets::Model& m) { m.materials[0].base_color_texture = 7; }},
      {"image 3", [](assets::Model& m) { m.textures[0].image = 3; }},
      {"image -2", [](assets::Model& m) { m.textures[0].image = -2; }},
      {"material 4", [](assets::Model& m) { m.meshes[0].primitives[0].material = 4; }},
      {"mesh 2", [](assets::Model& m) { m.nodes[0].mesh = 2; }},
      {"skin 0", [](assets::Model& m) { m.nodes[0].skin = 0; }},
      {"node 5", [](assets::Model& m) { m.scenes[0].node_order = {5}; }},
      {"parent 9", [](assets::Model& m) { m.nodes[0].parent = 9; }},
      {"default scene 3", [](assets::Model& m) { m.default_scene = 3; }},
      {"index 0 = 3", [](assets::Model& m) { m.meshes[0].primitives[0].indices[0] = 3; }},
      {"TextureData", [](assets::Model& m) { m.images[0].rgba.pop_back(); }},
      {"joint 3",
       [](assets::Model& m) {
         m.skins.push_back({"", {0}, {glm::mat4(1.0f)}, -1});
         m.nodes[0].skin = 0;
         auto& p = m.meshes[0].primitives[0];
         p.joints.assign(3, glm::u16vec4(0, 3, 0, 0));
         p.weights.assign(3, glm::vec4(0.5f, 0.5f, 0, 0));
       }},
      {"names node 8",
       [](assets::Model& m) {
         m.skins.push_back({"", {8}, {glm::mat4(1.0f)}, -1});
         m.nodes[0].skin = 0;
       }},
  };
  for (const Case& c : cases) {
    assets::Model model = triangle_model();
    c.breaks(model);
    try {
      (void)convert_model(model);
      ADD_FAILURE() << c.says << ": accepted";
    } catch (const ModelUploadError& e) {
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
  }
}

TEST(ModelUpload, NodesSharingAMeshShareItsUpload) {
  assets::Model model = triangle_model();
  model.nodes.emplace_back();
  model.nodes[1].mesh = 0;
  model.nodes[1].trs.translation = glm::vec3(2, 0, 0);
  model.scenes[0] = {"", {0, 1}, {0, 1}};
  const ModelUpload upload = convert_model(model);
  EXPECT_EQ(upload.meshes.size(), 1u);
  ASSERT_EQ(upload.draws.size(), 2u);
  EXPECT_EQ(upload.draws[1].node, 1);

  PoseInstances instances;
  pose_instances(model, upload, upload.rest_globals, glm::mat4(1.0f), instances);
  ASSERT_EQ(instances.instances.size(), 2u);
  EXPECT_EQ(instances.instances[1].transform[3], glm::vec4(2, 0, 0, 1));
  EXPECT_EQ(instances.instances[1].joint_count, 0u);
}

TEST(ModelUpload, SkinnedInstancesGetTheirSkinsJointMatrices) {
  const assets::Model model = load_seed("morph_skin_anim.gltf");
  const ModelUpload upload = convert_model(model);
  ASSERT_EQ(upload.draws.size(), 1u);
  EXPECT_EQ(upload.draws[0].skin, 0);
  EXPECT_EQ(upload.draws[0].joints_used, 2u);
  assets::Pose pose = assets::make_rest_pose(model);
  pose.local[1].translation = glm::vec3(0, 0, 1);
  const auto globals = assets::compute_global_transforms(model, model.default_scene, pose);
  PoseInstances instances;
  pose_instances(model, upload, globals, glm::mat4(1.0f), instances);
  ASSERT_EQ(instances.instances.size(), 1u);
  const auto joints = instances.joints_of(instances.instances[0]);
  const auto expected = assets::compute_joint_matrices(model, 0, globals);
  ASSERT_EQ(joints.size(), expected.size());
  for (std::size_t j = 0; j < joints.size(); ++j) EXPECT_EQ(joints[j], expected[j]) << j;

  // A rig with fewer joints than the mesh reads is refused, not read past.
  const std::vector<glm::mat4> one_joint(1, glm::mat4(1.0f));
  EXPECT_THROW(pose_instances_with_joints(upload, one_joint, glm::mat4(1.0f), instances), Error);
  EXPECT_THROW(
      pose_instances(model, upload, std::span(globals).first(1), glm::mat4(1.0f), instances),
      Error);
}

}  // namespace
}  // namespace skitter::model
