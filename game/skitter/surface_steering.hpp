#pragma once
// Steering a climbing creature (SpiderConfig::climbing) as a player would, relative to the body's
// surface frame: the wanted direction is a world direction, projected into the plane of the
// body's up, and turned towards with the same input a player gives (forward, turn). Shared by the
// game's autopilot and by the climbing room's courses of `skitter-sim walk --terrain climb`.

#include <glm/vec3.hpp>

#include "skitter/anim/spider_controller.hpp"

namespace skitter::game {

// Full forward input, turning towards `want` in the plane normal to `up` (positive turn is
// clockwise about up). `want` along up, or zero, keeps the heading.
anim::SpiderInput steer_on_surface(const glm::vec3& forward, const glm::vec3& up,
                                   const glm::vec3& want);

// One stage of a climb: where to head, and when the stage is done. All directions are world
// directions; the stage ends once every condition it has holds.
struct SurfaceStage {
  glm::vec3 heading{0.0f};  // the direction to walk
  // Added to heading: the horizontal direction round a vertical axis, cross(+Y, up) (a spiral
  // round a pillar, anticlockwise seen from above).
  float around = 0.0f;
  // Done when dot(body up, up_along) >= up_min (ignored when up_along is zero).
  glm::vec3 up_along{0.0f};
  float up_min = 0.0f;
  // Done when dot(body position, past_axis) >= past (ignored when past_axis is zero).
  glm::vec3 past_axis{0.0f};
  float past = 0.0f;
  // Kept to the plane dot(p, keep_normal) = keep_offset: the heading gains
  // -0.5 (dot(p, keep_normal) - keep_offset) keep_normal (ignored when keep_normal is zero).
  glm::vec3 keep_normal{0.0f};
  float keep_offset = 0.0f;

  bool done(const glm::vec3& position, const glm::vec3& up) const;
  // The wanted direction at this position and up (before the projection into the surface).
  glm::vec3 want(const glm::vec3& position, const glm::vec3& up) const;
};

}  // namespace skitter::game
