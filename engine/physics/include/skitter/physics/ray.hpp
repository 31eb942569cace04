#pragma once
/// @file
/// Rays and ray-cast results shared by every query in skitter::physics.
///
/// Conventions (all queries follow them):
/// - The direction need not be unit length: queries normalise it, and distances are in world units
///   along the normalised direction. A zero, tiny (|d| <= 1e-20) or non-finite direction, a
///   non-finite origin, or a NaN or negative max_distance gives "no hit", never NaN.
/// - Hits count for distances in [0, max_distance], both ends included, so a ray starting on a
///   surface hits it at distance 0.
/// - A ray through an edge or a vertex of a triangle hits it (edges are inclusive): a ray between
/// two
///   triangles sharing an edge can never slip through. A ray lying in a triangle's plane misses it.
/// - RayHit::normal is the triangle's front-face normal: the unit vector along
///   cross(b - a, c - a), i.e. the side from which a, b, c appear counter-clockwise. It does not
///   flip towards the ray, so a back-face hit has dot(normal, direction) > 0.

#include <cstdint>
#include <limits>

#include <glm/vec3.hpp>

namespace skitter::physics {

/// A ray: origin, direction (any non-zero length; queries normalise it) and how far it reaches.
struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, -1.0f, 0.0f};
  float max_distance = std::numeric_limits<float>::infinity();
};

/// Where a ray cast hit: distance along the ray, point, normal and triangle.
struct RayHit {
  float distance = 0.0f;       ///< along the normalised direction, in [0, max_distance]
  glm::vec3 point{0.0f};       ///< origin + distance * normalised direction
  glm::vec3 normal{0.0f};      ///< unit front-face (counter-clockwise) normal of the triangle
  std::uint32_t triangle = 0;  ///< index of the triangle in the source TriangleMesh
};

/// Which triangles a ray cast may hit.
struct RayCastOptions {
  /// When false, triangles seen from behind (dot(front normal, direction) > 0) are ignored.
  bool hit_back_faces = true;
};

}  // namespace skitter::physics
