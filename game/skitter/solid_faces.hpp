#pragma once
// Axis-aligned solids as faces of a physics::TriangleMesh, for worlds that climbers walk: the
// climbing room of `skitter-sim walk --terrain climb` and the game's climbing yard. Faces that
// would lie inside another solid or on a floor are left out, so a ray that starts inside a solid
// first meets a back face (and finds no foothold there).

#include <vector>

#include <glm/vec3.hpp>

#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::game {

struct Rect2 {
  float x0, x1, z0, z1;
};

// A rectangle corner + u + v with its front face towards `normal`.
void add_rect(physics::TriangleMesh& mesh, const glm::vec3& corner, const glm::vec3& u,
              const glm::vec3& v, const glm::vec3& normal);

// An axis-aligned box's faces; `skip_bottom` leaves out the face that stands on a floor,
// `skip_top` the one under a slab that rests on it.
void add_box_faces(physics::TriangleMesh& mesh, const glm::vec3& lo, const glm::vec3& hi,
                   bool skip_bottom, bool skip_top = false);

// The floor at height y over `area` without the holes (where solids stand): a grid on every hole
// edge, keeping the cells outside them.
void add_floor(physics::TriangleMesh& mesh, const Rect2& area, float y,
               const std::vector<Rect2>& holes);
// The same facing down: a slab's underside without the parts over the solids it rests on.
void add_ceiling(physics::TriangleMesh& mesh, const Rect2& area, float y,
                 const std::vector<Rect2>& holes);

}  // namespace skitter::game
