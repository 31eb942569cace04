#include "skitter/assets/bounds.hpp"

#include <gtest/gtest.h>

#include "gltf_test_util.hpp"
#include "skitter/assets/animation_sampling.hpp"
#include "skitter/assets/scene_pose.hpp"

namespace skitter::assets {
namespace {

TEST(Bounds, StaticMeshUsesTheNodeTransform) {
  // Triangle (0,0,0) (1,0,0) (0,2,0) on a node moved by (0,0,5) and one by (-3,0,0).
  test::GltfBuilder b;
  b.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 2, 0}, test::kFloat, "VEC3");
  const Model m = test::load_text(b.json(
      R"("scenes":[{"nodes":[0,1]}],"nodes":[{"mesh":0,"translation":[0,0,5]},)"
      R"({"mesh":0,"translation":[-3,0,0]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}])"));
  const Aabb box = compute_bounds(m, 0, compute_global_transforms(m, 0, make_rest_pose(m)));
  ASSERT_FALSE(box.empty);
  EXPECT_EQ(box.min, glm::vec3(-3, 0, 0));
  EXPECT_EQ(box.max, glm::vec3(1, 2, 5));
  EXPECT_EQ(box.center(), glm::vec3(-1, 1, 2.5f));
}

TEST(Bounds, EmptySceneGivesAnEmptyBox) {
  const Model m =
      test::load_text(test::GltfBuilder().json(R"("scenes":[{"nodes":[0]}],"nodes":[{}])"));
  EXPECT_TRUE(compute_bounds(m, 0, compute_global_transforms(m, 0, make_rest_pose(m))).empty);
}

TEST(Bounds, BadArgumentsThrow) {
  const Model m =
      test::load_text(test::GltfBuilder().json(R"("scenes":[{"nodes":[0]}],"nodes":[{}])"));
  EXPECT_THROW(compute_bounds(m, 1, std::vector<glm::mat4>(1)), assets::Error);
  EXPECT_THROW(compute_bounds(m, 0, std::vector<glm::mat4>(3)), assets::Error);
}

TEST(Bounds, CesiumManIsAboutOneAndAHalfMetresTall) {
  // The glTF is Y up after its root matrix; a standing man from the floor up.
  const Model m = load_gltf(test::shared_models_dir() + "/CesiumMan.gltf");
  Pose pose = make_rest_pose(m);
  const Aabb rest = compute_bounds(m, 0, compute_global_transforms(m, 0, pose));
  EXPECT_NEAR(rest.min.y, 0.0f, 0.05f);
  EXPECT_NEAR(rest.extent().y, 1.5f, 0.1f);
  EXPECT_LT(rest.extent().x, 1.0f);
  // Mid-stride the arms and legs swing: the box changes but stays man-sized.
  sample_animation(m, 0, 1.0f, pose);
  const Aabb walking = compute_bounds(m, 0, compute_global_transforms(m, 0, pose));
  EXPECT_GT(walking.extent().y, 1.3f);
  EXPECT_LT(walking.extent().y, 1.7f);
  EXPECT_NE(walking.min, rest.min);
}

TEST(Bounds, FoxSkinnedMeshIgnoresItsNodeTransform) {
  // Fox.glb: the fox stands on a display base about 3.5 m across (base radius 1.73 after its 1.99
  // scale); everything fits in a few metres.
  const Model m = load_gltf(test::shared_models_dir() + "/Fox.glb");
  const Aabb box = compute_bounds(m, 0, compute_global_transforms(m, 0, make_rest_pose(m)));
  ASSERT_FALSE(box.empty);
  EXPECT_NEAR(box.extent().x, 3.46f, 0.1f);
  EXPECT_GT(box.extent().y, 1.0f);
  EXPECT_LT(box.extent().y, 4.0f);
}

TEST(Bounds, TwoBoneSkinnedMeshFramesTheSkinnedVertices) {
  // The same two-bone rig as skinning_test: skinned vertices (1.5,.5,0), (0,0,0), (1,0,0); the
  // mesh node's +100 x is ignored for skinned meshes.
  test::GltfBuilder b;
  b.add(std::vector<float>{2, 0, 0, 0, 0, 0, 1, 0, 0}, test::kFloat, "VEC3");
  b.add(std::vector<std::uint8_t>{0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}, test::kUbyte, "VEC4");
  b.add(std::vector<float>{0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, test::kFloat, "VEC4");
  b.add(std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,  0, 0, 1,
                           1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1},
        test::kFloat, "MAT4");
  const Model m = test::load_text(b.json(
      R"("scenes":[{"nodes":[0,1]}],"nodes":[{"mesh":0,"skin":0,"translation":[100,0,0]},)"
      R"({"children":[2]},{"translation":[1,0,0],"rotation":[0,0,0.70710678,0.70710678]}],)"
      R"("skins":[{"joints":[1,2],"inverseBindMatrices":3}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2}}]}])"));
  const Aabb box = compute_bounds(m, 0, compute_global_transforms(m, 0, make_rest_pose(m)));
  EXPECT_NEAR(box.min.x, 0.0f, 1e-5f);
  EXPECT_NEAR(box.max.x, 1.5f, 1e-5f);
  EXPECT_NEAR(box.max.y, 0.5f, 1e-5f);
}

}  // namespace
}  // namespace skitter::assets
