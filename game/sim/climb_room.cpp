#include "climb_room.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "skitter/core/math.hpp"
#include "solid_faces.hpp"
#include "surface_steering.hpp"

namespace skitter::sim {

using game::add_box_faces;
using game::add_floor;
using game::add_rect;
using game::Rect2;

namespace {

constexpr float kWallThickness = 0.4f;
constexpr float kSlabThickness = 0.3f;
constexpr float kOverhang = 0.6f;
constexpr float kArchHalfX = 3.0f;

}  // namespace

physics::TriangleMesh build_climb_room() {
  physics::TriangleMesh mesh;
  const float w0 = kClimbWallZ, w1 = kClimbWallZ + kWallThickness;
  const float h = kClimbCeilingY;
  const float x0 = -kArchHalfX, x1 = kArchHalfX;
  // The arch as one solid without inner faces: the walls' faces, the slab's, and end caps.
  for (const float s : {1.0f, -1.0f}) {
    add_rect(mesh, {x0, 0, s * w0}, {x1 - x0, 0, 0}, {0, h, 0}, {0, 0, -s});  // inner face
    add_rect(mesh, {x0, 0, s * w1}, {x1 - x0, 0, 0}, {0, h, 0}, {0, 0, s});   // outer face
    for (const float cap : {x0, x1}) {
      add_rect(mesh, {cap, 0, s * w0}, {0, 0, s * kWallThickness}, {0, h, 0},
               {cap < 0 ? -1.0f : 1.0f, 0, 0});
    }
    // The overhang's underside beyond the wall.
    add_rect(mesh, {x0, h, s * w1}, {x1 - x0, 0, 0}, {0, 0, s * kOverhang}, {0, -1, 0});
    // The slab's end.
    add_rect(mesh, {x0, h, s * (w1 + kOverhang)}, {x1 - x0, 0, 0}, {0, kSlabThickness, 0},
             {0, 0, s});
  }
  const float zs = w1 + kOverhang;
  add_rect(mesh, {x0, h, -w0}, {x1 - x0, 0, 0}, {0, 0, 2 * w0}, {0, -1, 0});  // the ceiling
  add_rect(mesh, {x0, h + kSlabThickness, -zs}, {x1 - x0, 0, 0}, {0, 0, 2 * zs}, {0, 1, 0});
  for (const float cap : {x0, x1}) {
    add_rect(mesh, {cap, h, -zs}, {0, 0, 2 * zs}, {0, kSlabThickness, 0},
             {cap < 0 ? -1.0f : 1.0f, 0, 0});
  }

  const glm::vec2 pc = kClimbPillarCentre;
  const float ph = kClimbPillarHalf;
  add_box_faces(mesh, {pc.x - ph, 0, pc.y - ph}, {pc.x + ph, kClimbPillarHeight, pc.y + ph}, true);
  const glm::vec3 box_lo(-7.1f, 0.0f, -0.6f), box_hi(-5.9f, 0.8f, 0.6f);
  add_box_faces(mesh, box_lo, box_hi, true);

  add_floor(mesh, Rect2{-12.0f, 12.0f, -12.0f, 12.0f}, 0.0f,
            {{x0, x1, w0, w1},
             {x0, x1, -w1, -w0},
             {pc.x - ph, pc.x + ph, pc.y - ph, pc.y + ph},
             {box_lo.x, box_hi.x, box_lo.z, box_hi.z}});
  mesh.validate();
  return mesh;
}

ClimbCourse::ClimbCourse(ClimbCourseKind kind) : kind_(kind) {}

glm::vec3 ClimbCourse::start() const {
  return kind_ == ClimbCourseKind::kClimb
             ? glm::vec3(0.0f)
             : glm::vec3(kClimbPillarCentre.x, 0.0f, kClimbPillarCentre.y - 2.6f);
}

anim::SpiderInput ClimbCourse::steer(const anim::Spider& spider) {
  const anim::SpiderBody& body = spider.body();
  const glm::vec3 p = body.position();
  const glm::vec3 up = body.up();
  const glm::vec3 forward = body.orientation() * glm::vec3(0, 0, 1);
  const glm::vec3 y(0, 1, 0);
  const glm::vec2 pc = kClimbPillarCentre;
  const glm::vec3 from_axis(p.x - pc.x, 0.0f, p.z - pc.y);
  glm::vec3 want(0.0f);
  if (kind_ == ClimbCourseKind::kClimb) {
    // Each stage heads one way until it is done, on the course's plane x = 0.
    auto stage = [](const glm::vec3& heading, const glm::vec3& up_along, float up_min) {
      game::SurfaceStage s;
      s.heading = heading;
      s.up_along = up_along;
      s.up_min = up_min;
      s.keep_normal = glm::vec3(1, 0, 0);
      return s;
    };
    game::SurfaceStage back = stage({0, 0, 1}, glm::vec3(0.0f), 0.0f);
    back.past_axis = glm::vec3(0, 0, 1);
    const game::SurfaceStage stages[] = {
        stage({0, 0, 1}, {0, 0, -1}, 0.87f),  // approach, until on the wall at z = 3
        stage(y, -y, 0.7f),                   // up, until under the ceiling
        stage({0, 0, -1}, {0, 0, 1}, 0.87f),  // across, until on the wall at z = -3
        stage(-y, y, 0.9f),                   // down, until on the floor
        back,                                 // back to z = 0
    };
    while (stage_ != kDone && stages[stage_].done(p, up)) stage_ = static_cast<Stage>(stage_ + 1);
    if (stage_ == kDone) return {};
    want = stages[stage_].want(p, up);
  } else {
    switch (stage_) {
      case kApproach:
        if (std::abs(up.y) < 0.5f) stage_ = kUp;
        break;
      case kUp:
        if (p.y > 1.8f) stage_ = kDown;
        break;
      case kDown:
        if (up.y > 0.9f && p.y < 0.5f) {
          stage_ = kBack;
          back_from_ = glm::length(from_axis);
        }
        break;
      case kBack:
        if (glm::length(from_axis) > back_from_ + 1.5f) stage_ = kDone;
        break;
      default:
        break;
    }
    game::SurfaceStage spiral;
    spiral.around = 0.7071f;
    switch (stage_) {
      case kApproach:
        want = -from_axis;
        break;
      case kUp:
        spiral.heading = 0.7071f * y;
        want = spiral.want(p, up);
        break;
      case kDown:
        spiral.heading = -0.7071f * y;
        want = spiral.want(p, up);
        break;
      case kBack:
        want = from_axis;
        break;
      default:
        return {};
    }
  }
  return game::steer_on_surface(forward, up, want);
}

float ClimbCourse::path_error(const glm::vec3& body) const {
  if (kind_ == ClimbCourseKind::kClimb) return std::abs(body.x);
  if (stage_ != kUp && stage_ != kDown) return 0.0f;
  const glm::vec2 d(std::max(std::abs(body.x - kClimbPillarCentre.x) - kClimbPillarHalf, 0.0f),
                    std::max(std::abs(body.z - kClimbPillarCentre.y) - kClimbPillarHalf, 0.0f));
  return std::max(0.0f, glm::length(d) - 1.0f);
}

}  // namespace skitter::sim
