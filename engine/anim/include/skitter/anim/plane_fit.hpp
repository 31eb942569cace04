#pragma once
/// @file
/// Least-squares ground plane through the planted feet, for the body's tilt and height.
///
/// The plane is fitted in heightfield form, y = slope_x * x + slope_z * z + height_at_origin,
/// minimising the vertical residuals: that is what terrain under a walker looks like (it can never
/// be vertical) and the normal equations are a small 2x2 system once the points are centred. The
/// sums run in double. Works for any number of feet >= 3.

#include <span>

#include <glm/vec3.hpp>

namespace skitter::anim {

/// A least-squares ground plane y = slope_x * x + slope_z * z + height_at_origin.
struct PlaneFit {
  /// False for fewer than 3 points, a non-finite point, or points (nearly) collinear in XZ; the
  /// caller then falls back (e.g. keeps the last tilt). An invalid fit has normal (0, 1, 0), its
  /// point the centroid when every point is finite (else the origin), and zero slopes.
  bool valid = false;
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  ///< unit, normal.y > 0
  glm::vec3 point{0.0f};               ///< the centroid of the points, which the fit passes through
  double slope_x = 0.0;                ///< dy/dx
  double slope_z = 0.0;                ///< dy/dz
  double height_at_origin = 0.0;       ///< y at x = z = 0

  /// Height of the plane straight above or below (x, z).
  double height_at(double x, double z) const {
    return slope_x * x + slope_z * z + height_at_origin;
  }
};

PlaneFit fit_plane_least_squares(std::span<const glm::vec3> points);

/// Signed distance of p above the plane along its normal (negative below).
float height_above_plane_along_normal(const PlaneFit& plane, const glm::vec3& p);
/// Signed height of p above the plane measured straight up along Y (negative below).
float height_above_plane_along_y(const PlaneFit& plane, const glm::vec3& p);

}  // namespace skitter::anim

namespace skitter::anim {

/// A plane through points in any orientation, for creatures that walk on walls and ceilings: total
/// least squares, so its normal is the direction in which the points spread least (it may be
/// horizontal or point down, which the heightfield form above cannot).
struct SurfacePlane {
  /// False for fewer than 3 points, a non-finite point or (nearly) collinear points; the normal is
  /// then `toward` and the point the centroid (the origin when a point is not finite).
  bool valid = false;
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  ///< unit, on the side of `toward`
  glm::vec3 point{0.0f};               ///< the centroid
};

/// The total least squares plane; its normal is the one of the two that has dot(normal, toward)
/// >= 0 (toward need not be unit).
SurfacePlane fit_surface_plane(std::span<const glm::vec3> points, const glm::vec3& toward);

}  // namespace skitter::anim
