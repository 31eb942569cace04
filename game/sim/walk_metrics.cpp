#include "walk_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "skitter/anim/plane_fit.hpp"

namespace skitter::sim {

glm::vec3 solved_contact(const anim::Spider& spider, std::size_t leg) {
  const anim::LegLayout& layout = spider.config().legs[leg];
  const glm::vec3 tip = spider.pose().legs[leg].foot();
  if (!(layout.tip_clearance > 0.0f)) return tip;
  return tip - layout.tip_offset(spider.pose().body_orientation);
}

float penetration_depth(const physics::MeshCollider& ground, const glm::vec3& p) {
  constexpr std::array<glm::vec3, 6> kAxes{glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
                                           glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0),
                                           glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)};
  float depth = -1.0f;
  for (const glm::vec3& d : kAxes) {
    const auto hit = ground.closest_hit(physics::Ray{p, d, 1.0f});
    if (!hit) continue;
    const float along = glm::dot(d, hit->normal);
    if (along <= 0.0f) continue;  // a front face: outside on this side
    const float h = hit->distance * along;
    depth = depth < 0.0f ? h : std::min(depth, h);
  }
  return std::max(depth, 0.0f);
}

namespace {

// The surface normal under the body: the mean of the front-face normals hit by rays along body
// down from the centre and from 8 points around it at half the mean home radius, so that a body
// spanning a corner sees both faces as its feet do. Needs 5 hits; nullopt otherwise.
std::optional<glm::vec3> footprint_normal(const physics::MeshCollider& ground,
                                          const anim::Spider& spider) {
  const anim::SpiderConfig& c = spider.config();
  float radius = 0.0f;
  for (int i = 0; i < c.leg_count; ++i) {
    const glm::vec3 h = c.legs[static_cast<std::size_t>(i)].home_local;
    radius += std::sqrt(h.x * h.x + h.z * h.z);
  }
  radius *= 0.5f / static_cast<float>(c.leg_count);
  const glm::quat q = spider.body().orientation();
  const glm::vec3 up = q * glm::vec3(0, 1, 0);
  const glm::vec3 centre = spider.body().position();
  glm::vec3 sum(0.0f);
  int hits = 0;
  for (int k = -1; k < 8; ++k) {
    glm::vec3 offset(0.0f);
    if (k >= 0) {
      const float a = static_cast<float>(k) * 0.25f * 3.14159265f;
      offset = q * glm::vec3(radius * std::cos(a), 0.0f, radius * std::sin(a));
    }
    const auto hit = ground.closest_hit(physics::Ray{centre + offset, -up, 3.0f * c.rest_height});
    if (!hit || glm::dot(hit->normal, up) <= 0.0f) continue;
    sum += hit->normal;
    ++hits;
  }
  if (hits < 5 || glm::length(sum) < 1e-6f) return std::nullopt;
  return glm::normalize(sum);
}

}  // namespace

WalkMetricsRecorder::WalkMetricsRecorder(const anim::Spider& spider,
                                         const physics::MeshCollider& ground)
    : ground_(&ground) {
  for (int i = 0; i < spider.config().leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    was_planted_[k] = !spider.legs()[k].airborne();
    touchdown_tip_[k] = solved_contact(spider, k);
  }
}

void WalkMetricsRecorder::record(const anim::Spider& spider, float path_error) {
  WalkMetrics& m = metrics_;
  ++m.steps;
  const int n = spider.config().leg_count;
  const auto legs = spider.legs();
  const anim::SpiderPose& pose = spider.pose();

  std::array<glm::vec3, anim::kMaxLegs> planted_points{};
  std::size_t planted = 0;
  int airborne = 0;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const glm::vec3 tip = solved_contact(spider, k);
    if (legs[k].airborne()) {
      ++airborne;
      was_planted_[k] = false;
    } else {
      if (!was_planted_[k]) touchdown_tip_[k] = tip;  // touched down this step
      was_planted_[k] = true;
      m.max_planted_slide = std::max(m.max_planted_slide, glm::length(tip - touchdown_tip_[k]));
      planted_points[planted++] = legs[k].planted_at;
    }
    m.foot_penetration_max = std::max(m.foot_penetration_max, penetration_depth(*ground_, tip));
  }
  m.max_swing_fraction =
      std::max(m.max_swing_fraction, static_cast<float>(airborne) / static_cast<float>(n));

  bool overlap = false;
  for (int i = 0; i < n && !overlap; ++i) {
    if (!legs[static_cast<std::size_t>(i)].airborne()) continue;
    for (const int j : spider.gait().neighbours_of(i)) {
      if (legs[static_cast<std::size_t>(j)].airborne()) overlap = true;
    }
  }
  if (overlap) ++m.adjacent_swing_overlaps;

  m.body_penetration_max =
      std::max(m.body_penetration_max, penetration_depth(*ground_, pose.body_position));
  const glm::vec3 up = spider.body().up();
  if (std::abs(up.y) < 0.5f) ++m.steps_on_wall;   // within 30 degrees of horizontal
  if (up.y < -0.70710678f) ++m.steps_on_ceiling;  // within 45 degrees of straight down
  if (spider.config().climbing) m.detachments = spider.climb().detachments;
  if (planted >= 3) {
    if (const auto n = footprint_normal(*ground_, spider)) {
      const float cosine = std::clamp(glm::dot(*n, up), -1.0f, 1.0f);
      m.max_up_surface_angle_deg =
          std::max(m.max_up_surface_angle_deg, std::acos(cosine) * 57.2957795f);
    }
  }
  if (planted >= 3 && spider.config().climbing) {
    // Climbing: the feet's plane may face any way, so its total least squares fit.
    const anim::SurfacePlane plane =
        anim::fit_surface_plane(std::span<const glm::vec3>(planted_points.data(), planted), up);
    if (plane.valid) {
      const float h = glm::dot(pose.body_position - plane.point, plane.normal);
      m.body_height_error_max =
          std::max(m.body_height_error_max, std::abs(h - spider.config().rest_height));
      ++m.body_height_samples;
    }
  } else if (planted >= 3) {
    const anim::PlaneFit plane =
        anim::fit_plane_least_squares(std::span<const glm::vec3>(planted_points.data(), planted));
    if (plane.valid) {
      const float h = anim::height_above_plane_along_normal(plane, pose.body_position);
      m.body_height_error_max =
          std::max(m.body_height_error_max, std::abs(h - spider.config().rest_height));
      ++m.body_height_samples;
    }
  }
  m.path_error_max = std::max(m.path_error_max, path_error);
  if (!spider.finite() || !std::isfinite(path_error)) m.nan = true;
}

}  // namespace skitter::sim
