#pragma once
// Steers the spider through a course by producing the same input a player would (forward, turn,
// run), so the demo exercises exactly the player's path through the controller and dynamics.
//
// A ground course is 2D waypoints, steered from the controller's target. A climbing course (for a
// creature with SpiderConfig::climbing) mixes waypoints with surface stages (surface_steering.hpp),
// steered from the body: its position, forward and up.

#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/spider_controller.hpp"
#include "surface_steering.hpp"

namespace skitter::game {

struct WorldGeometry;

struct Waypoint {
  glm::vec2 position{0.0f};  // x, z
  bool run = false;          // hold Shift on the way to this waypoint (ground courses)
};

// A step of a course: a waypoint, or (climbers only) a surface stage.
struct CourseStep {
  bool on_surface = false;  // stage, not waypoint
  Waypoint waypoint{};
  SurfaceStage stage{};
};

class Autopilot {
 public:
  static constexpr float kReachedDistance = 0.6f;

  explicit Autopilot(std::vector<Waypoint> course);
  explicit Autopilot(std::vector<CourseStep> course);

  // Ground creatures: input for this step given the controller's target (position and yaw).
  // Turns towards the next waypoint, slowing down for sharp turns; stops (no input) after the
  // last one, and at a surface stage, which a ground creature cannot walk.
  anim::SpiderInput steer(const anim::SpiderController& controller);
  // Climbers: input for this step from the body's position, forward and up. A waypoint is
  // reached within kReachedDistance horizontally; a stage when it is done.
  anim::SpiderInput steer_climber(const glm::vec3& position, const glm::vec3& forward,
                                  const glm::vec3& up);
  bool finished() const { return next_ >= course_.size(); }
  std::size_t next_index() const { return next_; }
  std::span<const CourseStep> course() const { return course_; }

 private:
  std::vector<CourseStep> course_;
  std::size_t next_ = 0;
};

// The built-in demo course over the game world: up the ramp and back, across the hills, up the
// staircase and down again, past the boxes.
std::vector<Waypoint> demo_course();
// Where the demo starts (x, z) and the heading it starts with.
glm::vec2 demo_start();
float demo_start_yaw();

// The climbing demo course (a climbing creature's demo): from climbing_demo_start(), facing +X
// along z = kYardZ, over the wall and round its overhang (up the face, under the overhang to its
// edge, round the edge onto the slab, down the back), through the arch and up its south leg,
// across under the lintel and down the north leg, a spiral up the pillar and down, then the
// ground course from demo_start() on.
std::vector<CourseStep> climbing_demo_course(const WorldGeometry& world);
// Where it starts, on the yard's floor (a climber stands on the first surface under its start).
glm::vec3 climbing_demo_start(const WorldGeometry& world);

}  // namespace skitter::game
