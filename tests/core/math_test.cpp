#include "skitter/core/math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace skitter::core {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

void ExpectQuatNear(const glm::quat& a, const glm::quat& b, float tol) {
  // q and -q are the same rotation.
  const float d = std::abs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
  EXPECT_NEAR(d, 1.0f, tol) << "a=(" << a.w << "," << a.x << "," << a.y << "," << a.z << ") b=("
                            << b.w << "," << b.x << "," << b.y << "," << b.z << ")";
}

TEST(Math, FiniteChecks) {
  EXPECT_TRUE(is_finite(glm::vec3(1, 2, 3)));
  EXPECT_FALSE(is_finite(glm::vec3(1, kNan, 3)));
  EXPECT_FALSE(is_finite(glm::vec2(std::numeric_limits<float>::infinity(), 0)));
  EXPECT_FALSE(is_finite(glm::quat(kNan, 0, 0, 0)));
}

TEST(Math, NormalizeOrFallsBack) {
  EXPECT_EQ(normalize_or(glm::vec3(0, 3, 4), glm::vec3(1, 0, 0)), glm::vec3(0, 0.6f, 0.8f));
  EXPECT_EQ(normalize_or(glm::vec3(0), glm::vec3(1, 0, 0)), glm::vec3(1, 0, 0));
  EXPECT_EQ(normalize_or(glm::vec3(kNan, 0, 0), glm::vec3(0, 1, 0)), glm::vec3(0, 1, 0));
  const glm::quat q = normalize_or_identity(glm::quat(0, 0, 0, 0));
  EXPECT_EQ(q.w, 1.0f);
}

TEST(Math, RotationVectorOfQuarterTurnAboutY) {
  // 90 degrees about +Y: q = (cos 45, 0, sin 45, 0).
  const float h = std::sqrt(0.5f);
  const glm::vec3 v = rotation_vector_from_quat(glm::quat(h, 0, h, 0));
  EXPECT_NEAR(v.x, 0.0f, 1e-6f);
  EXPECT_NEAR(v.y, kPi / 2, 1e-6f);
  EXPECT_NEAR(v.z, 0.0f, 1e-6f);
  ExpectQuatNear(quat_from_rotation_vector(glm::vec3(0, kPi / 2, 0)), glm::quat(h, 0, h, 0), 1e-6f);
}

TEST(Math, RotationVectorTakesShortestPath) {
  // -q is the same rotation; the log must not report 2*pi - angle.
  const float h = std::sqrt(0.5f);
  const glm::vec3 v = rotation_vector_from_quat(glm::quat(-h, 0, -h, 0));
  EXPECT_NEAR(glm::length(v), kPi / 2, 1e-6f);
  // 270 degrees about +Y is 90 degrees about -Y.
  const glm::quat q270(std::cos(0.75f * kPi), 0, std::sin(0.75f * kPi), 0);
  const glm::vec3 w = rotation_vector_from_quat(q270);
  EXPECT_NEAR(w.y, -kPi / 2, 1e-5f);
}

TEST(Math, ExpLogRoundTripIncludingTinyAngles) {
  for (const glm::vec3 v : {glm::vec3(1e-9f, 0, 0), glm::vec3(0.3f, -0.2f, 0.1f),
                            glm::vec3(0, 0, 3.0f), glm::vec3(1e-5f, 2e-5f, -1e-5f)}) {
    const glm::vec3 back = rotation_vector_from_quat(quat_from_rotation_vector(v));
    EXPECT_NEAR(back.x, v.x, 1e-6f + 1e-5f * std::abs(v.x));
    EXPECT_NEAR(back.y, v.y, 1e-6f + 1e-5f * std::abs(v.y));
    EXPECT_NEAR(back.z, v.z, 1e-6f + 1e-5f * std::abs(v.z));
  }
}

TEST(Math, RotationBetweenMapsFromOntoTo) {
  const glm::vec3 from(1, 0, 0), to(0, 0, 1);
  const glm::quat q = rotation_between(from, to);
  const glm::vec3 r = q * from;
  EXPECT_NEAR(r.x, 0, 1e-6f);
  EXPECT_NEAR(r.z, 1, 1e-6f);
  // Opposite vectors: any half turn about a perpendicular axis.
  const glm::vec3 flipped =
      rotation_between(glm::vec3(0, 1, 0), glm::vec3(0, -1, 0)) * glm::vec3(0, 1, 0);
  EXPECT_NEAR(flipped.y, -1.0f, 1e-6f);
}

}  // namespace
}  // namespace skitter::core
