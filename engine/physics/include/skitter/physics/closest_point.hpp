#pragma once
/// @file
/// Closest-point queries: the nearest point of a triangle, and what Bvh::closest_point and
/// MeshCollider::closest_point return for the nearest point of a whole mesh.
///
/// Conventions (like the ray casts', ray.hpp):
/// - A non-finite query point, or a NaN or negative max_distance, gives "nothing found", never NaN.
///   max_distance = infinity is allowed.
/// - Points count at distances in [0, max_distance], both ends included.
/// - ClosestPoint::normal is the triangle's front-face normal (along cross(b - a, c - a)), not
///   flipped towards the query point: a point behind a face has dot(normal, p - point) < 0.
/// - Degenerate (zero-area) triangles of a mesh are not part of its surface, as for rays.

#include <cstdint>

#include <glm/vec3.hpp>

namespace skitter::physics {

/// The nearest point of a mesh's surface to a query point.
struct ClosestPoint {
  glm::vec3 point{0.0f};       ///< on the surface
  glm::vec3 normal{0.0f};      ///< unit front-face (counter-clockwise) normal of the triangle
  float distance = 0.0f;       ///< |query - point|, in [0, max_distance]
  std::uint32_t triangle = 0;  ///< index of the triangle in the source TriangleMesh
};

/// The nearest point to p of the closed triangle (a, b, c): a vertex, a point inside an edge or the
/// foot of the perpendicular on the face, whichever Voronoi region p lies in. Computed in double,
/// then rounded and kept inside the triangle's bounding box. A degenerate triangle (collinear or
/// coincident vertices) gives the nearest point of its three edges. Inputs must be finite.
glm::vec3 closest_point_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                    const glm::vec3& c);

}  // namespace skitter::physics
