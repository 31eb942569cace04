#include "follow_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "skitter/core/math.hpp"

namespace skitter::game {
namespace {

using skitter::core::kPi;

// Side view: the eye sits `distance` from the look point at `pitch` above the horizon, behind the
// spider (opposite its forward):
//      eye
//        .   distance
//     pitch .
//  ----------- look point (body + look_height) ---> spider's forward
TEST(FollowCamera, StartsBehindAndAboveLookingAtTheSpider) {
  FollowCameraSettings s;
  const glm::vec3 body(1, 2, 3);
  const FollowCamera camera(s, body, 0.0f);  // spider faces +Z
  const CameraView v = camera.view();
  const glm::vec3 look = body + glm::vec3(0, s.look_height, 0);
  EXPECT_NEAR(v.target.y, look.y, 1e-6f);
  EXPECT_NEAR(glm::length(v.eye - look), s.distance, 1e-5f);
  EXPECT_NEAR(v.eye.y - look.y, s.distance * std::sin(s.pitch), 1e-5f);
  EXPECT_NEAR(v.eye.z - look.z, -s.distance * std::cos(s.pitch), 1e-5f);  // behind: -Z
  EXPECT_NEAR(v.eye.x, look.x, 1e-6f);
}

TEST(FollowCamera, LagsThenSettlesBehindAMovedSpider) {
  FollowCameraSettings s;
  FollowCamera camera(s, glm::vec3(0), 0.0f);
  const glm::vec3 moved(5, 0, 0);
  const float yaw = 0.5f * kPi;  // now facing +X
  camera.update(0.02f, moved, yaw);
  EXPECT_GT(glm::length(camera.view().eye - camera.desired_eye(moved, yaw)), 1.0f) << "it lags";
  for (int i = 0; i < 1000; ++i) camera.update(0.02f, moved, yaw);
  EXPECT_NEAR(glm::length(camera.view().eye - camera.desired_eye(moved, yaw)), 0.0f, 1e-3f);
  EXPECT_NEAR(camera.view().eye.x, 5.0f - s.distance * std::cos(s.pitch), 1e-3f);  // behind: -X
}

TEST(FollowCamera, OrbitAndZoomAreClamped) {
  FollowCameraSettings s;
  FollowCamera camera(s, glm::vec3(0), 0.0f);
  camera.zoom(1.0f);
  EXPECT_NEAR(camera.distance(), s.distance * s.zoom_per_notch, 1e-5f);
  camera.zoom(100.0f);
  EXPECT_EQ(camera.distance(), s.min_distance);
  camera.zoom(-1000.0f);
  EXPECT_EQ(camera.distance(), s.max_distance);
  camera.orbit(0.0f, 1e6f);
  EXPECT_EQ(camera.pitch(), s.max_pitch);
  camera.orbit(100.0f, std::nanf(""));
  EXPECT_NEAR(camera.orbit_yaw(), -100.0f * s.radians_per_pixel, 1e-6f);
  EXPECT_EQ(camera.pitch(), s.max_pitch);
}

// A creature of another size is framed alike: the camera's lengths scale with it, its angles stay.
TEST(FollowCamera, SettingsScaleWithTheCreaturesSize) {
  const FollowCameraSettings s;
  const FollowCameraSettings half = scaled_for_size(s, 0.5f);
  EXPECT_FLOAT_EQ(half.distance, 0.5f * s.distance);
  EXPECT_FLOAT_EQ(half.min_distance, 0.5f * s.min_distance);
  EXPECT_FLOAT_EQ(half.max_distance, 0.5f * s.max_distance);
  EXPECT_FLOAT_EQ(half.look_height, 0.5f * s.look_height);
  EXPECT_FLOAT_EQ(half.pitch, s.pitch);
  const FollowCameraSettings big = scaled_for_size(s, 3.0f);
  EXPECT_FLOAT_EQ(big.distance, 3.0f * s.distance);
  // The eye keeps to the scaled distance from the scaled look point.
  const glm::vec3 body(0, 1, 0);
  const FollowCamera camera(big, body, 0.0f);
  const CameraView v = camera.view();
  EXPECT_NEAR(glm::length(v.eye - (body + glm::vec3(0, big.look_height, 0))), big.distance, 1e-4f);
  EXPECT_NEAR(camera.distance(), 3.0f * s.distance, 1e-5f);
  for (const float bad : {0.0f, -1.0f, std::nanf("")}) {
    EXPECT_FLOAT_EQ(scaled_for_size(s, bad).distance, s.distance);
  }
}

// On a wall (up (0, 0, -1), forward (0, 1, 0): climbing +Y on the wall z = 3) the camera settles
// behind the body along -forward and above it along its up:
//   eye = body + up * look_height - forward * distance cos(pitch) + up * distance sin(pitch),
// and the view's up becomes the body's up.
TEST(FollowCamera, OnAWallItSitsBehindAndAboveAlongTheBodysUp) {
  FollowCameraSettings s;
  const glm::vec3 body(0.0f, 1.0f, 2.74f), up(0, 0, -1), forward(0, 1, 0);
  FollowCamera camera(s, body, 0.0f);
  for (int i = 0; i < 2000; ++i) camera.update_on_surface(0.02f, body, forward, up);
  const CameraView v = camera.view();
  EXPECT_NEAR(v.eye.x, 0.0f, 1e-4f);
  EXPECT_NEAR(v.eye.y, 1.0f - s.distance * std::cos(s.pitch), 1e-4f);
  EXPECT_NEAR(v.eye.z, 2.74f - s.look_height - s.distance * std::sin(s.pitch), 1e-4f);
  EXPECT_NEAR(v.target.z, 2.74f - s.look_height, 1e-4f);
  EXPECT_NEAR(v.up.z, -1.0f, 1e-4f);
  // On a ground walk the view's up stays +Y exactly.
  const FollowCamera ground(s, body, 0.0f);
  EXPECT_EQ(ground.view().up, glm::vec3(0, 1, 0));
}

// A wall z = -1 (facing +z) between a spider at the origin facing +Z and its camera behind it
// (at z = -distance cos(pitch) = -2.88): the ray from the spider to the eye meets the wall at
// 1 / 2.88 of its length, and the eye comes in front of it by the margin (0.1 * distance) along
// that ray. With nothing in the way the view is unchanged.
TEST(FollowCamera, ClearViewKeepsTheEyeOnTheCreaturesSideOfAWall) {
  FollowCameraSettings s;
  const FollowCamera camera(s, glm::vec3(0.0f), 0.0f);
  physics::TriangleMesh mesh;
  mesh.positions = {{-5, -5, -1}, {5, -5, -1}, {5, 5, -1}, {-5, 5, -1}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  const physics::MeshCollider wall(mesh);
  const CameraView free = camera.view();
  const CameraView v = camera.clear_view(wall, glm::vec3(0.0f));
  const float length = glm::length(free.eye);
  const float behind = s.distance * std::cos(s.pitch);
  const float hit = length / behind;  // where the ray crosses z = -1
  const glm::vec3 expected = free.eye * ((hit - 0.1f * s.distance) / length);
  EXPECT_NEAR(v.eye.x, expected.x, 1e-5f);
  EXPECT_NEAR(v.eye.y, expected.y, 1e-5f);
  EXPECT_NEAR(v.eye.z, expected.z, 1e-5f);
  EXPECT_GT(v.eye.z, -1.0f);
  EXPECT_EQ(v.target, free.target);

  physics::TriangleMesh far_mesh = mesh;
  for (glm::vec3& p : far_mesh.positions) p.z = -10.0f;
  const CameraView unchanged = camera.clear_view(physics::MeshCollider(far_mesh), glm::vec3(0));
  EXPECT_EQ(unchanged.eye, free.eye);
}

}  // namespace
}  // namespace skitter::game
