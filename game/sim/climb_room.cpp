#include "climb_room.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "skitter/core/math.hpp"
#include "surface_steering.hpp"

namespace skitter::sim {

namespace {

struct Rect2 {
  float x0, x1, z0, z1;
};

// A rectangle corner + u + v with its front face towards `normal`.
void add_rect(physics::TriangleMesh& mesh, const glm::vec3& corner, const glm::vec3& u,
              const glm::vec3& v, const glm::vec3& normal) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {corner, corner + u, corner + u + v, corner + v});
  const bool ccw = glm::dot(glm::cross(u, v), normal) > 0.0f;
  const std::array<std::uint32_t, 6> order = ccw ? std::array<std::uint32_t, 6>{0, 1, 2, 0, 2, 3}
                                                 : std::array<std::uint32_t, 6>{0, 2, 1, 0, 3, 2};
  for (const std::uint32_t i : order) mesh.indices.push_back(base + i);
}

// An axis-aligned box's faces; `skip_bottom` leaves out the face that stands on the floor.
void add_box(physics::TriangleMesh& mesh, const glm::vec3& lo, const glm::vec3& hi,
             bool skip_bottom) {
  const glm::vec3 d = hi - lo;
  const glm::vec3 ex(d.x, 0, 0), ey(0, d.y, 0), ez(0, 0, d.z);
  if (!skip_bottom) add_rect(mesh, lo, ex, ez, {0, -1, 0});
  add_rect(mesh, lo + ey, ex, ez, {0, 1, 0});
  add_rect(mesh, lo, ex, ey, {0, 0, -1});
  add_rect(mesh, lo + ez, ex, ey, {0, 0, 1});
  add_rect(mesh, lo, ez, ey, {-1, 0, 0});
  add_rect(mesh, lo + ex, ez, ey, {1, 0, 0});
}

// The floor y = 0 over [-half, half]^2 without the holes: a grid on every hole edge, keeping the
// cells outside them.
void add_floor(physics::TriangleMesh& mesh, float half, const std::vector<Rect2>& holes) {
  std::vector<float> xs{-half, half}, zs{-half, half};
  for (const Rect2& h : holes) {
    xs.insert(xs.end(), {h.x0, h.x1});
    zs.insert(zs.end(), {h.z0, h.z1});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(zs.begin(), zs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  zs.erase(std::unique(zs.begin(), zs.end()), zs.end());
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    for (std::size_t j = 0; j + 1 < zs.size(); ++j) {
      const float cx = 0.5f * (xs[i] + xs[i + 1]), cz = 0.5f * (zs[j] + zs[j + 1]);
      const bool in_hole = std::any_of(holes.begin(), holes.end(), [&](const Rect2& h) {
        return cx > h.x0 && cx < h.x1 && cz > h.z0 && cz < h.z1;
      });
      if (in_hole) continue;
      add_rect(mesh, {xs[i], 0, zs[j]}, {xs[i + 1] - xs[i], 0, 0}, {0, 0, zs[j + 1] - zs[j]},
               {0, 1, 0});
    }
  }
}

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
  add_box(mesh, {pc.x - ph, 0, pc.y - ph}, {pc.x + ph, kClimbPillarHeight, pc.y + ph}, true);
  const glm::vec3 box_lo(-7.1f, 0.0f, -0.6f), box_hi(-5.9f, 0.8f, 0.6f);
  add_box(mesh, box_lo, box_hi, true);

  add_floor(mesh, 12.0f,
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
