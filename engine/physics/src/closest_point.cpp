// The nearest point of a triangle, by the Voronoi region of the query point.

#include "skitter/physics/closest_point.hpp"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace skitter::physics {

namespace {

using glm::dvec3;

// num / den clamped to [0, 1]; 0 when den is not positive (a zero-length edge).
double fraction(double num, double den) {
  return den > 0.0 ? std::clamp(num / den, 0.0, 1.0) : 0.0;
}

dvec3 nearest_on_segment(const dvec3& p, const dvec3& a, const dvec3& b) {
  const dvec3 ab = b - a;
  return a + fraction(glm::dot(p - a, ab), glm::dot(ab, ab)) * ab;
}

// A degenerate triangle is the union of its edges.
dvec3 nearest_on_edges(const dvec3& p, const dvec3& a, const dvec3& b, const dvec3& c) {
  const dvec3 candidates[3] = {nearest_on_segment(p, a, b), nearest_on_segment(p, b, c),
                               nearest_on_segment(p, c, a)};
  dvec3 best = candidates[0];
  double best_d2 = glm::dot(p - best, p - best);
  for (int i = 1; i < 3; ++i) {
    const double d2 = glm::dot(p - candidates[i], p - candidates[i]);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = candidates[i];
    }
  }
  return best;
}

dvec3 nearest_on_triangle(const dvec3& p, const dvec3& a, const dvec3& b, const dvec3& c) {
  const dvec3 ab = b - a;
  const dvec3 ac = c - a;
  const dvec3 n = glm::cross(ab, ac);
  if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0) return nearest_on_edges(p, a, b, c);

  // Each vertex region is bounded by the planes through that vertex perpendicular to its two
  // edges: p - v projected on both edges leading away from v is <= 0.
  const dvec3 ap = p - a;
  const double ab_ap = glm::dot(ab, ap);
  const double ac_ap = glm::dot(ac, ap);
  if (ab_ap <= 0.0 && ac_ap <= 0.0) return a;

  const dvec3 bp = p - b;
  const double ab_bp = glm::dot(ab, bp);
  const double ac_bp = glm::dot(ac, bp);
  if (ab_bp >= 0.0 && ac_bp <= ab_bp) return b;  // (c - b) . (p - b) = ac_bp - ab_bp <= 0

  const dvec3 cp = p - c;
  const double ab_cp = glm::dot(ab, cp);
  const double ac_cp = glm::dot(ac, cp);
  if (ac_cp >= 0.0 && ab_cp <= ac_cp) return c;  // (b - c) . (p - c) = ab_cp - ac_cp <= 0

  // The barycentric weights of p's projection on the plane, each times |n|^2 (by Lagrange's
  // identity): an edge region is where the opposite vertex's weight is <= 0 and p projects inside
  // the edge.
  const double weight_c = ab_ap * ac_bp - ab_bp * ac_ap;
  if (weight_c <= 0.0 && ab_ap >= 0.0 && ab_bp <= 0.0) {
    return a + fraction(ab_ap, ab_ap - ab_bp) * ab;
  }
  const double weight_b = ab_cp * ac_ap - ab_ap * ac_cp;
  if (weight_b <= 0.0 && ac_ap >= 0.0 && ac_cp <= 0.0) {
    return a + fraction(ac_ap, ac_ap - ac_cp) * ac;
  }
  const double weight_a = ab_bp * ac_cp - ab_cp * ac_bp;
  const double along_bc = ac_bp - ab_bp;  // (c - b) . (p - b)
  const double along_cb = ab_cp - ac_cp;  // (b - c) . (p - c)
  if (weight_a <= 0.0 && along_bc >= 0.0 && along_cb >= 0.0) {
    return b + fraction(along_bc, along_bc + along_cb) * (c - b);
  }

  // The face: the foot of the perpendicular, by projection onto the plane, which stays accurate on
  // slivers where dividing the weights by their (cancelling) sum would not.
  return p - (glm::dot(ap, n) / glm::dot(n, n)) * n;
}

}  // namespace

glm::vec3 closest_point_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                    const glm::vec3& c) {
  const glm::vec3 q(nearest_on_triangle(dvec3(p), dvec3(a), dvec3(b), dvec3(c)));
  // Rounding could leave q a hair outside the triangle's box; Bvh::closest_point relies on the box
  // distance never exceeding the triangle's.
  return glm::clamp(q, glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c)));
}

}  // namespace skitter::physics
