// Bad input: every malformed, truncated or inconsistent file gives one LoadError whose message
// names the file, the JSON pointer of the offending object and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "gltf_test_util.hpp"
#include "skitter/assets/gltf_loader.hpp"

namespace skitter::assets {
namespace {

using test::GltfBuilder;
using test::kFloat;
using test::kUbyte;
using test::kUshort;

// A valid triangle: accessor 0 = 3 VEC3 float positions, accessor 1 = ushort indices.
GltfBuilder triangle(std::vector<std::uint16_t> indices = {0, 1, 2}) {
  GltfBuilder b;
  b.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, kFloat, "VEC3");
  b.add(indices, kUshort, "SCALAR");
  return b;
}
const char* kTriangleMesh =
    R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}])";

std::string valid_glb() {
  std::vector<std::uint8_t> bin(36, 0);
  return test::make_glb(
      R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]})",
      bin);
}

// Replaces the first occurrence of `from` in `s` by `to` (the case must contain it).
std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string with_animation(const std::vector<float>& times, const std::vector<float>& values,
                           const char* interpolation) {
  GltfBuilder b;
  b.add(times, kFloat, "SCALAR");
  b.add(values, kFloat, "VEC3");
  return b.json(
      std::string(R"("nodes":[{}],"animations":[{"channels":[{"sampler":0,"target":)"
                  R"({"node":0,"path":"translation"}}],"samplers":[{"input":0,"output":1,)"
                  R"("interpolation":")") +
      interpolation + R"("}]}])");
}

std::string two_bone_skinned(int joint_index) {
  GltfBuilder b;
  b.add(std::vector<float>{0, 0, 0}, kFloat, "VEC3");
  b.add(std::vector<std::uint8_t>{static_cast<std::uint8_t>(joint_index), 0, 0, 0}, kUbyte, "VEC4");
  b.add(std::vector<float>{1, 0, 0, 0}, kFloat, "VEC4");
  return b.json(
      R"("nodes":[{"mesh":0,"skin":0},{"children":[2]},{}],"skins":[{"joints":[1,2]}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2}}]}])");
}

struct BadCase {
  const char* name;
  std::function<std::string()> bytes;
  const char* pointer;
  const char* reason_word;
};

std::vector<BadCase> bad_cases() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  return {
      {"empty_file", [] { return std::string(); }, "/", "empty"},
      {"wrong_json", [] { return std::string("{\"asset\": {\"version\": \"2.0\"}, "); }, "/",
       "invalid JSON"},
      {"json_not_object", [] { return std::string("[1, 2, 3]"); }, "/", "not an object"},
      {"json_too_deep",
       [] {
         return R"({"asset":{"version":"2.0"},"extras":)" + std::string(200, '[') +
                std::string(200, ']') + "}";
       },
       "/", "deeper"},
      {"nodes_not_an_array", [] { return std::string(R"({"asset":{"version":"2.0"},"nodes":7})"); },
       "/nodes", "array"},
      {"node_not_an_object",
       [] { return std::string(R"({"asset":{"version":"2.0"},"nodes":[{},3]})"); }, "/nodes/1",
       "object"},
      {"missing_asset", [] { return std::string(R"({"nodes":[]})"); }, "/asset", "missing"},
      // Accessor 0 is used by nothing, but names bufferView 3 of a file with one.
      {"unused_accessor_bad_view",
       [] {
         return std::string(
             R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4,)"
             R"("uri":"data:application/octet-stream;base64,AAAAAA=="}],)"
             R"("bufferViews":[{"buffer":0,"byteLength":4}],)"
             R"("accessors":[{"bufferView":3,"componentType":5126,"count":1,"type":"SCALAR"}]})");
       },
       "/accessors/0/bufferView", "does not exist"},
      {"rejected_by_tinygltf",
       [] {
         return std::string(
             R"({"asset":{"version":"2.0"},"accessors":[{"count":1,"type":"VEC3"}]})");
       },
       "/", "invalid glTF"},
      {"truncated_glb", [] { return valid_glb().substr(0, 16); }, "/", "truncated"},
      {"glb_length_past_eof", [] { return valid_glb().substr(0, valid_glb().size() - 8); }, "/",
       "truncated"},
      {"glb_json_chunk_past_eof",
       [] {
         std::string glb = valid_glb();
         const std::uint32_t huge = 1u << 30;
         std::memcpy(glb.data() + 12, &huge, 4);
         return glb;
       },
       "/", "runs past"},
      {"glb_bin_chunk_past_eof",
       [] {
         std::string glb = valid_glb();
         const std::uint32_t huge = 4096;
         std::memcpy(glb.data() + glb.size() - 36 - 8, &huge, 4);
         return glb;
       },
       "/", "runs past"},
      {"glb_version_1",
       [] {
         std::string glb = valid_glb();
         glb[4] = 1;
         return glb;
       },
       "/", "version"},
      {"accessor_past_buffer_view",
       [] { return replace(triangle().json(kTriangleMesh), "\"count\":3,", "\"count\":4,"); },
       "/accessors/0/count", "runs past"},
      {"absurd_count",
       [] {
         return replace(triangle().json(kTriangleMesh), "\"count\":3,", "\"count\":2147483648,");
       },
       "/accessors/0/count", "2147483648"},
      {"accessor_offset_past_view",
       [] {
         return replace(triangle().json(kTriangleMesh), "{\"bufferView\":0,",
                        "{\"bufferView\":0,\"byteOffset\":40,");
       },
       "/accessors/0/byteOffset", "no room"},
      {"accessor_missing_buffer_view",
       [] {
         return replace(triangle().json(kTriangleMesh), "{\"bufferView\":0,", "{\"bufferView\":9,");
       },
       "/accessors/0/bufferView", "does not exist"},
      {"buffer_view_past_buffer",
       [] {
         return replace(triangle().json(kTriangleMesh), "\"byteLength\":36}",
                        "\"byteLength\":400}");
       },
       "/bufferViews/0", "runs past"},
      {"byte_stride_too_small",
       [] {
         return replace(triangle().json(kTriangleMesh), "\"byteLength\":36}",
                        "\"byteLength\":36,\"byteStride\":8}");
       },
       "/bufferViews/0/byteStride", "smaller"},
      {"index_out_of_range",
       [] {
         return triangle({0, 1, 3}).json(kTriangleMesh);
       },
       "/meshes/0/primitives/0/indices", "out of range"},
      {"bad_component_type",
       [] {
         return replace(triangle().json(kTriangleMesh), "\"componentType\":5126",
                        "\"componentType\":5121");
       },
       "/accessors/0", "component type"},
      {"bad_accessor_type",
       [] {
         return replace(triangle().json(kTriangleMesh), "\"type\":\"VEC3\"", "\"type\":\"VEC2\"");
       },
       "/accessors/0", "wrong type"},
      {"sparse_accessor",
       [] {
         return replace(triangle().json(kTriangleMesh), "\"type\":\"VEC3\"",
                        "\"type\":\"VEC3\",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":1,"
                        "\"componentType\":5123},\"values\":{\"bufferView\":0}}");
       },
       "/accessors/0", "sparse"},
      {"missing_position",
       [] { return triangle().json(R"("meshes":[{"primitives":[{"attributes":{"NORMAL":0}}]}])"); },
       "/meshes/0/primitives/0/attributes/POSITION", "missing"},
      {"attribute_count_mismatch",
       [] {
         GltfBuilder b = triangle();
         b.add(std::vector<float>{0, 1, 0}, kFloat, "VEC3");
         return b.json(R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":2}}]}])");
       },
       "/meshes/0/primitives/0/attributes/NORMAL", "differs"},
      {"accessor_index_out_of_range",
       [] {
         return triangle().json(R"("meshes":[{"primitives":[{"attributes":{"POSITION":5}}]}])");
       },
       "/meshes/0/primitives/0/attributes/POSITION", "does not exist"},
      {"material_out_of_range",
       [] {
         return triangle().json(
             R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":2}]}])");
       },
       "/meshes/0/primitives/0/material", "does not exist"},
      {"texture_out_of_range",
       [] {
         return GltfBuilder().json(
             R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":3}}}])");
       },
       "/materials/0/pbrMetallicRoughness/baseColorTexture/index", "does not exist"},
      {"image_out_of_range", [] { return GltfBuilder().json(R"("textures":[{"source":1}])"); },
       "/textures/0/source", "does not exist"},
      {"node_mesh_out_of_range", [] { return GltfBuilder().json(R"("nodes":[{"mesh":0}])"); },
       "/nodes/0/mesh", "does not exist"},
      {"node_child_out_of_range",
       [] { return GltfBuilder().json(R"("nodes":[{"children":[4]}])"); }, "/nodes/0/children/0",
       "does not exist"},
      {"node_cycle",
       [] {
         return GltfBuilder().json(
             R"("nodes":[{"children":[1]},{"children":[2]},{"children":[1]}])");
       },
       "/nodes/", "parents"},
      {"node_cycle_without_root",
       [] { return GltfBuilder().json(R"("nodes":[{"children":[1]},{"children":[0]}])"); },
       "/nodes/0", "cycle"},
      {"node_own_child", [] { return GltfBuilder().json(R"("nodes":[{"children":[0]}])"); },
       "/nodes/0/children/0", "cycle"},
      {"node_two_parents",
       [] { return GltfBuilder().json(R"("nodes":[{"children":[2]},{"children":[2]},{}])"); },
       "/nodes/1/children/0", "two parents"},
      {"scene_node_not_root",
       [] {
         return GltfBuilder().json(R"("scenes":[{"nodes":[1]}],"nodes":[{"children":[1]},{}])");
       },
       "/scenes/0/nodes/0", "not a root"},
      {"default_scene_out_of_range",
       [] { return GltfBuilder().json(R"("scene":2,"scenes":[{"nodes":[]}])"); }, "/scene",
       "does not exist"},
      {"missing_buffer_file",
       [] {
         return std::string(
             R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":"nowhere.bin"}]})");
       },
       "/buffers/0/uri", "no folder"},
      {"bogus_data_uri",
       [] {
         return std::string(
             R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":3,"uri":"data:application/octet-stream;base64,@@@@"}]})");
       },
       "/buffers/0/uri", "base64"},
      {"data_uri_not_base64",
       [] {
         return std::string(
             R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":3,"uri":"data:text/plain,abc"}]})");
       },
       "/buffers/0/uri", "base64"},
      {"data_uri_length_mismatch",
       [] {
         return replace(triangle().json(kTriangleMesh), "\"byteLength\":42,", "\"byteLength\":40,");
       },
       "/buffers/0/byteLength", "differs"},
      {"buffer_without_uri",
       [] { return std::string(R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4}]})"); },
       "/buffers/0", "no uri"},
      {"image_not_png_or_jpeg",
       [] {
         return GltfBuilder().json(
             R"("images":[{"uri":"data:image/png;base64,aGVsbG8gd29ybGQh"}])");
       },
       "/images/0", "unsupported image format"},
      {"image_too_large",
       [] {
         // A PNG signature and an IHDR chunk claiming 20000 x 1 pixels: rejected before decoding.
         std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0,    0, 0,
                                          13,   'I', 'H', 'D', 'R',  0,    0,    0x4e, 0x20, 0, 0,
                                          0,    1,   8,   6,   0,    0,    0,    0,    0,    0, 0};
         return GltfBuilder().json(R"("images":[{"uri":"data:image/png;base64,)" +
                                   test::base64(png) + R"("}])");
       },
       "/images/0", "outside"},
      {"missing_image_file",
       [] { return GltfBuilder().json(R"("images":[{"uri":"nowhere.png"}])"); }, "/images/0/uri",
       "no folder"},
      {"skin_joint_out_of_range",
       [] { return GltfBuilder().json(R"("nodes":[{}],"skins":[{"joints":[0,3]}])"); },
       "/skins/0/joints/1", "does not exist"},
      {"skin_without_joints", [] { return GltfBuilder().json(R"("skins":[{"joints":[]}])"); },
       "/skins/0/joints", "no joints"},
      {"too_few_inverse_bind_matrices",
       [] {
         GltfBuilder b;
         b.add(std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, kFloat, "MAT4");
         return b.json(R"("nodes":[{},{}],"skins":[{"joints":[0,1],"inverseBindMatrices":0}])");
       },
       "/skins/0/inverseBindMatrices", "2 joints"},
      {"vertex_joint_past_skin", [] { return two_bone_skinned(5); }, "/nodes/0", "uses joint 5"},
      {"nan_animation_time",
       [nan] {
         return with_animation({0, nan}, {0, 0, 0, 1, 1, 1}, "LINEAR");
       },
       "/animations/0/samplers/0/input", "not finite"},
      {"decreasing_animation_time",
       [] {
         return with_animation({1, 0}, {0, 0, 0, 1, 1, 1}, "LINEAR");
       },
       "/animations/0/samplers/0/input", "decrease"},
      {"output_count_mismatch",
       [] {
         return with_animation({0, 1}, {0, 0, 0, 1, 1, 1, 2, 2, 2}, "LINEAR");
       },
       "/animations/0/samplers/0/output", "3 values for 2 keys"},
      {"cubic_output_count_mismatch",
       [] {
         return with_animation({0, 1}, {0, 0, 0, 1, 1, 1, 2, 2, 2}, "CUBICSPLINE");
       },
       "/animations/0/samplers/0/output", "CUBICSPLINE"},
      {"unknown_interpolation",
       [] {
         return with_animation({0, 1}, {0, 0, 0, 1, 1, 1}, "QUADRATIC");
       },
       "/animations/0/samplers/0/interpolation", "unknown"},
      {"animated_matrix_node",
       [] {
         return replace(with_animation({0, 1}, {0, 0, 0, 1, 1, 1}, "LINEAR"), "\"nodes\":[{}]",
                        "\"nodes\":[{\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]}]");
       },
       "/animations/0/channels/0/target/node", "matrix"},
      {"channel_sampler_out_of_range",
       [] {
         return replace(with_animation({0, 1}, {0, 0, 0, 1, 1, 1}, "LINEAR"), "{\"sampler\":0",
                        "{\"sampler\":4");
       },
       "/animations/0/channels/0/sampler", "does not exist"},
      {"required_extension",
       [] {
         return GltfBuilder().json(
             R"("extensionsRequired":["KHR_draco_mesh_compression"],"extensionsUsed":["KHR_draco_mesh_compression"])");
       },
       "/extensionsRequired/0", "not supported"},
  };
}

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

class GltfLoaderBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(GltfLoaderBadInput, RejectedWithOneClearError) {
  const BadCase& c = GetParam();
  const std::string file_name = std::string(c.name) + ".gltf";
  const std::string bytes = c.bytes();
  try {
    load_gltf_from_memory(test::as_bytes(bytes), file_name, {});
    FAIL() << c.name << " was accepted";
  } catch (const LoadError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(file_name + ": ", 0), 0u) << message;
    EXPECT_EQ(e.json_pointer().rfind(c.pointer, 0), 0u) << message;
    EXPECT_NE(message.find(c.reason_word), std::string::npos) << message;
    EXPECT_EQ(e.file(), file_name);
  }
}

INSTANTIATE_TEST_SUITE_P(Table, GltfLoaderBadInput, ::testing::ValuesIn(bad_cases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(GltfLoaderBadFile, MissingFileNamesThePath) {
  try {
    load_gltf("/nonexistent/skitter/model.gltf");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/skitter/model.gltf: /: "),
              std::string::npos);
  }
}

// The error contract (README, "Errors"): LoadError is assets' error type, a Skitter error and a
// std::runtime_error.
TEST(GltfLoaderBadFile, LoadErrorIsTheModuleErrorAndARuntimeError) {
  const LoadError e("a.gltf", "/nodes/1", "reason");
  const Error& module = e;
  const core::Error& skitter = e;
  const std::runtime_error& base = e;
  EXPECT_STREQ(module.what(), "a.gltf: /nodes/1: reason");
  EXPECT_STREQ(skitter.what(), "a.gltf: /nodes/1: reason");
  EXPECT_STREQ(base.what(), "a.gltf: /nodes/1: reason");
}

}  // namespace
}  // namespace skitter::assets
