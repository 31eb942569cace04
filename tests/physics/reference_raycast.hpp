#pragma once
// An independent expectation for ray casts: Moller-Trumbore in double precision over every triangle
// of a mesh, no acceleration structure. Shares no code with skitter::physics.

#include <cmath>
#include <cstdint>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::physics::testing {

struct ReferenceHit {
  double distance;
  std::uint32_t triangle;
};

// Distance along the unit direction, or nullopt. cull_back_faces ignores triangles whose
// counter-clockwise normal points along the ray.
inline std::optional<double> reference_ray_triangle(const glm::dvec3& origin,
                                                    const glm::dvec3& unit_dir, const glm::dvec3& a,
                                                    const glm::dvec3& b, const glm::dvec3& c,
                                                    bool cull_back_faces) {
  const glm::dvec3 e1 = b - a;
  const glm::dvec3 e2 = c - a;
  const glm::dvec3 p = glm::cross(unit_dir, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0) return std::nullopt;
  if (cull_back_faces && det < 0.0) return std::nullopt;  // det < 0: seen from behind
  const double inv = 1.0 / det;
  const glm::dvec3 s = origin - a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(unit_dir, q) * inv;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = glm::dot(e2, q) * inv;
  if (t < 0.0) return std::nullopt;
  return t;
}

inline std::optional<ReferenceHit> reference_closest_hit(const TriangleMesh& mesh,
                                                         const glm::vec3& origin,
                                                         const glm::vec3& direction,
                                                         double max_distance,
                                                         bool cull_back_faces = false) {
  const glm::dvec3 o(origin);
  const glm::dvec3 d = glm::normalize(glm::dvec3(direction));
  std::optional<ReferenceHit> best;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::dvec3 a(mesh.positions[mesh.indices[3 * t]]);
    const glm::dvec3 b(mesh.positions[mesh.indices[3 * t + 1]]);
    const glm::dvec3 c(mesh.positions[mesh.indices[3 * t + 2]]);
    const auto hit = reference_ray_triangle(o, d, a, b, c, cull_back_faces);
    if (hit && *hit <= max_distance && (!best || *hit < best->distance)) {
      best = ReferenceHit{*hit, t};
    }
  }
  return best;
}

// A small deterministic generator (SplitMix64), so the test inputs are the same everywhere.
class TestRandom {
 public:
  explicit TestRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi).
  float uniform(float lo, float hi) {
    return lo + (hi - lo) * static_cast<float>(static_cast<double>(next() >> 11) * 0x1.0p-53);
  }
  glm::vec3 in_box(const glm::vec3& lo, const glm::vec3& hi) {
    return glm::vec3(uniform(lo.x, hi.x), uniform(lo.y, hi.y), uniform(lo.z, hi.z));
  }
  glm::vec3 unit_vector() {
    for (;;) {
      const glm::vec3 v = in_box(glm::vec3(-1.0f), glm::vec3(1.0f));
      const float len = glm::length(v);
      if (len > 0.1f && len <= 1.0f) return v / len;
    }
  }

 private:
  std::uint64_t state_;
};

// Triangles of up to tri_size around centres uniform in [-extent, extent]^3, each with its own
// three vertices: a soup with no shared edges.
inline TriangleMesh random_soup(std::uint64_t seed, int triangle_count, float extent,
                                float tri_size) {
  TestRandom random(seed);
  TriangleMesh mesh;
  for (int t = 0; t < triangle_count; ++t) {
    const glm::vec3 center = random.in_box(glm::vec3(-extent), glm::vec3(extent));
    for (int v = 0; v < 3; ++v) {
      mesh.positions.push_back(center + random.in_box(glm::vec3(-tri_size), glm::vec3(tri_size)));
      mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size() - 1));
    }
  }
  return mesh;
}

}  // namespace skitter::physics::testing
