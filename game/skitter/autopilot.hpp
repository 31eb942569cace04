#pragma once
// Steers the spider through waypoints by producing the same input a player would (forward, turn,
// run), so the demo exercises exactly the player's path through the controller and dynamics.

#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "skitter/anim/spider_controller.hpp"

namespace skitter::game {

struct Waypoint {
  glm::vec2 position{0.0f};  // x, z
  bool run = false;          // hold Shift on the way to this waypoint
};

class Autopilot {
 public:
  static constexpr float kReachedDistance = 0.6f;

  explicit Autopilot(std::vector<Waypoint> course);

  // Input for this step given the controller's target (position and yaw). Turns towards the next
  // waypoint, slowing down for sharp turns; stops (no input) after the last one.
  anim::SpiderInput steer(const anim::SpiderController& controller);
  bool finished() const { return next_ >= course_.size(); }
  std::size_t next_index() const { return next_; }
  std::span<const Waypoint> course() const { return course_; }

 private:
  std::vector<Waypoint> course_;
  std::size_t next_ = 0;
};

// The built-in demo course over the game world: up the ramp and back, across the hills, up the
// staircase and down again, past the boxes.
std::vector<Waypoint> demo_course();
// Where the demo starts (x, z) and the heading it starts with.
glm::vec2 demo_start();
float demo_start_yaw();

}  // namespace skitter::game
