// Scene: what is stored per frame and every invalid input.

#include <gtest/gtest.h>

#include <limits>

#include "skitter/render/scene.hpp"

namespace skitter::render {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
const MeshHandle kMesh{0};
const MaterialHandle kMaterial{0};

TEST(Scene, StoresNormalisedLightsAndInstances) {
  Scene scene;
  scene.add_light(DirectionalLight{{0, -2, 0}, {1, 1, 1}});
  scene.add_light(SpotLight{{0, 1, 0}, {3, 0, 4}, {1, 0, 0}, 5.0f, {1, 0.5f, 0}});
  ASSERT_EQ(scene.lights().size(), 2u);
  EXPECT_EQ(scene.lights()[0].direction, glm::vec3(0, -1, 0));
  EXPECT_NEAR(scene.lights()[1].direction.x, 0.6f, 1e-6f);
  EXPECT_NEAR(scene.lights()[1].direction.z, 0.8f, 1e-6f);
  glm::mat4 joints[3] = {glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f)};
  joints[1][3] = glm::vec4(1, 2, 3, 1);
  joints[2][3] = glm::vec4(4, 5, 6, 1);
  scene.add_instance(kMesh, kMaterial, glm::mat4(1.0f));
  scene.add_skinned_instance(kMesh, kMaterial, glm::mat4(1.0f), joints);
  scene.add_skinned_instance(kMesh, kMaterial, glm::mat4(1.0f), std::span(joints).first(2));
  ASSERT_EQ(scene.instances().size(), 3u);
  EXPECT_EQ(scene.instances()[0].joint_count, 0u);
  EXPECT_EQ(scene.instances()[1].joint_offset, 0u);
  EXPECT_EQ(scene.instances()[2].joint_offset, 3u);
  EXPECT_EQ(scene.instances()[2].joint_count, 2u);
  ASSERT_EQ(scene.joint_matrices().size(), 5u);
  EXPECT_EQ(scene.joint_matrices()[2], joints[2]);
  EXPECT_EQ(scene.joint_matrices()[4], joints[1]);
  scene.add_line({0, 0, 0}, {1, 0, 0}, {1, 1, 0});
  EXPECT_EQ(scene.line_vertices().size(), 2u);
  scene.clear();
  EXPECT_TRUE(scene.lights().empty());
  EXPECT_TRUE(scene.instances().empty());
  EXPECT_TRUE(scene.joint_matrices().empty());
  EXPECT_TRUE(scene.line_vertices().empty());
}

TEST(Scene, RejectsInvalidLights) {
  Scene scene;
  EXPECT_THROW(scene.add_light(DirectionalLight{{0, 0, 0}, {1, 1, 1}}), render::Error);
  EXPECT_THROW(scene.add_light(DirectionalLight{{kNan, -1, 0}, {1, 1, 1}}), render::Error);
  EXPECT_THROW(scene.add_light(DirectionalLight{{0, -1, 0}, {-1, 1, 1}}), render::Error);
  EXPECT_THROW(scene.add_light(PointLight{{kNan, 0, 0}, {1, 1, 1}, {}}), render::Error);
  EXPECT_THROW(scene.add_light(PointLight{{0, 0, 0}, {1, 1, 1}, {0, 0, 0}}), render::Error);
  EXPECT_THROW(scene.add_light(PointLight{{0, 0, 0}, {1, 1, 1}, {1, -0.5f, 0}}), render::Error);
  EXPECT_THROW(scene.add_light(PointLight{{0, 0, 0}, {1, kNan, 1}, {}}), render::Error);
  for (float range : {0.0f, -2.0f, kNan, std::numeric_limits<float>::denorm_min()}) {
    EXPECT_THROW(scene.add_light(PointLight{{0, 0, 0}, {1, 1, 1}, {}, range}), render::Error);
    EXPECT_THROW(scene.add_light(SpotLight{{0, 0, 0}, {0, -1, 0}, {1, 1, 1}, 2.0f, {}, range}),
                 render::Error);
  }
  EXPECT_THROW(scene.add_light(SpotLight{{0, 0, 0}, {0, -1, 0}, {1, 1, 1}, -1.0f, {}}),
               render::Error);
  EXPECT_THROW(scene.add_light(SpotLight{{0, 0, 0}, {0, 0, 0}, {1, 1, 1}, 2.0f, {}}),
               render::Error);
  EXPECT_THROW(scene.add_light(SpotLight{{0, 0, 0}, {0, -1, 0}, {1, 1, 1}, kNan, {}}),
               render::Error);
  EXPECT_TRUE(scene.lights().empty());
}

TEST(Scene, AffineMeansLastRowZeroZeroZeroOne) {
  EXPECT_TRUE(is_affine(glm::mat4(1.0f)));
  glm::mat4 m(2.0f);
  m[3] = glm::vec4(5, 6, 7, 1);  // scale and translation: affine
  EXPECT_TRUE(is_affine(m));
  m[0][3] = 0.01f;
  EXPECT_FALSE(is_affine(m));
  EXPECT_FALSE(is_affine(glm::mat4(2.0f)));  // w scaled by 2
}

TEST(Scene, RejectsMoreThanMaxLights) {
  Scene scene;
  for (std::size_t i = 0; i < Scene::kMaxLights; ++i) scene.add_light(PointLight{});
  EXPECT_THROW(scene.add_light(PointLight{}), render::Error);
}

TEST(Scene, RejectsInvalidInstancesAndLines) {
  Scene scene;
  glm::mat4 bad(1.0f);
  bad[3][0] = kNan;
  const glm::mat4 joints[1] = {glm::mat4(1.0f)};
  EXPECT_THROW(scene.add_instance(MeshHandle{}, kMaterial, glm::mat4(1.0f)), render::Error);
  EXPECT_THROW(scene.add_instance(kMesh, MaterialHandle{}, glm::mat4(1.0f)), render::Error);
  EXPECT_THROW(scene.add_instance(kMesh, kMaterial, bad), render::Error);
  EXPECT_THROW(scene.add_skinned_instance(kMesh, kMaterial, glm::mat4(1.0f), {}), render::Error);
  EXPECT_THROW(scene.add_skinned_instance(kMesh, kMaterial, bad, joints), render::Error);
  const glm::mat4 bad_joints[1] = {bad};
  EXPECT_THROW(scene.add_skinned_instance(kMesh, kMaterial, glm::mat4(1.0f), bad_joints),
               render::Error);
  glm::mat4 projective(1.0f);
  projective[2][3] = -1.0f;  // a perspective-like last row
  const glm::mat4 projective_joints[1] = {projective};
  EXPECT_THROW(scene.add_skinned_instance(kMesh, kMaterial, glm::mat4(1.0f), projective_joints),
               render::Error);
  EXPECT_THROW(scene.add_line({kNan, 0, 0}, {1, 0, 0}, {1, 1, 1}), render::Error);
  EXPECT_THROW(scene.add_line({0, 0, 0}, {1, 0, 0}, {-1, 1, 1}), render::Error);
  EXPECT_TRUE(scene.instances().empty());
  EXPECT_TRUE(scene.joint_matrices().empty());
  EXPECT_TRUE(scene.line_vertices().empty());
}

}  // namespace
}  // namespace skitter::render
