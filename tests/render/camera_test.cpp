// Camera: world points land where Vulkan's clip space (y down, depth 0..1) puts them.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "skitter/render/camera.hpp"

namespace skitter::render {
namespace {

glm::vec3 to_ndc(const Camera& c, glm::vec3 p) {
  const glm::vec4 clip = c.projection * c.view * glm::vec4(p, 1.0f);
  return glm::vec3(clip) / clip.w;
}

TEST(Camera, PerspectiveMapsNearFarAndUp) {
  // Eye at the origin looking down -Z, 90 degree vertical fov, near 1, far 10.
  const Camera c =
      Camera::perspective({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 3.14159265f / 2, 1.0f, 1.0f, 10.0f);
  EXPECT_NEAR(to_ndc(c, {0, 0, -1}).z, 0.0f, 1e-6f);
  EXPECT_NEAR(to_ndc(c, {0, 0, -10}).z, 1.0f, 1e-5f);
  // A point above the axis at 45 degrees is at the top edge: NDC y = -1 (Vulkan y points down).
  EXPECT_NEAR(to_ndc(c, {0, 2, -2}).y, -1.0f, 1e-5f);
  EXPECT_NEAR(to_ndc(c, {2, 0, -2}).x, 1.0f, 1e-5f);
  EXPECT_EQ(c.position, glm::vec3(0.0f));
}

TEST(Camera, OrthographicMapsTheBox) {
  const Camera c = Camera::orthographic({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 2.0f, 1.0f, 1.0f, 9.0f);
  // Looking down with screen-up = -Z: world -Z is the top (NDC y = -1), +X the right.
  EXPECT_NEAR(to_ndc(c, {0, 0, -1}).y, -1.0f, 1e-6f);
  EXPECT_NEAR(to_ndc(c, {2, 0, 0}).x, 1.0f, 1e-6f);
  EXPECT_NEAR(to_ndc(c, {0, 4, 0}).z, 0.0f, 1e-6f);
  EXPECT_NEAR(to_ndc(c, {0, -4, 0}).z, 1.0f, 1e-6f);
}

TEST(Camera, RejectsInvalidInput) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec3 eye{0, 0, 5}, at{0, 0, 0}, up{0, 1, 0};
  EXPECT_THROW(Camera::perspective(eye, eye, up, 1, 1, 0.1f, 10), render::Error);
  EXPECT_THROW(Camera::perspective(eye, at, {0, 0, 1}, 1, 1, 0.1f, 10), render::Error);
  EXPECT_THROW(Camera::perspective(eye, at, {0, 0, 0}, 1, 1, 0.1f, 10), render::Error);
  EXPECT_THROW(Camera::perspective({nan, 0, 0}, at, up, 1, 1, 0.1f, 10), render::Error);
  EXPECT_THROW(Camera::perspective(eye, at, up, 0, 1, 0.1f, 10), render::Error);
  EXPECT_THROW(Camera::perspective(eye, at, up, 3.2f, 1, 0.1f, 10), render::Error);
  EXPECT_THROW(Camera::perspective(eye, at, up, 1, 0, 0.1f, 10), render::Error);
  EXPECT_THROW(Camera::perspective(eye, at, up, 1, 1, 0.0f, 10), render::Error);
  EXPECT_THROW(Camera::perspective(eye, at, up, 1, 1, 5.0f, 1), render::Error);
  EXPECT_THROW(Camera::orthographic(eye, at, up, 0, 1, 0.1f, 10), render::Error);
  EXPECT_THROW(Camera::orthographic(eye, at, up, 1, nan, 0.1f, 10), render::Error);
}

}  // namespace
}  // namespace skitter::render
