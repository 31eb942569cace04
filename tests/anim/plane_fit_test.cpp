#include "skitter/anim/plane_fit.hpp"
#include "expect_math.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace {

using skitter::anim::fit_plane_least_squares;
using skitter::anim::height_above_plane_along_normal;
using skitter::anim::height_above_plane_along_y;
using skitter::anim::PlaneFit;

// Points on y = 0.5 x - 0.25 z + 2. Its normal is (-0.5, 1, 0.25) / |.| with
// |.| = sqrt(0.25 + 1 + 0.0625) = sqrt(1.3125).
TEST(PlaneFit, RecoversExactTiltedPlane) {
  const auto y = [](float x, float z) { return 0.5f * x - 0.25f * z + 2.0f; };
  for (int count : {3, 4, 6, 8}) {
    std::vector<glm::vec3> feet;
    for (int i = 0; i < count; ++i) {
      const float angle = 6.2831853f * static_cast<float>(i) / static_cast<float>(count);
      const float x = 0.5f * std::cos(angle) + 1.0f, z = 0.4f * std::sin(angle) - 3.0f;
      feet.push_back({x, y(x, z), z});
    }
    const PlaneFit fit = fit_plane_least_squares(feet);
    ASSERT_TRUE(fit.valid) << count;
    EXPECT_NEAR(fit.slope_x, 0.5, 1e-6);
    EXPECT_NEAR(fit.slope_z, -0.25, 1e-6);
    EXPECT_NEAR(fit.height_at_origin, 2.0, 1e-5);
    const float s = std::sqrt(1.3125f);
    EXPECT_VEC3_NEAR(fit.normal, glm::vec3(-0.5f / s, 1.0f / s, 0.25f / s), 1e-6f);
    EXPECT_NEAR(fit.height_at(4.0, 2.0), 3.5, 1e-5);
    for (const glm::vec3& p : feet) {
      EXPECT_NEAR(height_above_plane_along_y(fit, p), 0.0f, 1e-5f);
      EXPECT_NEAR(height_above_plane_along_normal(fit, p), 0.0f, 1e-5f);
    }
  }
}

// Four feet on a unit square, one of them raised:
//   (x, z):  (1, 1) y=1   (1, -1) y=0   (-1, 1) y=0   (-1, -1) y=0
// Centred already (mean x = mean z = 0); sxx = szz = 4, sxz = 0; sxy = 1, szy = 1; so a = b = 1/4
// and c = mean y = 1/4. The residuals are +-1/4: not coplanar, a genuine least-squares answer.
TEST(PlaneFit, LeastSquaresOnSquareHandWorked) {
  const std::array<glm::vec3, 4> feet = {glm::vec3(1, 1, 1), glm::vec3(1, 0, -1),
                                         glm::vec3(-1, 0, 1), glm::vec3(-1, 0, -1)};
  const PlaneFit fit = fit_plane_least_squares(feet);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.slope_x, 0.25, 1e-9);
  EXPECT_NEAR(fit.slope_z, 0.25, 1e-9);
  EXPECT_NEAR(fit.height_at_origin, 0.25, 1e-9);
  EXPECT_VEC3_NEAR(fit.point, glm::vec3(0.0f, 0.25f, 0.0f), 1e-7f);
  EXPECT_NEAR(height_above_plane_along_y(fit, feet[0]), 0.25f, 1e-6f);
  EXPECT_NEAR(height_above_plane_along_y(fit, feet[1]), -0.25f, 1e-6f);
}

// Four points with coupled x and z. The raw 3x3 normal equations for y = a x + b z + c,
//   [sum x^2  sum xz  sum x] [a]   [sum xy]
//   [sum xz   sum z^2 sum z] [b] = [sum zy]
//   [sum x    sum z   n    ] [c]   [sum y ]
// with (x, z, y) = (0,0,1), (2,0,3), (0,1,0), (1,1,4):
//   [5 1 3] [a]   [10]
//   [1 2 2] [b] = [ 4]
//   [3 2 4] [c]   [ 8]
// Eliminating: a = 4 - 2b - 2c; 9b + 7c = 10; 2b + c = 2  ->  b = 0.8, c = 0.4, a = 1.6.
TEST(PlaneFit, LeastSquaresMatchesNormalEquationsHandWorked) {
  const std::array<glm::vec3, 4> feet = {glm::vec3(0, 1, 0), glm::vec3(2, 3, 0), glm::vec3(0, 0, 1),
                                         glm::vec3(1, 4, 1)};
  const PlaneFit fit = fit_plane_least_squares(feet);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.slope_x, 1.6, 1e-9);
  EXPECT_NEAR(fit.slope_z, 0.8, 1e-9);
  EXPECT_NEAR(fit.height_at_origin, 0.4, 1e-9);
  const float s = std::sqrt(1.6f * 1.6f + 1.0f + 0.8f * 0.8f);
  EXPECT_VEC3_NEAR(fit.normal, glm::vec3(-1.6f / s, 1.0f / s, -0.8f / s), 1e-6f);
  EXPECT_GT(fit.normal.y, 0.0f);
  // Residual at (0, 0): 1 - 0.4 = 0.6 along Y, 0.6 * n.y along the normal.
  EXPECT_NEAR(height_above_plane_along_y(fit, feet[0]), 0.6f, 1e-6f);
  EXPECT_NEAR(height_above_plane_along_normal(fit, feet[0]), 0.6f / s, 1e-6f);
}

// On the flat plane y = 1 a point 0.5 above is 0.5 above by both measures; on a 45-degree slope
// (y = x) the point (0, 1, 0) is 1 above along Y and 1/sqrt(2) along the normal.
TEST(PlaneFit, HeightHelpersHandWorked) {
  const std::array<glm::vec3, 3> flat = {glm::vec3(0, 1, 0), glm::vec3(1, 1, 0),
                                         glm::vec3(0, 1, 1)};
  const PlaneFit level = fit_plane_least_squares(flat);
  ASSERT_TRUE(level.valid);
  EXPECT_VEC3_NEAR(level.normal, glm::vec3(0, 1, 0), 1e-7f);
  EXPECT_NEAR(height_above_plane_along_normal(level, {5, 1.5f, -7}), 0.5f, 1e-6f);
  EXPECT_NEAR(height_above_plane_along_y(level, {5, 0.5f, -7}), -0.5f, 1e-6f);

  const std::array<glm::vec3, 3> slope = {glm::vec3(0, 0, 0), glm::vec3(1, 1, 0),
                                          glm::vec3(0, 0, 1)};
  const PlaneFit ramp = fit_plane_least_squares(slope);
  ASSERT_TRUE(ramp.valid);
  EXPECT_NEAR(height_above_plane_along_y(ramp, {0, 1, 0}), 1.0f, 1e-6f);
  EXPECT_NEAR(height_above_plane_along_normal(ramp, {0, 1, 0}), std::sqrt(0.5f), 1e-6f);
}

TEST(PlaneFit, DegenerateInputsAreInvalid) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto expect_invalid = [](std::span<const glm::vec3> points, const char* what) {
    SCOPED_TRACE(what);
    const PlaneFit fit = fit_plane_least_squares(points);
    EXPECT_FALSE(fit.valid);
    EXPECT_EQ(fit.normal, glm::vec3(0, 1, 0));
    EXPECT_EQ(fit.slope_x, 0.0);
    EXPECT_EQ(fit.slope_z, 0.0);
  };
  expect_invalid({}, "no points");
  const std::array<glm::vec3, 2> two = {glm::vec3(0, 0, 0), glm::vec3(1, 0, 1)};
  expect_invalid(two, "two points");
  const std::array<glm::vec3, 4> collinear = {glm::vec3(0, 0, 0), glm::vec3(1, 5, 1),
                                              glm::vec3(2, -1, 2), glm::vec3(3, 2, 3)};
  expect_invalid(collinear, "collinear in XZ");
  // Stacked vertically: same XZ, so no tilt is defined.
  const std::array<glm::vec3, 3> stacked = {glm::vec3(1, 0, 1), glm::vec3(1, 1, 1),
                                            glm::vec3(1, 2, 1)};
  expect_invalid(stacked, "same XZ");
  const std::array<glm::vec3, 3> with_nan = {glm::vec3(0, 0, 0), glm::vec3(1, nan, 0),
                                             glm::vec3(0, 0, 1)};
  expect_invalid(with_nan, "NaN");
  const std::array<glm::vec3, 3> with_inf = {
      glm::vec3(0, 0, 0), glm::vec3(std::numeric_limits<float>::infinity(), 0, 0),
      glm::vec3(0, 0, 1)};
  expect_invalid(with_inf, "infinity");

  // The point of an invalid fit is the centroid when the points are finite.
  const PlaneFit fit = fit_plane_least_squares(collinear);
  EXPECT_VEC3_NEAR(fit.point, glm::vec3(1.5f, 1.5f, 1.5f), 1e-6f);
}

// Noise on a known plane: the fit stays close, and many random point sets never give NaN.
TEST(PlaneFit, NoisyFeetStayCloseToTheTruePlane) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const float a = 0.5f * unit(rng), b = 0.5f * unit(rng), c = unit(rng);
    std::vector<glm::vec3> feet;
    for (int i = 0; i < 8; ++i) {
      const float x = unit(rng), z = unit(rng);
      feet.push_back({x, a * x + b * z + c + 1e-3f * unit(rng), z});
    }
    const PlaneFit fit = fit_plane_least_squares(feet);
    if (!fit.valid) continue;
    EXPECT_NEAR(fit.slope_x, a, 0.02);
    EXPECT_NEAR(fit.slope_z, b, 0.02);
    EXPECT_NEAR(glm::length(fit.normal), 1.0f, 1e-6f);
    EXPECT_GT(fit.normal.y, 0.0f);
  }
}

// Total least squares: feet on a wall x = 2 give the normal -x (towards the body at x = 1.7),
// feet on a ceiling y = 3 the normal -y, and a tilted plane its unit normal; collinear or too few
// points are invalid and keep `toward`.
TEST(SurfacePlane, FitsWallsCeilingsAndTiltedPlanes) {
  const std::vector<glm::vec3> wall{{2, 0, 0}, {2, 1, 0}, {2, 0, 1}, {2, 1.5f, 0.7f}};
  const skitter::anim::SurfacePlane w = skitter::anim::fit_surface_plane(wall, glm::vec3(-1, 0, 0));
  ASSERT_TRUE(w.valid);
  EXPECT_NEAR(w.normal.x, -1.0f, 1e-6f);
  EXPECT_NEAR(w.point.x, 2.0f, 1e-6f);
  const std::vector<glm::vec3> ceiling{{0, 3, 0}, {1, 3, 0}, {0, 3, 1}, {-1, 3, 2}};
  const skitter::anim::SurfacePlane c =
      skitter::anim::fit_surface_plane(ceiling, glm::vec3(0.1f, -1, 0));
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.normal.y, -1.0f, 1e-6f);
  // The plane x + y + z = 1 through (1,0,0), (0,1,0), (0,0,1), (1,1,-1): normal (1,1,1)/sqrt 3.
  const std::vector<glm::vec3> tilted{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, -1}};
  const skitter::anim::SurfacePlane t =
      skitter::anim::fit_surface_plane(tilted, glm::vec3(1, 1, 1));
  ASSERT_TRUE(t.valid);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.normal[k], 1.0f / std::sqrt(3.0f), 1e-5f);
  const std::vector<glm::vec3> line{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  EXPECT_FALSE(skitter::anim::fit_surface_plane(line, glm::vec3(0, 0, 1)).valid);
  EXPECT_FALSE(skitter::anim::fit_surface_plane(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}},
                                                glm::vec3(0, 1, 0))
                   .valid);
}

}  // namespace
