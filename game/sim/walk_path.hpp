#pragma once
// The scripted courses of `skitter-sim walk`: a target moving at constant speed along a line, a
// square or a circle on the ground plane, with the heading of the path's tangent, and the distance
// from any point to the course (the path_error metric).

#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

namespace skitter::sim {

// kDemo is the game's demo course, driven by its autopilot rather than sampled (see walk_command).
enum class PathShape { kLine, kSquare, kCircle, kDemo };

// Throws cli::UsageError for anything but "line", "square", "circle" or "demo".
PathShape path_shape_from_name(std::string_view name);

struct PathSample {
  glm::vec2 position{0.0f};  // x, z
  float heading = 0.0f;      // yaw about +Y, 0 faces +Z, in (-pi, pi]
};

class WalkPath {
 public:
  // line: 24 m along +X from (x, z) = (-12, 0), after which the target stops; square: 6 m sides
  // centred on the origin, visiting (-3, -3), (3, -3), (3, 3), (-3, 3); circle: radius 4 m about
  // the origin from (4, 0) towards -z. Square and circle repeat; speed is in m/s. `scale`
  // multiplies every length of the course (walk --model scales it with the creature's size).
  WalkPath(PathShape shape, float speed, float scale = 1.0f);
  // A course through the given points (x, z), for kDemo: sample() gives the first point.
  WalkPath(std::vector<glm::vec2> polyline);

  PathSample sample(float seconds) const;
  // Distance in the XZ plane from p to the nearest point of the whole course.
  float distance_to(const glm::vec2& p) const;
  glm::vec2 start() const { return sample(0.0f).position; }
  // The length of one course: the line, or one lap of the square or the circle (0 for kDemo).
  float course_length() const;
  // The line's end point (the target stops there); for loops, the start.
  glm::vec2 end() const;
  // The largest |x| or |z| of any point of the course.
  float half_extent() const;

 private:
  PathSample sample_unit(float seconds) const;
  float distance_unit(const glm::vec2& p) const;

  PathShape shape_;
  float speed_ = 0.0f;
  float scale_ = 1.0f;
  std::vector<glm::vec2> polyline_;
};

}  // namespace skitter::sim
