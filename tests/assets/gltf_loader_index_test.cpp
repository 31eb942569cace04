// Object indices: every index in the file must be an exact non-negative integer below the count
// of what it names. tinygltf reads indices into `int`, so 4294967296 would wrap to 0 and -2 or
// 0.5 would silently drop the reference; the loader refuses them naming the value as written.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gltf_test_util.hpp"
#include "skitter/assets/gltf_loader.hpp"

namespace skitter::assets {
namespace {

using test::GltfBuilder;
using test::kFloat;
using test::kUshort;

// A valid 1x1 RGBA PNG.
constexpr const char* kOnePixelPng =
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+"
    "M9QDwADhgGAWjR9awAAAABJRU5ErkJggg==";

// Accessor 0: 3 float VEC3 positions; accessor 1: ushort indices; accessor 2: 2 float key times;
// accessor 3: 2 float VEC3 translations. One node with the triangle mesh, one skin, one animation,
// one material, texture, sampler and image: every kind of index appears once with a valid value,
// so each case below changes exactly one.
std::string all_indices_model() {
  GltfBuilder b;
  b.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, kFloat, "VEC3");
  b.add(std::vector<std::uint16_t>{0, 1, 2}, kUshort, "SCALAR");
  b.add(std::vector<float>{0, 1}, kFloat, "SCALAR");
  b.add(std::vector<float>{0, 0, 0, 1, 1, 1}, kFloat, "VEC3");
  return b.json(
      R"("scene":0,"scenes":[{"nodes":[0]}],)"
      R"("nodes":[{"mesh":0,"skin":0,"children":[1]},{}],)"
      R"("skins":[{"joints":[1],"skeleton":1}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],)"
      R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0,"texCoord":0}}}],)"
      R"("textures":[{"source":0,"sampler":0}],"samplers":[{}],)"
      R"("images":[{"uri":"data:image/png;base64,)" +
      std::string(kOnePixelPng) +
      R"("}],"animations":[{"channels":[{"sampler":0,"target":{"node":1,"path":"translation"}}],)"
      R"("samplers":[{"input":2,"output":3}]}])");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

struct IndexCase {
  const char* name;
  const char* from;  // a fragment of all_indices_model()
  const char* to;    // what replaces it
  const char* pointer;
  const char* reason;  // the whole reason, exactly
};

std::vector<IndexCase> index_cases() {
  return {
      {"mesh_2_pow_32", R"("mesh":0)", R"("mesh":4294967296)", "/nodes/0/mesh",
       "4294967296 is not a valid index: mesh 4294967296 does not exist (the file has 1 mesh)"},
      {"mesh_negative", R"("mesh":0)", R"("mesh":-2)", "/nodes/0/mesh",
       "-2 is not a valid index: indices are whole numbers from 0 (the file has 1 mesh)"},
      {"mesh_fraction", R"("mesh":0)", R"("mesh":0.5)", "/nodes/0/mesh",
       "0.5 is not a valid index: indices are whole numbers from 0 (the file has 1 mesh)"},
      {"mesh_string", R"("mesh":0)", R"("mesh":"0")", "/nodes/0/mesh",
       "\"0\" is not a valid index: indices are whole numbers from 0 (the file has 1 mesh)"},
      {"skin_wraps", R"("skin":0)", R"("skin":4294967296)", "/nodes/0/skin",
       "4294967296 is not a valid index: skin 4294967296 does not exist (the file has 1 skin)"},
      {"child_wraps", R"("children":[1])", R"("children":[4294967297])", "/nodes/0/children/0",
       "4294967297 is not a valid index: node 4294967297 does not exist (the file has 2 nodes)"},
      {"joint_plus_2_pow_32", R"("joints":[1])", R"("joints":[4294967297])", "/skins/0/joints/0",
       "4294967297 is not a valid index: node 4294967297 does not exist (the file has 2 nodes)"},
      {"joint_10_pow_12", R"("joints":[1])", R"("joints":[1000000000000])", "/skins/0/joints/0",
       "1000000000000 is not a valid index: node 1000000000000 does not exist (the file has 2 "
       "nodes)"},
      {"skeleton_wraps", R"("skeleton":1)", R"("skeleton":4294967297)", "/skins/0/skeleton",
       "4294967297 is not a valid index: node 4294967297 does not exist (the file has 2 nodes)"},
      {"inverse_bind_matrices_negative", R"("skeleton":1)",
       R"("skeleton":1,"inverseBindMatrices":-1)", "/skins/0/inverseBindMatrices",
       "-1 is not a valid index: indices are whole numbers from 0 (the file has 4 accessors)"},
      {"default_scene_wraps", R"("scene":0)", R"("scene":4294967296)", "/scene",
       "4294967296 is not a valid index: scene 4294967296 does not exist (the file has 1 scene)"},
      {"scene_node_wraps", R"("nodes":[0]})", R"("nodes":[4294967296]})", "/scenes/0/nodes/0",
       "4294967296 is not a valid index: node 4294967296 does not exist (the file has 2 nodes)"},
      {"position_wraps", R"("POSITION":0)", R"("POSITION":4294967296)",
       "/meshes/0/primitives/0/attributes/POSITION",
       "4294967296 is not a valid index: accessor 4294967296 does not exist (the file has 4 "
       "accessors)"},
      {"indices_fraction", R"("indices":1)", R"("indices":1.5)", "/meshes/0/primitives/0/indices",
       "1.5 is not a valid index: indices are whole numbers from 0 (the file has 4 accessors)"},
      {"material_wraps", R"("material":0)", R"("material":4294967296)",
       "/meshes/0/primitives/0/material",
       "4294967296 is not a valid index: material 4294967296 does not exist (the file has 1 "
       "material)"},
      {"accessor_buffer_view_wraps", R"({"bufferView":0,)", R"({"bufferView":4294967296,)",
       "/accessors/0/bufferView",
       "4294967296 is not a valid index: bufferView 4294967296 does not exist (the file has 4 "
       "bufferViews)"},
      {"buffer_view_buffer_wraps", R"({"buffer":0,)", R"({"buffer":4294967296,)",
       "/bufferViews/0/buffer",
       "4294967296 is not a valid index: buffer 4294967296 does not exist (the file has 1 "
       "buffer)"},
      {"texture_source_wraps", R"("source":0)", R"("source":4294967296)", "/textures/0/source",
       "4294967296 is not a valid index: image 4294967296 does not exist (the file has 1 image)"},
      {"texture_sampler_wraps", R"("sampler":0})", R"("sampler":4294967296})",
       "/textures/0/sampler",
       "4294967296 is not a valid index: sampler 4294967296 does not exist (the file has 1 "
       "sampler)"},
      {"base_color_texture_wraps", R"("index":0)", R"("index":4294967296)",
       "/materials/0/pbrMetallicRoughness/baseColorTexture/index",
       "4294967296 is not a valid index: texture 4294967296 does not exist (the file has 1 "
       "texture)"},
      {"normal_texture_negative", R"("materials":[{)",
       R"("materials":[{"normalTexture":{"index":-1},)", "/materials/0/normalTexture/index",
       "-1 is not a valid index: indices are whole numbers from 0 (the file has 1 texture)"},
      {"tex_coord_wraps", R"("texCoord":0)", R"("texCoord":4294967296)",
       "/materials/0/pbrMetallicRoughness/baseColorTexture/texCoord",
       "4294967296 is not a valid texCoord: it must be a whole number from 0 to 2147483647"},
      {"channel_sampler_wraps", R"({"sampler":0,"target")", R"({"sampler":4294967296,"target")",
       "/animations/0/channels/0/sampler",
       "4294967296 is not a valid index: sampler 4294967296 does not exist (the animation has 1 "
       "sampler)"},
      {"channel_node_wraps", R"({"node":1,"path")", R"({"node":4294967297,"path")",
       "/animations/0/channels/0/target/node",
       "4294967297 is not a valid index: node 4294967297 does not exist (the file has 2 nodes)"},
      {"sampler_input_wraps", R"("input":2)", R"("input":4294967298)",
       "/animations/0/samplers/0/input",
       "4294967298 is not a valid index: accessor 4294967298 does not exist (the file has 4 "
       "accessors)"},
      {"sampler_output_fraction", R"("output":3)", R"("output":3.0)",
       "/animations/0/samplers/0/output",
       "3.0 is not a valid index: indices are whole numbers from 0 (the file has 4 accessors)"},
      {"component_type_wraps", R"("componentType":5126)", R"("componentType":4294972422)",
       "/accessors/0/componentType",
       "4294972422 is not a valid componentType: it must be a whole number from 0 to "
       "2147483647"},
      {"mode_wraps", R"("indices":1,)", R"("indices":1,"mode":4294967300,)",
       "/meshes/0/primitives/0/mode",
       "4294967300 is not a valid mode: it must be a whole number from 0 to 2147483647"},
  };
}

void PrintTo(const IndexCase& c, std::ostream* os) {
  *os << c.name;
}

class GltfLoaderIndex : public ::testing::TestWithParam<IndexCase> {};

TEST(GltfLoaderIndexValid, TheUnchangedModelLoads) {
  const Model m = test::load_text(all_indices_model());
  ASSERT_EQ(m.nodes.size(), 2u);
  EXPECT_EQ(m.nodes[0].mesh, 0);
  EXPECT_EQ(m.nodes[0].skin, 0);
  EXPECT_EQ(m.skins[0].joints, std::vector<int>{1});
  EXPECT_EQ(m.animations[0].channels[0].node, 1);
}

TEST_P(GltfLoaderIndex, RefusedNamingTheValueAsWritten) {
  const IndexCase& c = GetParam();
  const std::string json = replace(all_indices_model(), c.from, c.to);
  try {
    (void)test::load_text(json, "idx.gltf");
    FAIL() << c.name << " was accepted";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.json_pointer(), c.pointer) << e.what();
    EXPECT_EQ(e.reason(), c.reason) << e.what();
    EXPECT_EQ(std::string(e.what()), std::string("idx.gltf: ") + c.pointer + ": " + c.reason);
  }
}

INSTANTIATE_TEST_SUITE_P(Table, GltfLoaderIndex, ::testing::ValuesIn(index_cases()),
                         [](const auto& info) { return std::string(info.param.name); });

// The same checks run on a GLB's JSON chunk.
TEST(GltfLoaderIndexGlb, WrappedMeshIndexInGlbIsRefused) {
  const std::string glb = test::make_glb(
      R"({"asset":{"version":"2.0"},"nodes":[{"mesh":4294967296}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
      R"("buffers":[{"byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}]})",
      std::vector<std::uint8_t>(36, 0));
  try {
    (void)load_gltf_from_memory(test::as_bytes(glb), "idx.glb", {});
    FAIL() << "accepted";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.json_pointer(), "/nodes/0/mesh");
    EXPECT_EQ(e.reason(),
              "4294967296 is not a valid index: mesh 4294967296 does not exist (the file has 1 "
              "mesh)");
  }
}

// A long non-index value is named truncated and escaped, never echoed whole.
TEST(GltfLoaderIndexEcho, LongValueIsTruncatedAndEscaped) {
  const std::string json = replace(all_indices_model(), R"("mesh":0)",
                                   "\"mesh\":\"\\u001b[31m" + std::string(5000, 'x') + "\"");
  try {
    (void)test::load_text(json, "idx.gltf");
    FAIL() << "accepted";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.json_pointer(), "/nodes/0/mesh");
    EXPECT_LT(e.reason().size(), 200u) << e.reason();
    EXPECT_EQ(e.reason().find('\x1b'), std::string::npos);
    EXPECT_NE(e.reason().find("\\u001b[31mxxx"), std::string::npos) << e.reason();
  }
}

}  // namespace
}  // namespace skitter::assets
