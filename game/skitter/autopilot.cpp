#include "autopilot.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "world_geometry.hpp"

namespace skitter::game {

namespace {
constexpr float kPi = 3.14159265358979323846f;

float wrap_angle(float a) {
  a = std::fmod(a + kPi, 2.0f * kPi);
  if (a < 0.0f) a += 2.0f * kPi;
  return a - kPi;
}

std::vector<CourseStep> as_steps(const std::vector<Waypoint>& waypoints) {
  std::vector<CourseStep> steps;
  for (const Waypoint& w : waypoints) steps.push_back(CourseStep{false, w, {}});
  return steps;
}
}  // namespace

Autopilot::Autopilot(std::vector<Waypoint> course) : course_(as_steps(course)) {}
Autopilot::Autopilot(std::vector<CourseStep> course) : course_(std::move(course)) {}

anim::SpiderInput Autopilot::steer(const anim::SpiderController& controller) {
  const glm::vec3 t = controller.target_position();
  const glm::vec2 here(t.x, t.z);
  while (next_ < course_.size() && !course_[next_].on_surface &&
         glm::length(course_[next_].waypoint.position - here) < kReachedDistance)
    ++next_;
  if (finished() || course_[next_].on_surface) return {};
  const Waypoint& w = course_[next_].waypoint;
  const glm::vec2 to = w.position - here;
  const float wanted = std::atan2(to.x, to.y);  // yaw that faces the waypoint
  const float error = wrap_angle(wanted - controller.target_yaw());
  // Positive error: the waypoint is to the left (yaw grows leftwards), which is turn < 0 (Q).
  const float turn = std::clamp(-error * 2.5f, -1.0f, 1.0f);
  const float forward = std::clamp(1.0f - std::abs(error) / (0.5f * kPi), 0.15f, 1.0f);
  return anim::SpiderInput{forward, 0.0f, turn, w.run && std::abs(error) < 0.3f};
}

anim::SpiderInput Autopilot::steer_climber(const glm::vec3& position, const glm::vec3& forward,
                                           const glm::vec3& up) {
  auto done = [&](const CourseStep& s) {
    if (s.on_surface) return s.stage.done(position, up);
    return glm::length(s.waypoint.position - glm::vec2(position.x, position.z)) < kReachedDistance;
  };
  while (next_ < course_.size() && done(course_[next_])) ++next_;
  if (finished()) return {};
  const CourseStep& s = course_[next_];
  const glm::vec3 want = s.on_surface ? s.stage.want(position, up)
                                      : glm::vec3(s.waypoint.position.x - position.x, 0.0f,
                                                  s.waypoint.position.y - position.z);
  return steer_on_surface(forward, up, want);
}

glm::vec2 demo_start() {
  return glm::vec2(-9.0f, -14.0f);
}
float demo_start_yaw() {
  return 0.5f * kPi;
}  // facing +X, up the ramp

std::vector<Waypoint> demo_course() {
  // Ramp: along +X from x = -4 to 6 at z = -14, 5 m wide; staircase: risers every 1.5 m along +Z
  // from z = 6; boxes near (-6, -6) and (4, -4) (see world.cpp).
  return {
      {{3.0f, -14.0f}, false},                           // up the ramp
      {{3.0f, -12.8f}, false},                           // turn on the ramp
      {{-6.0f, -12.8f}, false},                          // back down
      {{-6.0f, -2.0f}, true},                            // across the hills, over the low box
      {{0.0f, 3.0f}, false},    {{0.0f, 15.0f}, false},  // up the staircase
      {{5.0f, 15.0f}, false},                            // along the top
      {{5.0f, 2.0f}, false},                             // down the staircase
      {{4.0f, -7.0f}, true},                             // past the boxes
  };
}

glm::vec3 climbing_demo_start(const WorldGeometry& world) {
  return glm::vec3(kWallFaceX - kOverhangDepth - 1.3f, world.yard.floor, kYardZ);
}

std::vector<CourseStep> climbing_demo_course(const WorldGeometry& world) {
  const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  // A stage heading `heading` until body up is within about 30 degrees (cos 0.87) of `up`, or
  // (wall to ceiling, where the up turns the farthest) 45 degrees (cos 0.7).
  auto until_up = [](const glm::vec3& heading, const glm::vec3& up, float up_min) {
    SurfaceStage s;
    s.heading = heading;
    s.up_along = up;
    s.up_min = up_min;
    return s;
  };
  auto until_past = [](const glm::vec3& heading, const glm::vec3& axis, float past) {
    SurfaceStage s;
    s.heading = heading;
    s.past_axis = axis;
    s.past = past;
    return s;
  };
  auto keep = [](SurfaceStage s, const glm::vec3& normal, float offset) {
    s.keep_normal = normal;
    s.keep_offset = offset;
    return CourseStep{true, {}, s};
  };
  std::vector<CourseStep> course;
  // The wall, on the line z = kYardZ: floor to face (concave), face to the overhang's underside
  // (concave), round its edge (convex) onto the slab's end and over onto its top (convex), over
  // the back edge (convex) and down to the floor (concave).
  for (const SurfaceStage& s :
       {until_up(x, -x, 0.87f), until_up(y, -y, 0.7f), until_up(-x, -x, 0.87f),
        until_up(y, y, 0.9f), until_up(x, x, 0.87f), until_up(-y, y, 0.9f)}) {
    course.push_back(keep(s, z, kYardZ));
  }
  // The arch: into it, then (on the plane x = kArchX) the climbing room's course turned a quarter:
  // the south leg's inner face, the lintel's underside, the north leg, the floor, back to the line.
  course.push_back(keep(until_past(x, x, kArchX), z, kYardZ));
  for (const SurfaceStage& s :
       {until_up(-z, z, 0.87f), until_up(y, -y, 0.7f), until_up(z, -z, 0.87f),
        until_up(-y, y, 0.9f), until_past(-z, -z, -kYardZ)}) {
    course.push_back(keep(s, x, kArchX));
  }
  // The pillar: onto its west face, a spiral up to 1.8 m above its base and down to the floor.
  course.push_back(keep(until_up(x, -x, 0.87f), z, kYardZ));
  const float b = world.yard.floor;
  SurfaceStage up_spiral = until_past(0.7071f * y, y, b + 1.8f);
  up_spiral.around = 0.7071f;
  SurfaceStage down_spiral = until_past(-0.7071f * y, -y, -(b + 0.5f));
  down_spiral.up_along = y;
  down_spiral.up_min = 0.9f;
  down_spiral.around = 0.7071f;
  course.push_back(CourseStep{true, {}, up_spiral});
  course.push_back(CourseStep{true, {}, down_spiral});
  // Then the ground course.
  course.push_back(CourseStep{false, Waypoint{demo_start(), false}, {}});
  for (const Waypoint& w : demo_course()) course.push_back(CourseStep{false, w, {}});
  return course;
}

}  // namespace skitter::game
