#include "skitter/assets/gltf_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <stb_image_write.h>

#include "gltf_test_util.hpp"

namespace skitter::assets {
namespace {

using test::GltfBuilder;
using test::kFloat;
using test::kUbyte;
using test::kUint;
using test::kUshort;
using test::load_text;

// --- Real files made by other tools (see ../shared/testdata/models/README.md) ------------------

TEST(GltfLoaderRealFiles, CesiumManLoadsWithKnownCounts) {
  const Model m = load_gltf(test::shared_models_dir() + "/CesiumMan.gltf");
  ASSERT_EQ(m.skins.size(), 1u);
  EXPECT_EQ(m.skins[0].joints.size(), 19u);
  ASSERT_EQ(m.animations.size(), 1u);
  EXPECT_NEAR(m.animations[0].duration(), 2.0f, 1e-4f);  // the README's 2 s walk clip
  ASSERT_EQ(m.images.size(), 1u);                        // the embedded JPEG
  EXPECT_EQ(m.images[0].width, 1024);
  EXPECT_EQ(m.images[0].height, 1024);
  EXPECT_EQ(m.images[0].rgba.size(), 1024u * 1024u * 4u);
  ASSERT_EQ(m.meshes.size(), 1u);
  const Primitive& p = m.meshes[0].primitives[0];
  EXPECT_EQ(p.positions.size(), 3273u);  // accessor 3 count in the file
  EXPECT_EQ(p.indices.size(), 14016u);
  EXPECT_EQ(p.uvs.size(), 3273u);
  EXPECT_EQ(p.normals.size(), 3273u);
  EXPECT_TRUE(p.is_skinned());
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].base_color_texture, 0);
  EXPECT_FALSE(m.materials[0].double_sided);
  EXPECT_TRUE(m.nodes[0].has_matrix);  // the Z-up to Y-up root
  EXPECT_FALSE(m.nodes[2].has_matrix);
}

TEST(GltfLoaderRealFiles, CesiumManWeightsAreNormalised) {
  // The file has vertices whose weights sum to 0.19..0.99; after loading every sum is 1.
  const Model m = load_gltf(test::shared_models_dir() + "/CesiumMan.gltf");
  for (const glm::vec4& w : m.meshes[0].primitives[0].weights)
    ASSERT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-5f);
}

TEST(GltfLoaderRealFiles, FoxLoadsWithKnownCountsAndNames) {
  const Model m = load_gltf(test::shared_models_dir() + "/Fox.glb");
  ASSERT_EQ(m.skins.size(), 1u);
  EXPECT_EQ(m.skins[0].joints.size(), 23u);
  ASSERT_EQ(m.animations.size(), 1u);
  EXPECT_NEAR(m.animations[0].start_time, 0.04f, 1e-4f);
  EXPECT_NEAR(m.animations[0].end_time, 15.96f, 1e-3f);
  EXPECT_TRUE(m.images.empty());
  EXPECT_EQ(m.meshes.size(), 5u);  // the fox plus four static display-base meshes
  const Primitive& fox = m.meshes[0].primitives[0];
  EXPECT_EQ(fox.positions.size(), 1728u);
  EXPECT_EQ(fox.tangents.size(), 1728u);
  for (const glm::vec4& w : fox.weights) ASSERT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-5f);
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_TRUE(m.materials[0].double_sided);
  EXPECT_EQ(m.find_node("b_Head"), 0);
  EXPECT_EQ(m.find_node("b_Hip"), 21);
  EXPECT_EQ(m.find_node("fox1"), 23);
  EXPECT_EQ(m.nodes[23].skin, 0);
  EXPECT_EQ(m.nodes[21].parent, 22);  // b_Hip under b_Root
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_EQ(m.scenes[0].root_nodes.size(), 5u);
  EXPECT_EQ(m.scenes[0].node_order.size(), 29u);
}

// --- Hand-made files -----------------------------------------------------------------------------

TEST(GltfLoaderHandMade, MatrixAndTrsNodes) {
  const std::string json = GltfBuilder().json(
      R"("scenes":[{"nodes":[0,1]}],"nodes":[)"
      R"({"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1]},)"
      R"({"translation":[1,2,3],"rotation":[0,0,0.7071068,0.7071068],"scale":[2,2,2]}])");
  const Model m = load_text(json);
  ASSERT_EQ(m.nodes.size(), 2u);
  EXPECT_TRUE(m.nodes[0].has_matrix);
  // glTF matrices are column-major: the translation is the last column.
  EXPECT_FLOAT_EQ(m.nodes[0].matrix[3][0], 5.0f);
  EXPECT_FLOAT_EQ(m.nodes[0].matrix[3][2], 7.0f);
  EXPECT_FALSE(m.nodes[1].has_matrix);
  EXPECT_EQ(m.nodes[1].trs.translation, glm::vec3(1, 2, 3));
  EXPECT_NEAR(m.nodes[1].trs.rotation.z, 0.7071068f, 1e-6f);  // glTF stores x, y, z, w
  EXPECT_NEAR(m.nodes[1].trs.rotation.w, 0.7071068f, 1e-6f);
  EXPECT_EQ(m.nodes[1].trs.scale, glm::vec3(2));
}

TEST(GltfLoaderHandMade, NonIndexedMeshGetsSequentialIndices) {
  GltfBuilder b;
  b.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, kFloat, "VEC3");
  const Model m = load_text(b.json(R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}])"));
  ASSERT_EQ(m.meshes[0].primitives[0].indices.size(), 3u);
  EXPECT_EQ(m.meshes[0].primitives[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(m.meshes[0].primitives[0].positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(m.meshes[0].primitives[0].material, -1);
}

TEST(GltfLoaderHandMade, IndexedMeshReadsEveryIndexType) {
  for (const int type : {kUbyte, kUshort, kUint}) {
    GltfBuilder b;
    b.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, kFloat, "VEC3");
    if (type == kUbyte) b.add(std::vector<std::uint8_t>{2, 1, 0}, type, "SCALAR");
    if (type == kUshort) b.add(std::vector<std::uint16_t>{2, 1, 0}, type, "SCALAR");
    if (type == kUint) b.add(std::vector<std::uint32_t>{2, 1, 0}, type, "SCALAR");
    const Model m = load_text(
        b.json(R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}])"));
    EXPECT_EQ(m.meshes[0].primitives[0].indices, (std::vector<std::uint32_t>{2, 1, 0})) << type;
  }
}

TEST(GltfLoaderHandMade, JointsAndNormalisedWeightsOfEveryType) {
  // Two vertices; weights stored un-normalised (sum 0.5) to check normalisation too.
  struct Case {
    const char* name;
    int joint_type;
    int weight_type;
  };
  for (const Case c : {Case{"ubyte/float", kUbyte, kFloat}, Case{"ushort/ubyte-n", kUshort, kUbyte},
                       Case{"ubyte/ushort-n", kUbyte, kUshort}}) {
    GltfBuilder b;
    b.add(std::vector<float>{0, 0, 0, 1, 0, 0}, kFloat, "VEC3");
    if (c.joint_type == kUbyte)
      b.add(std::vector<std::uint8_t>{0, 1, 0, 0, 1, 0, 0, 0}, kUbyte, "VEC4");
    else
      b.add(std::vector<std::uint16_t>{0, 1, 0, 0, 1, 0, 0, 0}, kUshort, "VEC4");
    if (c.weight_type == kFloat)
      b.add(std::vector<float>{0.25f, 0.25f, 0, 0, 0.5f, 0, 0, 0}, kFloat, "VEC4");
    if (c.weight_type == kUbyte)
      b.add(std::vector<std::uint8_t>{64, 64, 0, 0, 255, 0, 0, 0}, kUbyte, "VEC4", true);
    if (c.weight_type == kUshort)
      b.add(std::vector<std::uint16_t>{100, 100, 0, 0, 65535, 0, 0, 0}, kUshort, "VEC4", true);
    const Model m = load_text(b.json(
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2}}]}])"));
    const Primitive& p = m.meshes[0].primitives[0];
    ASSERT_TRUE(p.is_skinned()) << c.name;
    EXPECT_EQ(p.joints[0], glm::u16vec4(0, 1, 0, 0)) << c.name;
    EXPECT_EQ(p.joints[1], glm::u16vec4(1, 0, 0, 0)) << c.name;
    EXPECT_NEAR(p.weights[0].x, 0.5f, 1e-6f) << c.name;  // equal halves after normalising
    EXPECT_NEAR(p.weights[0].y, 0.5f, 1e-6f) << c.name;
    EXPECT_NEAR(p.weights[1].x, 1.0f, 1e-6f) << c.name;
  }
}

TEST(GltfLoaderHandMade, AttributesOfEveryKind) {
  GltfBuilder b;
  b.add(std::vector<float>{0, 0, 0}, kFloat, "VEC3");
  b.add(std::vector<float>{0, 1, 0}, kFloat, "VEC3");
  b.add(std::vector<float>{1, 0, 0, -1}, kFloat, "VEC4");
  b.add(std::vector<std::uint16_t>{65535, 0}, kUshort, "VEC2", true);
  b.add(std::vector<std::uint8_t>{255, 0, 51, 0}, kUbyte, "VEC3", true, 1);  // padded to 4 bytes
  const Model m = load_text(b.json(
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TANGENT":2,)"
      R"("TEXCOORD_0":3,"COLOR_0":4},"material":0}]}],)"
      R"("materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1]},"doubleSided":true}])"));
  const Primitive& p = m.meshes[0].primitives[0];
  EXPECT_EQ(p.normals[0], glm::vec3(0, 1, 0));
  EXPECT_EQ(p.tangents[0], glm::vec4(1, 0, 0, -1));
  EXPECT_EQ(p.uvs[0], glm::vec2(1, 0));
  EXPECT_NEAR(p.colors[0].r, 1.0f, 1e-6f);
  EXPECT_NEAR(p.colors[0].b, 0.2f, 1e-6f);  // 51 / 255
  EXPECT_EQ(p.colors[0].a, 1.0f);           // VEC3 colour: opaque
  EXPECT_EQ(p.material, 0);
  EXPECT_EQ(m.materials[0].base_color_factor, glm::vec4(0.5f, 0.25f, 1, 1));
  EXPECT_TRUE(m.materials[0].double_sided);
}

TEST(GltfLoaderHandMade, MissingInverseBindMatricesAreIdentity) {
  const Model m =
      load_text(GltfBuilder().json(R"("nodes":[{"children":[1]},{}],"skins":[{"joints":[0,1]}])"));
  ASSERT_EQ(m.skins[0].inverse_bind_matrices.size(), 2u);
  EXPECT_EQ(m.skins[0].inverse_bind_matrices[0], glm::mat4(1.0f));
  EXPECT_EQ(m.skins[0].inverse_bind_matrices[1], glm::mat4(1.0f));
  EXPECT_EQ(m.skins[0].skeleton, -1);
}

TEST(GltfLoaderHandMade, GlbWithBinChunk) {
  std::vector<std::uint8_t> bin(36);
  const float positions[9] = {0, 0, 0, 2, 0, 0, 0, 3, 0};
  std::memcpy(bin.data(), positions, 36);
  const std::string json =
      R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]})";
  const std::string glb = test::make_glb(json, bin);
  const Model m = load_gltf_from_memory(test::as_bytes(glb), "mem.glb", {});
  EXPECT_EQ(m.meshes[0].primitives[0].positions[2], glm::vec3(0, 3, 0));
}

TEST(GltfLoaderHandMade, ExternalBufferAndPngImage) {
  const auto dir = std::filesystem::temp_directory_path() / "skitter_assets_external";
  std::filesystem::create_directories(dir);
  {
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::ofstream(dir / "tri.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(positions), 36);
    // A 2x1 RGB PNG: red, then blue.
    const unsigned char pixels[6] = {255, 0, 0, 0, 0, 255};
    ASSERT_NE(stbi_write_png((dir / "tex.png").string().c_str(), 2, 1, 3, pixels, 6), 0);
  }
  std::ofstream(dir / "model.gltf")
      << R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"tri.bin"}],)"
         R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
         R"("images":[{"uri":"tex.png"}],"textures":[{"source":0}],)"
         R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}]})";
  const Model m = load_gltf(dir / "model.gltf");
  EXPECT_EQ(m.meshes[0].primitives[0].positions[1], glm::vec3(1, 0, 0));
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].width, 2);
  EXPECT_EQ(m.images[0].height, 1);
  EXPECT_EQ(m.images[0].rgba, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
  EXPECT_EQ(m.textures[0].image, 0);
  EXPECT_EQ(m.materials[0].base_color_texture, 0);
}

TEST(GltfLoaderHandMade, AnimationChannelsAndInterpolations) {
  GltfBuilder b;
  b.add(std::vector<float>{1, 3}, kFloat, "SCALAR");
  b.add(std::vector<float>{0, 0, 0, 1, 1, 1}, kFloat, "VEC3");
  b.add(std::vector<float>{0, 0, 0, 2, 0, 0, 0, 1}, kFloat, "VEC4");  // un-normalised first key
  const Model m = load_text(b.json(
      R"("nodes":[{}],"animations":[{"name":"clip","channels":[)"
      R"({"sampler":0,"target":{"node":0,"path":"translation"}},)"
      R"({"sampler":1,"target":{"node":0,"path":"rotation"}},)"
      R"({"sampler":0,"target":{"node":0,"path":"weights"}}],)"
      R"("samplers":[{"input":0,"output":1,"interpolation":"STEP"},{"input":0,"output":2}]}])"));
  const Animation& a = m.animations[0];
  EXPECT_EQ(a.name, "clip");
  ASSERT_EQ(a.channels.size(), 2u);  // the morph-weights channel is skipped
  EXPECT_EQ(a.samplers[0].interpolation, Interpolation::kStep);
  EXPECT_EQ(a.samplers[1].interpolation, Interpolation::kLinear);  // the default
  EXPECT_EQ(a.samplers[1].values[0], glm::vec4(0, 0, 0, 1));       // normalised at load
  EXPECT_FLOAT_EQ(a.start_time, 1.0f);
  EXPECT_FLOAT_EQ(a.end_time, 3.0f);
}

}  // namespace
}  // namespace skitter::assets
