// Budgets: a small file must not make the loader decode gigabytes of pixels or build millions of
// objects. Image headers are checked before anything is decoded, object counts before tinygltf
// builds its model, element totals before each conversion allocates. The numbers below are the
// documented defaults (README "Limits and failure modes"), written out so a changed limit shows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "gltf_test_util.hpp"
#include "skitter/assets/gltf_loader.hpp"

namespace skitter::assets {
namespace {

using test::GltfBuilder;

std::string png_uri(std::uint32_t width, std::uint32_t height) {
  return "data:image/png;base64," + test::base64(test::png_header(width, height));
}

// Loads `json` (from memory, no base folder, default limits) and returns the error it must give.
LoadError refusal(const std::string& json) {
  try {
    (void)test::load_text(json, "bomb.gltf");
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "the file was accepted";
  return LoadError("", "", "");
}

std::string repeat(const std::string& item, std::size_t n) {
  std::string out;
  out.reserve((item.size() + 1) * n);
  for (std::size_t i = 0; i < n; ++i) out += (i ? "," : "") + item;
  return out;
}

TEST(GltfLoaderLimits, ImageDeclaring16384SquaredIsRefusedBeforeDecoding) {
  const LoadError e =
      refusal(GltfBuilder().json(R"("images":[{"uri":")" + png_uri(16384, 16384) + R"("}])"));
  EXPECT_EQ(e.json_pointer(), "/images/0");
  EXPECT_EQ(e.reason(),
            "image is 16384x16384 = 268435456 pixels, more than the limit of 67108864 per image");
}

TEST(GltfLoaderLimits, PixelsAreBudgetedOverAllImagesBeforeAnyIsDecoded) {
  // Each image is within the per-image limit; the third brings the model past the total.
  const std::string image = R"({"uri":")" + png_uri(8192, 8192) + R"("})";
  const LoadError e = refusal(GltfBuilder().json(R"("images":[)" + repeat(image, 3) + "]"));
  EXPECT_EQ(e.json_pointer(), "/images/2");
  EXPECT_EQ(e.reason(),
            "this brings the images to 201326592 pixels, more than the limit of 134217728 per "
            "model");
}

TEST(GltfLoaderLimits, NodeCountIsLimited) {
  const LoadError e = refusal(GltfBuilder().json(R"("nodes":[)" + repeat("{}", 65537) + "]"));
  EXPECT_EQ(e.json_pointer(), "/nodes");
  EXPECT_EQ(e.reason(), "the file has 65537 nodes, more than the limit of 65536");
}

TEST(GltfLoaderLimits, PrimitiveTotalIsLimited) {
  GltfBuilder b;
  b.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, test::kFloat, "VEC3");
  const std::string prim = R"({"attributes":{"POSITION":0}})";
  const LoadError e = refusal(b.json(R"("meshes":[{"primitives":[)" + repeat(prim, 40000) +
                                     R"(]},{"primitives":[)" + repeat(prim, 30000) + "]}]"));
  EXPECT_EQ(e.json_pointer(), "/meshes/1/primitives");
  EXPECT_EQ(e.reason(), "this brings the file to 70000 primitives, more than the limit of 65536");
}

TEST(GltfLoaderLimits, JointTotalIsLimited) {
  const LoadError e = refusal(
      GltfBuilder().json(R"("nodes":[{}],"skins":[{"joints":[)" + repeat("0", 70000) + "]}]"));
  EXPECT_EQ(e.json_pointer(), "/skins/0/joints");
  EXPECT_EQ(e.reason(), "this brings the file to 70000 joints, more than the limit of 65536");
}

TEST(GltfLoaderLimits, JsonValueCountIsLimited) {
  // An unknown member: tinygltf would skip it, but it still costs a parse tree.
  const LoadError e = refusal(GltfBuilder().json(R"("padding":[)" + repeat("0", 2200000) + "]"));
  EXPECT_EQ(e.json_pointer(), "/");
  EXPECT_EQ(e.reason(), "the JSON has more than 2097152 values");
}

// Five primitives share one accessor of 2^20 zero positions: 5 Mi vertices from a tiny file.
TEST(GltfLoaderLimits, VertexTotalIsLimitedWhenAccessorsAreShared) {
  const std::string prim = R"({"attributes":{"POSITION":0}})";
  const LoadError e = refusal(
      GltfBuilder().json(R"("accessors":[{"componentType":5126,"count":1048576,"type":"VEC3"}],)"
                         R"("meshes":[{"primitives":[)" +
                         repeat(prim, 5) + "]}]"));
  EXPECT_EQ(e.json_pointer(), "/meshes/0/primitives/4");
  EXPECT_EQ(e.reason(),
            "this brings the model to 5242880 vertices, more than the limit of 4194304");
}

TEST(GltfLoaderLimits, KeyframeTotalIsLimitedWhenAccessorsAreShared) {
  std::string channels;
  std::string samplers;
  for (int i = 0; i < 5; ++i) {
    channels += std::string(i ? "," : "") + R"({"sampler":)" + std::to_string(i) +
                R"(,"target":{"node":0,"path":"translation"}})";
    samplers += std::string(i ? "," : "") + R"({"input":0,"output":1})";
  }
  const LoadError e = refusal(
      GltfBuilder().json(R"("accessors":[{"componentType":5126,"count":1048576,"type":"SCALAR"},)"
                         R"({"componentType":5126,"count":1048576,"type":"VEC3"}],"nodes":[{}],)"
                         R"("animations":[{"channels":[)" +
                         channels + R"(],"samplers":[)" + samplers + "]}]"));
  EXPECT_EQ(e.json_pointer(), "/animations/0/samplers/4/input");
  EXPECT_EQ(e.reason(),
            "this brings the model to 5242880 keyframes, more than the limit of 4194304");
}

// External buffers: the per-file limit and the total are checked from byteLength and the file's
// size before anything is read. The files are sparse, so they cost no disk.
TEST(GltfLoaderLimits, ExternalBufferOverTheFileLimitIsNotRead) {
  const auto dir = test::fresh_temp_dir("limits_big_buffer");
  const std::uintmax_t size = 300u << 20;
  std::ofstream(dir / "big.bin").close();
  std::filesystem::resize_file(dir / "big.bin", size);
  std::ofstream(dir / "model.gltf") << R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)"
                                    << size << R"(,"uri":"big.bin"}]})";
  try {
    (void)load_gltf(dir / "model.gltf");
    FAIL() << "accepted";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.json_pointer(), "/buffers/0/byteLength");
    EXPECT_EQ(e.reason(), "byteLength 314572800 is more than the limit of 268435456 per file");
  }
  std::filesystem::remove_all(dir);
}

TEST(GltfLoaderLimits, BufferTotalIsLimited) {
  const auto dir = test::fresh_temp_dir("limits_buffer_total");
  const std::uintmax_t size = 200u << 20;
  for (const char* name : {"a.bin", "b.bin"}) {
    std::ofstream(dir / name).close();
    std::filesystem::resize_file(dir / name, size);
  }
  std::ofstream(dir / "model.gltf")
      << R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" << size
      << R"(,"uri":"a.bin"},{"byteLength":)" << size << R"(,"uri":"b.bin"}]})";
  try {
    (void)load_gltf(dir / "model.gltf");
    FAIL() << "accepted";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.json_pointer(), "/buffers/1/byteLength");
    EXPECT_EQ(e.reason(),
              "this brings the buffers and images to 419430400 bytes, more than the limit of "
              "268435456 per model");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace skitter::assets
