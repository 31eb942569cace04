#include "skitter/anim/plane_fit.hpp"

#include <algorithm>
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

namespace skitter::anim {

SurfacePlane fit_surface_plane(std::span<const glm::vec3> points, const glm::vec3& toward) {
  SurfacePlane out;
  out.normal = core::normalize_or(toward, glm::vec3(0, 1, 0));
  if (points.empty()) return out;
  double c[3] = {0, 0, 0};
  for (const glm::vec3& p : points) {
    if (!core::is_finite(p)) return out;
    for (int k = 0; k < 3; ++k) c[k] += p[k];
  }
  for (double& v : c) v /= static_cast<double>(points.size());
  out.point =
      glm::vec3(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
  if (points.size() < 3) return out;
  // Covariance, then cyclic Jacobi rotations: a fixed sweep count keeps it deterministic and 3x3
  // symmetric matrices converge to double precision in far fewer.
  double a[3][3] = {};
  for (const glm::vec3& p : points) {
    const double d[3] = {p.x - c[0], p.y - c[1], p.z - c[2]};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[i][j] += d[i] * d[j];
  }
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 12; ++sweep) {
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (std::abs(a[p][q]) < 1e-300) continue;
        const double theta = 0.5 * std::atan2(2.0 * a[p][q], a[q][q] - a[p][p]);
        const double cs = std::cos(theta), sn = std::sin(theta);
        for (int k = 0; k < 3; ++k) {  // A <- A J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = cs * akp - sn * akq;
          a[k][q] = sn * akp + cs * akq;
        }
        for (int k = 0; k < 3; ++k) {  // A <- J^T A
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = cs * apk - sn * aqk;
          a[q][k] = sn * apk + cs * aqk;
        }
        for (int k = 0; k < 3; ++k) {  // V <- V J
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = cs * vkp - sn * vkq;
          v[k][q] = sn * vkp + cs * vkq;
        }
      }
    }
  }
  int lo = 0;
  for (int k = 1; k < 3; ++k)
    if (a[k][k] < a[lo][lo]) lo = k;
  const int m1 = (lo + 1) % 3, m2 = (lo + 2) % 3;
  // Collinear points spread along one direction only: the two smaller eigenvalues are both ~0.
  const double spread = std::max(a[m1][m1], a[m2][m2]);
  const double second = std::min(a[m1][m1], a[m2][m2]);
  if (!(spread > 0.0) || second < 1e-6 * spread) return out;
  glm::vec3 n(static_cast<float>(v[0][lo]), static_cast<float>(v[1][lo]),
              static_cast<float>(v[2][lo]));
  n = core::normalize_or(n, out.normal);
  if (glm::dot(n, toward) < 0.0f) n = -n;
  out.normal = n;
  out.valid = true;
  return out;
}

}  // namespace skitter::anim
