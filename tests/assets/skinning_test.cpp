#include "skitter/assets/skinning.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "expect_math.hpp"
#include "gltf_test_util.hpp"
#include "skitter/assets/scene_pose.hpp"

namespace skitter::assets {
namespace {

using test::GltfBuilder;
using test::kFloat;
using test::kUbyte;

// Two bones:      joint A (node 1, at the origin, identity)
//                  `-- joint B (node 2, at (1,0,0), rotated 90 degrees about +Z)
// Bind pose: B unrotated at (1,0,0), so IBM(B) = translate(-1,0,0); IBM(A) = identity.
// The mesh node 0 is translated by +100 x: glTF says that transform is ignored for skinning.
//
//   v0 = (2,0,0), weights A 0.5 / B 0.5 -> A gives (2,0,0); B gives T(1) R90 T(-1) (2,0,0) =
//        (1,1,0); blend = (1.5, 0.5, 0). Its normal (0,1,0) goes through 0.5 (I + R90), a 45 degree
//        rotation scaled by 1/sqrt 2, so it comes out as (-sqrt .5, sqrt .5, 0).
//   v1 = (0,0,0), weight A 1 -> (0,0,0);   v2 = (1,0,0), weight B 1 -> (1,0,0), normal (-1,0,0).
Model two_bone_model(bool with_inverse_bind_matrices) {
  GltfBuilder b;
  b.add(std::vector<float>{2, 0, 0, 0, 0, 0, 1, 0, 0}, kFloat, "VEC3");
  b.add(std::vector<float>{0, 1, 0, 0, 1, 0, 0, 1, 0}, kFloat, "VEC3");
  b.add(std::vector<std::uint8_t>{0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}, kUbyte, "VEC4");
  b.add(std::vector<float>{0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, kFloat, "VEC4");
  b.add(std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,  0, 0, 1,
                           1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1},
        kFloat, "MAT4");
  return test::load_text(b.json(
      std::string(R"("scenes":[{"nodes":[0,1]}],"nodes":[)"
                  R"({"mesh":0,"skin":0,"translation":[100,0,0]},{"children":[2]},)"
                  R"({"translation":[1,0,0],"rotation":[0,0,0.70710678,0.70710678]}],)"
                  R"("skins":[{"joints":[1,2])") +
      (with_inverse_bind_matrices ? R"(,"inverseBindMatrices":4)" : "") +
      R"(}],"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"JOINTS_0":2,"WEIGHTS_0":3}}]}])"));
}

TEST(Skinning, TwoBoneBlendMatchesHandComputedPositionsAndNormals) {
  const Model m = two_bone_model(true);
  const auto global = compute_global_transforms(m, 0, make_rest_pose(m));
  const auto joints = compute_joint_matrices(m, 0, global);
  const Primitive& p = m.meshes[0].primitives[0];
  std::vector<glm::vec3> positions(3), normals(3);
  skin_vertices_cpu(p, joints, positions, normals);
  EXPECT_VEC3_NEAR(positions[0], glm::vec3(1.5f, 0.5f, 0), 1e-5f);
  EXPECT_VEC3_NEAR(positions[1], glm::vec3(0, 0, 0), 1e-5f);
  EXPECT_VEC3_NEAR(positions[2], glm::vec3(1, 0, 0), 1e-5f);
  const float h = std::sqrt(0.5f);
  EXPECT_VEC3_NEAR(normals[0], glm::vec3(-h, h, 0), 1e-5f);
  EXPECT_VEC3_NEAR(normals[1], glm::vec3(0, 1, 0), 1e-5f);
  EXPECT_VEC3_NEAR(normals[2], glm::vec3(-1, 0, 0), 1e-5f);
}

TEST(Skinning, MissingInverseBindMatricesMeanIdentity) {
  // IBM(B) = identity: v2 = (1,0,0) goes through T(1) R90: (0,1,0) + (1,0,0) = (1,1,0).
  const Model m = two_bone_model(false);
  const auto joints =
      compute_joint_matrices(m, 0, compute_global_transforms(m, 0, make_rest_pose(m)));
  std::vector<glm::vec3> positions(3);
  skin_vertices_cpu(m.meshes[0].primitives[0], joints, positions, {});
  EXPECT_VEC3_NEAR(positions[2], glm::vec3(1, 1, 0), 1e-5f);
}

TEST(Skinning, NonUniformScaleKeepsNormalsPerpendicular) {
  // One joint scaling x by 4: a surface along the diagonal x = y has normal (1,-1,0)/sqrt2 before;
  // after, the surface runs along (4,1,0), so the normal is (1,-4,0)/sqrt17 (inverse transpose).
  Primitive p;
  p.positions = {{1, 1, 0}};
  p.normals = {glm::normalize(glm::vec3(1, -1, 0))};
  p.joints = {{0, 0, 0, 0}};
  p.weights = {{1, 0, 0, 0}};
  const glm::mat4 scale_x = glm::mat4(glm::vec4(4, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                      glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1));
  std::vector<glm::vec3> positions(1), normals(1);
  skin_vertices_cpu(p, std::vector<glm::mat4>{scale_x}, positions, normals);
  EXPECT_VEC3_NEAR(positions[0], glm::vec3(4, 1, 0), 1e-5f);
  EXPECT_VEC3_NEAR(normals[0], glm::vec3(1, -4, 0) / std::sqrt(17.0f), 1e-5f);
}

TEST(Skinning, CesiumManRestPoseReproducesTheBindPositions) {
  // Cesium Man's rest pose is its bind pose: skinned = global(mesh node) * original position.
  const Model m = load_gltf(test::shared_models_dir() + "/CesiumMan.gltf");
  const auto global = compute_global_transforms(m, m.default_scene, make_rest_pose(m));
  const auto joints = compute_joint_matrices(m, 0, global);
  const int mesh_node = 1;  // {"mesh":0,"skin":0}
  ASSERT_EQ(m.nodes[mesh_node].skin, 0);
  const Primitive& p = m.meshes[0].primitives[0];
  std::vector<glm::vec3> positions(p.positions.size()), normals(p.positions.size());
  skin_vertices_cpu(p, joints, positions, normals);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3 expected = glm::vec3(global[mesh_node] * glm::vec4(p.positions[i], 1.0f));
    ASSERT_LT(glm::distance(positions[i], expected), 1e-4f) << "vertex " << i;
    ASSERT_NEAR(glm::length(normals[i]), 1.0f, 1e-4f);
  }
}

TEST(Skinning, FoxAtTheBindPoseIsUnchanged) {
  // Joint globals equal to inverse(IBM) are the bind pose: every joint matrix is the identity,
  // so with weights summing to 1 each vertex stays where the file put it.
  const Model m = load_gltf(test::shared_models_dir() + "/Fox.glb");
  std::vector<glm::mat4> global(m.nodes.size(), glm::mat4(1.0f));
  for (std::size_t j = 0; j < m.skins[0].joints.size(); ++j)
    global[static_cast<std::size_t>(m.skins[0].joints[j])] =
        glm::inverse(m.skins[0].inverse_bind_matrices[j]);
  const auto joints = compute_joint_matrices(m, 0, global);
  const Primitive& p = m.meshes[0].primitives[0];
  std::vector<glm::vec3> positions(p.positions.size());
  skin_vertices_cpu(p, joints, positions, {});
  for (std::size_t i = 0; i < positions.size(); ++i)
    ASSERT_LT(glm::distance(positions[i], p.positions[i]), 1e-3f) << "vertex " << i;
}

TEST(Skinning, BadArgumentsThrow) {
  const Model m = two_bone_model(true);
  const auto global = compute_global_transforms(m, 0, make_rest_pose(m));
  std::vector<glm::mat4> one(1);
  EXPECT_THROW(compute_joint_matrices(m, 0, global, one), assets::Error);
  EXPECT_THROW(compute_joint_matrices(m, 3, global), assets::Error);
  EXPECT_THROW(compute_joint_matrices(m, 0, std::vector<glm::mat4>(1)), assets::Error);
  std::vector<glm::vec3> positions(3), wrong(2);
  EXPECT_THROW(skin_vertices_cpu(m.meshes[0].primitives[0], one, positions, {}), assets::Error);
  const auto joints = compute_joint_matrices(m, 0, global);
  EXPECT_THROW(skin_vertices_cpu(m.meshes[0].primitives[0], joints, wrong, {}), assets::Error);
  EXPECT_THROW(skin_vertices_cpu(Primitive{}, joints, {}, {}), assets::Error);
}

}  // namespace
}  // namespace skitter::assets
