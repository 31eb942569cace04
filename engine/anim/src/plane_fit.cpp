#include "skitter/anim/plane_fit.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "skitter/core/math.hpp"

namespace skitter::anim {

PlaneFit fit_plane_least_squares(std::span<const glm::vec3> points) {
  PlaneFit fit;
  for (const glm::vec3& p : points) {
    if (!core::is_finite(p)) return fit;
  }
  if (points.empty()) return fit;

  const double count = static_cast<double>(points.size());
  glm::dvec3 centroid(0.0);
  for (const glm::vec3& p : points) centroid += glm::dvec3(p);
  centroid /= count;
  fit.point = glm::vec3(centroid);
  if (points.size() < 3) return fit;

  // Centred sums: the offset c drops out and [sxx sxz; sxz szz] [a b]^T = [sxy szy]^T.
  double sxx = 0.0, sxz = 0.0, szz = 0.0, sxy = 0.0, szy = 0.0;
  for (const glm::vec3& p : points) {
    const glm::dvec3 d = glm::dvec3(p) - centroid;
    sxx += d.x * d.x;
    sxz += d.x * d.z;
    szz += d.z * d.z;
    sxy += d.x * d.y;
    szy += d.z * d.y;
  }
  const double det = sxx * szz - sxz * sxz;
  // Collinear (or coincident) in XZ: the determinant vanishes relative to the spread squared.
  const double spread = sxx + szz;
  if (!(spread > 0.0) || !(det > 1e-10 * spread * spread)) return fit;

  const double a = (sxy * szz - szy * sxz) / det;
  const double b = (szy * sxx - sxy * sxz) / det;
  const double c = centroid.y - a * centroid.x - b * centroid.z;
  const glm::dvec3 normal = glm::normalize(glm::dvec3(-a, 1.0, -b));
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c) ||
      !core::is_finite(glm::vec3(normal))) {
    return fit;
  }
  fit.valid = true;
  fit.normal = glm::vec3(normal);
  fit.slope_x = a;
  fit.slope_z = b;
  fit.height_at_origin = c;
  return fit;
}

float height_above_plane_along_normal(const PlaneFit& plane, const glm::vec3& p) {
  const glm::dvec3 n(plane.normal);
  return static_cast<float>(glm::dot(glm::dvec3(p) - glm::dvec3(plane.point), n));
}

float height_above_plane_along_y(const PlaneFit& plane, const glm::vec3& p) {
  return static_cast<float>(static_cast<double>(p.y) - plane.height_at(p.x, p.z));
}

}  // namespace skitter::anim
