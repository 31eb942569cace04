#pragma once
// The climbing room of `skitter-sim walk --terrain climb` and its two courses.
//
// Room (metres, y up, floor y = 0, spider starting at the origin facing +z):
//   arch     two 3 m walls, faces at z = +3 and z = -3 (0.4 m thick, x in [-3, 3]), under a
//            ceiling slab whose underside is at y = 3 (0.3 m thick, overhanging the walls to
//            z = +-4)
//   pillar   0.6 m square, 2.4 m high, centred at (x, z) = (7, 0)
//   box      1.2 x 0.8 x 1.2 m, centred at (x, z) = (-6.5, 0)
// The floor has holes under the solids, so no face lies inside one: a ray that starts inside a
// solid first meets a back face.
//
// Courses, steered through SpiderInput relative to the body's surface frame, as a player would:
//   climb   floor, up the wall at z = 3, across the ceiling, down the wall at z = -3, back on the
//           floor to z = 0;
//   pillar  from (7, -2.6) to the pillar, a spiral up it to 1.8 m, a spiral down, and 1.5 m away
//           from it on the floor.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/spider.hpp"
#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::sim {

inline constexpr float kClimbWallZ = 3.0f;
inline constexpr float kClimbCeilingY = 3.0f;
inline constexpr glm::vec2 kClimbPillarCentre{7.0f, 0.0f};
inline constexpr float kClimbPillarHalf = 0.3f;
inline constexpr float kClimbPillarHeight = 2.4f;

physics::TriangleMesh build_climb_room();

enum class ClimbCourseKind { kClimb, kPillar };

class ClimbCourse {
 public:
  explicit ClimbCourse(ClimbCourseKind kind);
  glm::vec3 start() const;
  float start_yaw() const { return 0.0f; }
  // The input for this step from the creature's state; advances the course's stage.
  anim::SpiderInput steer(const anim::Spider& spider);
  bool finished() const { return stage_ == kDone; }
  // How far the body strays from the course: climb, |x| off the course's plane x = 0; pillar,
  // the distance beyond 1 m from the pillar's surface in the horizontal plane.
  float path_error(const glm::vec3& body) const;

 private:
  enum Stage { kApproach, kUp, kAcross, kDown, kBack, kDone };
  ClimbCourseKind kind_;
  Stage stage_ = kApproach;
  float back_from_ = 0.0f;  // pillar: where the walk away from it began (distance to the axis)
};

}  // namespace skitter::sim
