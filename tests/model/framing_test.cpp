// frame_camera against hand-worked geometry: the box's bounding sphere at the distance where it
// fits the narrower field of view with a 5% margin, every corner in view, the centre in the middle.

#include "skitter/model/framing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace skitter::model {
namespace {

// Vulkan clip space after the divide: x, y in [-1, 1], depth in [0, 1].
glm::vec3 to_ndc(const render::Camera& camera, const glm::vec3& p) {
  const glm::vec4 clip = camera.projection * camera.view * glm::vec4(p, 1.0f);
  return glm::vec3(clip) / clip.w;
}

void expect_whole_box_in_view(const render::Camera& camera, const assets::Aabb& box) {
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                      (corner & 4) ? box.max.z : box.min.z);
    const glm::vec3 ndc = to_ndc(camera, p);
    EXPECT_LE(std::abs(ndc.x), 1.0f) << corner;
    EXPECT_LE(std::abs(ndc.y), 1.0f) << corner;
    EXPECT_GT(ndc.z, 0.0f) << corner;
    EXPECT_LT(ndc.z, 1.0f) << corner;
  }
  const glm::vec3 centre = to_ndc(camera, box.center());
  EXPECT_NEAR(centre.x, 0.0f, 1e-5f);
  EXPECT_NEAR(centre.y, 0.0f, 1e-5f);
}

const float kFov = 0.7f;

TEST(FrameCamera, WideFrameFitsTheSphereVertically) {
  // A 2 x 4 x 4 box: bounding sphere radius sqrt(1 + 4 + 4) = 3.
  const assets::Aabb box{glm::vec3(9, -2, -2), glm::vec3(11, 2, 2), false};
  const render::Camera camera = frame_camera(box, 16.0f / 9.0f);
  // Wider than tall: the vertical 40 degrees is the narrower; sin(half angle) = r / d / 1.05.
  EXPECT_NEAR(glm::length(camera.position - box.center()), 3.0f / std::sin(kFov / 2) * 1.05f,
              1e-4f);
  EXPECT_GT(camera.position.y, box.center().y);  // a little above
  EXPECT_GT(camera.position.x, box.center().x);  // and to the right
  EXPECT_GT(camera.position.z, box.center().z);  // from the front
  expect_whole_box_in_view(camera, box);
}

TEST(FrameCamera, TallFrameFitsTheSphereHorizontally) {
  const assets::Aabb box{glm::vec3(-1, 0, -1), glm::vec3(1, 3, 1), false};
  const float aspect = 0.5f;
  const render::Camera camera = frame_camera(box, aspect);
  // Horizontal half angle: atan(tan(20 degrees) * 0.5).
  const float half = std::atan(std::tan(kFov / 2) * aspect);
  const float radius = 0.5f * glm::length(box.extent());
  EXPECT_NEAR(glm::length(camera.position - box.center()), radius / std::sin(half) * 1.05f, 1e-4f);
  expect_whole_box_in_view(camera, box);
}

TEST(FrameCamera, EmptyBoxFramesTheUnitSphereAtTheOrigin) {
  const render::Camera camera = frame_camera(assets::Aabb{}, 1.0f);
  EXPECT_NEAR(glm::length(camera.position), 1.0f / std::sin(kFov / 2) * 1.05f, 1e-4f);
  const glm::vec3 origin = to_ndc(camera, glm::vec3(0.0f));
  EXPECT_NEAR(origin.x, 0.0f, 1e-5f);
  EXPECT_NEAR(origin.y, 0.0f, 1e-5f);
}

TEST(FrameCamera, RefusesANonPositiveAspect) {
  const assets::Aabb box{glm::vec3(-1), glm::vec3(1), false};
  EXPECT_THROW(frame_camera(box, 0.0f), render::Error);
  EXPECT_THROW(frame_camera(box, -1.0f), render::Error);
}

}  // namespace
}  // namespace skitter::model
