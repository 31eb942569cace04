#include "skitter/anim/two_bone_ik.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "skitter/core/math.hpp"

namespace skitter::anim {
namespace {

using dvec3 = glm::dvec3;

bool within(const glm::vec3& v, float limit) {
  return core::is_finite(v) && std::abs(v.x) <= limit && std::abs(v.y) <= limit &&
         std::abs(v.z) <= limit;
}

bool positive_length(float length, float limit) {
  return std::isfinite(length) && length > 0.0f && length <= limit;
}

// A unit vector perpendicular to unit `axis`, from the world axis least aligned with it.
dvec3 fallback_perpendicular(const dvec3& axis) {
  const dvec3 a = glm::abs(axis);
  dvec3 world(1.0, 0.0, 0.0);
  if (a.y < a.x && a.y <= a.z) {
    world = dvec3(0.0, 1.0, 0.0);
  } else if (a.z < a.x && a.z < a.y) {
    world = dvec3(0.0, 0.0, 1.0);
  }
  return glm::normalize(world - glm::dot(world, axis) * axis);
}

}  // namespace

void TwoBoneIkJob::set_lengths_from_pose(const glm::vec3& mid, const glm::vec3& end) {
  upper_length = glm::length(mid - root_position);
  lower_length = glm::length(end - mid);
}

bool TwoBoneIkJob::Validate() const {
  return within(root_position, kMaxMagnitude) && within(target_position, kMaxMagnitude) &&
         within(pole_direction, kMaxMagnitude) && glm::length(pole_direction) > 1e-12f &&
         positive_length(upper_length, kMaxMagnitude) &&
         positive_length(lower_length, kMaxMagnitude) && std::isfinite(soften) && soften > 0.0f &&
         soften <= 1.0f;
}

bool TwoBoneIkJob::Run() {
  if (!Validate()) return false;

  // Double precision inside: squares of lengths and the law of cosines lose too much in float for
  // long, thin legs.
  const double l1 = upper_length;
  const double l2 = lower_length;
  const double full_reach = l1 + l2;
  const double min_reach = std::abs(l1 - l2);
  const dvec3 root(root_position);
  const dvec3 to_target = dvec3(target_position) - root;
  const double distance = glm::length(to_target);
  const double tiny = 1e-9 * full_reach;

  // The pole direction with its component along the leg line removed is the knee's side.
  const dvec3 pole = glm::normalize(dvec3(pole_direction));
  dvec3 along;
  if (distance > tiny) {
    along = to_target / distance;
  } else {
    // Target on the hip: any line works; take one perpendicular to the pole so the knee still
    // bends towards it.
    along = fallback_perpendicular(pole);
  }
  dvec3 side = pole - glm::dot(pole, along) * along;
  const double side_length = glm::length(side);
  side = side_length > 1e-6 ? side / side_length : fallback_perpendicular(along);

  reachable = distance >= min_reach - tiny && distance <= full_reach + tiny;

  // Effective hip->foot distance: softened near full reach, clamped to what the leg can do.
  double reach = distance;
  const double soft_start = static_cast<double>(soften) * full_reach;
  const double soft_width = full_reach - soft_start;
  if (soft_width > 0.0 && reach > soft_start) {
    reach = soft_start + soft_width * (1.0 - std::exp(-(reach - soft_start) / soft_width));
  }
  reach = std::clamp(reach, min_reach, full_reach);

  // Law of cosines: the knee projects onto the leg line at `a` from the hip, `h` off it.
  double a = 0.0;
  if (reach > tiny) a = std::clamp((l1 * l1 - l2 * l2 + reach * reach) / (2.0 * reach), -l1, l1);
  const double h = std::sqrt(std::max(0.0, l1 * l1 - a * a));

  const dvec3 mid = root + a * along + h * side;
  const dvec3 end = root + reach * along;
  const dvec3 upper = (mid - root) / l1;
  dvec3 lower = end - mid;
  const double lower_len = glm::length(lower);
  lower = lower_len > 0.0 ? lower / lower_len : upper;

  mid_position = glm::vec3(mid);
  end_position = glm::vec3(end);
  upper_direction = glm::vec3(upper);
  lower_direction = glm::vec3(lower);
  return true;
}

float TwoBoneIkJob::knee_angle() const {
  return std::acos(std::clamp(glm::dot(-upper_direction, lower_direction), -1.0f, 1.0f));
}

}  // namespace skitter::anim
