// GPU skinning against a CPU reference written here: linear blend skinning p' = sum w_i J_i p and
// n' = inverse-transpose(sum w_i J_i) n (glm::inverseTranspose, a different formula from the
// shader's cofactor form), on a generated two-bone beam. The capture pass runs the vertex
// shader's own skinning function (shaders/include/skinning.glsl) in a compute shader.
//
//   joint 0 at x = 0        joint 1 at x = 1
//   o=====================o======================>  x = 2
//           bone 0                bone 1
//   weight of joint 1: 0 up to x = 0.75, ramping to 1 at x = 1.25

#include <gtest/gtest.h>

#include <vector>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "image_compare.hpp"
#include "render_fixture.hpp"
#include "test_hooks.hpp"  // engine/render/src
#include "test_meshes.hpp"

namespace skitter::render {
namespace {

using testing::kPi;

// Bind pose: joint 0 at the origin, joint 1 at x = 1; inverse bind matrices undo those.
// Pose: joint 0 turned 20 degrees about Z; joint 1 turned another 70 degrees at its end of bone 0
// and stretched non-uniformly (1, 1.5, 0.7) so normals need the inverse transpose.
std::vector<glm::mat4> bent_joint_matrices(float bend0 = 20.0f, float bend1 = 70.0f,
                                           glm::vec3 stretch = {1.0f, 1.5f, 0.7f}) {
  const glm::mat4 identity(1.0f);
  const glm::mat4 global0 = glm::rotate(identity, bend0 * kPi / 180, {0, 0, 1});
  const glm::mat4 global1 = global0 * glm::translate(identity, {1, 0, 0}) *
                            glm::rotate(identity, bend1 * kPi / 180, {0, 0, 1}) *
                            glm::scale(identity, stretch);
  const glm::mat4 ibm0 = identity;
  const glm::mat4 ibm1 = glm::translate(identity, {-1, 0, 0});
  return {global0 * ibm0, global1 * ibm1};
}

class SkinningTest : public testing::RenderTest {};

TEST_F(SkinningTest, CaptureMatchesCpuReference) {
  const MeshData beam = testing::make_two_bone_beam();
  const std::vector<glm::mat4> joints = bent_joint_matrices();
  const detail::SkinningCapture capture =
      detail::capture_skinning(*renderer, renderer->create_mesh(beam), joints);
  ASSERT_EQ(capture.positions.size(), beam.positions.size());
  for (std::size_t v = 0; v < beam.positions.size(); ++v) {
    glm::mat4 skin(0.0f);
    for (int k = 0; k < 4; ++k) skin += beam.weights[v][k] * joints[beam.joints[v][k]];
    const glm::vec3 p = glm::vec3(skin * glm::vec4(beam.positions[v], 1.0f));
    const glm::vec3 n = glm::normalize(glm::inverseTranspose(glm::mat3(skin)) * beam.normals[v]);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(capture.positions[v][c], p[c], 1e-5f) << "vertex " << v;
    const glm::vec3 gpu_n = glm::normalize(glm::vec3(capture.normals[v]));
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(gpu_n[c], n[c], 1e-4f) << "normal of vertex " << v;
  }
}

TEST_F(SkinningTest, HandWorkedRightAngleBend) {
  // Joint 0 still, joint 1 turned 90 degrees about Z at x = 1: the tip (2, 0.2, 0.2), fully on
  // joint 1, goes to (1 - 0.2, 1, 0.2); the root (0, -0.2, -0.2), fully on joint 0, stays.
  const MeshData beam = testing::make_two_bone_beam();
  const auto joints = bent_joint_matrices(0.0f, 90.0f, glm::vec3(1.0f));
  const detail::SkinningCapture capture =
      detail::capture_skinning(*renderer, renderer->create_mesh(beam), joints);
  bool saw_tip = false, saw_root = false;
  for (std::size_t v = 0; v < beam.positions.size(); ++v) {
    const glm::vec3 p = beam.positions[v];
    if (p == glm::vec3(2.0f, 0.2f, 0.2f)) {
      saw_tip = true;
      EXPECT_NEAR(capture.positions[v].x, 0.8f, 1e-5f);
      EXPECT_NEAR(capture.positions[v].y, 1.0f, 1e-5f);
      EXPECT_NEAR(capture.positions[v].z, 0.2f, 1e-5f);
    }
    if (p == glm::vec3(0.0f, -0.2f, -0.2f)) {
      saw_root = true;
      EXPECT_NEAR(capture.positions[v].x, 0.0f, 1e-6f);
      EXPECT_NEAR(capture.positions[v].y, -0.2f, 1e-6f);
    }
  }
  EXPECT_TRUE(saw_tip);
  EXPECT_TRUE(saw_root);
}

TEST_F(SkinningTest, SixteenBitJointIndices) {
  // Joint 300 (beyond a byte) carries bone 1; the 299 matrices between are far-off decoys.
  const MeshData beam = testing::make_two_bone_beam(8, 300);
  const auto bent = bent_joint_matrices();
  std::vector<glm::mat4> joints(301, glm::translate(glm::mat4(1.0f), {100, 100, 100}));
  joints[0] = bent[0];
  joints[300] = bent[1];
  const detail::SkinningCapture capture =
      detail::capture_skinning(*renderer, renderer->create_mesh(beam), joints);
  const MeshData reference_beam = testing::make_two_bone_beam(8, 1);
  const detail::SkinningCapture reference =
      detail::capture_skinning(*renderer, renderer->create_mesh(reference_beam), bent);
  for (std::size_t v = 0; v < beam.positions.size(); ++v) {
    for (int c = 0; c < 3; ++c) ASSERT_EQ(capture.positions[v][c], reference.positions[v][c]);
  }
}

TEST_F(SkinningTest, RejectsBadCaptureInput) {
  const MeshHandle beam = renderer->create_mesh(testing::make_two_bone_beam());
  const MeshHandle quad = renderer->create_mesh(testing::make_quad(1.0f));
  const auto joints = bent_joint_matrices();
  EXPECT_THROW(detail::capture_skinning(*renderer, quad, joints), render::Error);
  EXPECT_THROW(detail::capture_skinning(*renderer, beam, std::span(joints).first(1)),
               render::Error);
  EXPECT_THROW(detail::capture_skinning(*renderer, MeshHandle{}, joints), render::Error);
  auto projective = joints;
  projective[1][0][3] = 0.5f;
  EXPECT_THROW(detail::capture_skinning(*renderer, beam, projective), render::Error);
}

TEST_F(SkinningTest, DrawRejectsTooFewJointsAndStaticMeshes) {
  const MeshHandle beam = renderer->create_mesh(testing::make_two_bone_beam());
  const MeshHandle quad = renderer->create_mesh(testing::make_quad(1.0f));
  const MaterialHandle material = renderer->create_material({});
  const auto joints = bent_joint_matrices();
  Scene scene;
  scene.add_skinned_instance(beam, material, glm::mat4(1.0f), std::span(joints).first(1));
  EXPECT_THROW(renderer->draw(*target, scene), render::Error);
  scene.clear();
  scene.add_skinned_instance(quad, material, glm::mat4(1.0f), joints);
  EXPECT_THROW(renderer->draw(*target, scene), render::Error);
  // The renderer stays usable after a rejected scene.
  scene.clear();
  scene.add_skinned_instance(beam, material, glm::mat4(1.0f), joints);
  EXPECT_TRUE(renderer->draw(*target, scene));
}

TEST_F(SkinningTest, GoldenBentBeam) {
  MaterialDesc desc;
  desc.base_color_factor = {0.3f, 0.7f, 0.9f, 1.0f};
  Scene scene;
  scene.camera =
      Camera::perspective({1.0f, 1.0f, 3.5f}, {0.8f, 0.6f, 0}, {0, 1, 0}, 0.9f, 1.0f, 0.1f, 20.0f);
  scene.ambient = glm::vec3(0.15f);
  scene.add_light(DirectionalLight{{-0.3f, -0.6f, -1.0f}, glm::vec3(0.9f)});
  const auto joints = bent_joint_matrices(20.0f, 70.0f, glm::vec3(1.0f));
  scene.add_skinned_instance(renderer->create_mesh(testing::make_two_bone_beam()),
                             renderer->create_material(desc), glm::mat4(1.0f), joints);
  EXPECT_TRUE(testing::matches_golden(render(scene), driver(), "skinning_two_bone"));
}

}  // namespace
}  // namespace skitter::render
