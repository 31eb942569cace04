#include "walk_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "skitter/anim/plane_fit.hpp"

namespace skitter::sim {

glm::vec3 solved_contact(const anim::Spider& spider, std::size_t leg) {
  const anim::LegLayout& layout = spider.config().legs[leg];
  const glm::vec3 tip = spider.pose().legs[leg].foot();
  if (!(layout.tip_clearance > 0.0f)) return tip;
  return tip - layout.tip_offset(spider.pose().body_orientation);
}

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
    // Penetration: the surface straight above or below the solved tip.
    physics::Ray ray{tip + glm::vec3(0, 5, 0), glm::vec3(0, -1, 0), 10.0f};
    if (const auto hit = ground_->closest_hit(ray)) {
      m.foot_penetration_max = std::max(m.foot_penetration_max, hit->point.y - tip.y);
    }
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

  if (planted >= 3) {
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
