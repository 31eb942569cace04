// prepare_ray's short path for directions along a coordinate axis gives exactly the bits of the
// general arithmetic (engine/physics/src/bvh_ray.hpp, internal to skitter::physics).

#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "bvh_ray.hpp"

namespace skitter::physics {
namespace {

bool same_bits(const detail::PreparedRay& a, const detail::PreparedRay& b) {
  const float fa[13] = {a.origin.x,
                        a.origin.y,
                        a.origin.z,
                        a.direction.x,
                        a.direction.y,
                        a.direction.z,
                        a.inverse_direction.x,
                        a.inverse_direction.y,
                        a.inverse_direction.z,
                        a.max_distance,
                        a.shear_x,
                        a.shear_y,
                        a.shear_z};
  const float fb[13] = {b.origin.x,
                        b.origin.y,
                        b.origin.z,
                        b.direction.x,
                        b.direction.y,
                        b.direction.z,
                        b.inverse_direction.x,
                        b.inverse_direction.y,
                        b.inverse_direction.z,
                        b.max_distance,
                        b.shear_x,
                        b.shear_y,
                        b.shear_z};
  return std::memcmp(fa, fb, sizeof(fa)) == 0 && a.kx == b.kx && a.ky == b.ky && a.kz == b.kz;
}

TEST(PreparedRay, AxisDirectionsTakeTheShortPathWithTheSameBits) {
  const float magnitudes[] = {1.0f, 0.5f, 3.0f, 1e-19f, 7e30f, std::numeric_limits<float>::max()};
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {1.0f, -1.0f}) {
      for (const float magnitude : magnitudes) {
        for (int zeros = 0; zeros < 4; ++zeros) {  // every sign of the two zero components
          glm::vec3 d(0.0f);
          d[(axis + 1) % 3] = (zeros & 1) ? -0.0f : 0.0f;
          d[(axis + 2) % 3] = (zeros & 2) ? -0.0f : 0.0f;
          d[axis] = sign * magnitude;
          const Ray ray{{0.25f, -3.0f, 8.0f}, d, 2.5f};
          detail::PreparedRay fast, general;
          ASSERT_TRUE(detail::prepare_ray(ray, &fast));
          ASSERT_TRUE(detail::prepare_ray_general(ray, &general));
          EXPECT_TRUE(same_bits(fast, general)) << "axis " << axis << " sign " << sign
                                                << " magnitude " << magnitude << " zeros " << zeros;
        }
      }
    }
  }
}

TEST(PreparedRay, TheShortPathRefusesWhatTheGeneralOneRefuses) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Ray bad[] = {
      {{0.0f, 0.0f, 0.0f}, {0.0f, 1e-21f, 0.0f}, 1.0f},  // too short
      {{0.0f, 0.0f, 0.0f}, {0.0f, -inf, 0.0f}, 1.0f},    // infinite
      {{0.0f, 0.0f, 0.0f}, {nan, 0.0f, 0.0f}, 1.0f},     // NaN
      {{inf, 0.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 1.0f},    // origin
      {{0.0f, 0.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, -1.0f},  // negative reach
      {{0.0f, 0.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, nan},    // NaN reach
      {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 1.0f},    // no direction
  };
  for (const Ray& ray : bad) {
    detail::PreparedRay r;
    EXPECT_FALSE(detail::prepare_ray(ray, &r));
    EXPECT_FALSE(detail::prepare_ray_general(ray, &r));
  }
}

}  // namespace
}  // namespace skitter::physics
