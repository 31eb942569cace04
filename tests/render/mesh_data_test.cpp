// MeshData, TextureData and MaterialDesc validation: each invalid input gets its error.

#include <gtest/gtest.h>

#include <limits>

#include "skitter/render/mesh_data.hpp"
#include "test_meshes.hpp"

namespace skitter::render {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

TEST(MeshData, ValidMeshesPass) {
  EXPECT_NO_THROW(testing::make_quad(1.0f).validate());
  EXPECT_NO_THROW(testing::make_two_bone_beam().validate());
  MeshData non_indexed;
  non_indexed.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  non_indexed.normals.assign(3, {0, 0, 1});
  EXPECT_NO_THROW(non_indexed.validate());
  EXPECT_FALSE(non_indexed.is_skinned());
  EXPECT_TRUE(testing::make_two_bone_beam().is_skinned());
}

TEST(MeshData, RejectsEachInvalidInput) {
  const MeshData good = testing::make_two_bone_beam();
  auto expect_invalid = [&](auto change, const char* what) {
    MeshData m = good;
    change(m);
    EXPECT_THROW(m.validate(), render::Error) << what;
  };
  expect_invalid([](MeshData& m) { m.positions.clear(); }, "no positions");
  expect_invalid([](MeshData& m) { m.normals.pop_back(); }, "normal count");
  expect_invalid([](MeshData& m) { m.uvs.assign(2, {}); }, "uv count");
  expect_invalid([](MeshData& m) { m.colors.pop_back(); }, "colour count");
  expect_invalid([](MeshData& m) { m.joints.pop_back(); }, "joint count");
  expect_invalid([](MeshData& m) { m.weights.clear(); }, "joints without weights");
  expect_invalid([](MeshData& m) { m.indices.pop_back(); }, "indices not a multiple of 3");
  expect_invalid([](MeshData& m) { m.indices[4] = std::uint32_t(m.positions.size()); },
                 "index out of range");
  expect_invalid([](MeshData& m) { m.positions[3].y = kNan; }, "NaN position");
  expect_invalid([](MeshData& m) { m.normals[3].x = kNan; }, "NaN normal");
  expect_invalid([](MeshData& m) { m.weights[0].x = kNan; }, "NaN weight");
  MeshData non_indexed;
  non_indexed.positions = {{0, 0, 0}, {1, 0, 0}};
  non_indexed.normals.assign(2, {0, 0, 1});
  EXPECT_THROW(non_indexed.validate(), render::Error) << "2 vertices, non-indexed";
}

TEST(TextureData, RejectsBadSizes) {
  EXPECT_NO_THROW(testing::make_checkerboard(4, 2, 1).validate());
  TextureData t = testing::make_checkerboard(4, 4, 1);
  t.rgba.pop_back();
  EXPECT_THROW(t.validate(), render::Error);
  EXPECT_THROW(TextureData{}.validate(), render::Error);
  TextureData huge;
  huge.width = 20000;
  huge.height = 1;
  EXPECT_THROW(huge.validate(), render::Error);
}

TEST(MaterialDesc, RejectsBadFactors) {
  EXPECT_NO_THROW(MaterialDesc{}.validate());
  EXPECT_THROW((MaterialDesc{.base_color_factor = {kNan, 1, 1, 1}}.validate()), render::Error);
  EXPECT_THROW((MaterialDesc{.base_color_factor = {-1, 1, 1, 1}}.validate()), render::Error);
  EXPECT_THROW((MaterialDesc{.specular_color = {-1, 0, 0}}.validate()), render::Error);
  EXPECT_THROW((MaterialDesc{.shininess = 0.0f}.validate()), render::Error);
  EXPECT_THROW((MaterialDesc{.shininess = kNan}.validate()), render::Error);
}

}  // namespace
}  // namespace skitter::render
