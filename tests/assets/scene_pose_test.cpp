#include "skitter/assets/scene_pose.hpp"

#include <gtest/gtest.h>

#include "gltf_test_util.hpp"

namespace skitter::assets {
namespace {

// Scene:  0 (matrix: translate +10 x)
//         `-- 1 (TRS: translate +1 y, rotate 90 deg about z)
//              `-- 2 (TRS: translate +1 x)
//         3 (not in the scene)
const char* kChain =
    R"("scenes":[{"nodes":[0]}],"nodes":[)"
    R"({"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1],"children":[1]},)"
    R"({"translation":[0,1,0],"rotation":[0,0,0.70710678,0.70710678],"children":[2]},)"
    R"({"translation":[1,0,0]},{"translation":[5,5,5]}])";

glm::vec3 origin_of(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

TEST(ScenePose, GlobalTransformsChainParentsBeforeChildren) {
  const Model m = test::load_text(test::GltfBuilder().json(kChain));
  ASSERT_EQ(m.scenes[0].node_order, (std::vector<int>{0, 1, 2}));
  const auto g = compute_global_transforms(m, 0, make_rest_pose(m));
  EXPECT_NEAR(glm::distance(origin_of(g[0]), glm::vec3(10, 0, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(origin_of(g[1]), glm::vec3(10, 1, 0)), 0.0f, 1e-6f);
  // Node 2's +1 x is rotated by its parent's 90 degrees into +1 y.
  EXPECT_NEAR(glm::distance(origin_of(g[2]), glm::vec3(10, 2, 0)), 0.0f, 1e-6f);
  EXPECT_EQ(g[3], glm::mat4(1.0f));  // outside the scene
}

TEST(ScenePose, PoseOverridesTrsButNotMatrices) {
  const Model m = test::load_text(test::GltfBuilder().json(kChain));
  Pose pose = make_rest_pose(m);
  pose.local[0].translation = {99, 99, 99};  // node 0 has a matrix: ignored
  pose.local[1].rotation = glm::quat(1, 0, 0, 0);
  const auto g = compute_global_transforms(m, 0, pose);
  EXPECT_NEAR(glm::distance(origin_of(g[2]), glm::vec3(11, 1, 0)), 0.0f, 1e-6f);
}

TEST(ScenePose, OrderIsDepthFirst) {
  // 0 -> {1 -> {3}, 2}: depth first visits 0, 1, 3, 2.
  const Model m = test::load_text(test::GltfBuilder().json(
      R"("scenes":[{"nodes":[0]}],"nodes":[{"children":[1,2]},{"children":[3]},{},{}])"));
  EXPECT_EQ(m.scenes[0].node_order, (std::vector<int>{0, 1, 3, 2}));
}

TEST(ScenePose, BadArgumentsThrow) {
  const Model m = test::load_text(test::GltfBuilder().json(kChain));
  const Pose pose = make_rest_pose(m);
  std::vector<glm::mat4> out(m.nodes.size());
  EXPECT_THROW(compute_global_transforms(m, 1, pose, out), assets::Error);
  EXPECT_THROW(compute_global_transforms(m, -1, pose, out), assets::Error);
  std::vector<glm::mat4> short_out(2);
  EXPECT_THROW(compute_global_transforms(m, 0, pose, short_out), assets::Error);
  EXPECT_THROW(compute_global_transforms(m, 0, Pose{}, out), assets::Error);
  EXPECT_THROW(local_matrix(m, pose, 7), assets::Error);
}

TEST(ScenePose, OrderSceneNodesRejectsANodeReachedTwice) {
  Model m;
  m.nodes.resize(2);
  m.nodes[0].children = {1};
  m.scenes.push_back(Scene{"", {0, 1}, {}});
  EXPECT_THROW(order_scene_nodes(m), assets::Error);
}

}  // namespace
}  // namespace skitter::assets
