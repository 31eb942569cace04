#include "skitter/anim/spider_pose_blend.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace skitter::anim {

namespace {
glm::vec3 lerp(const glm::vec3& a, const glm::vec3& b, float t) {
  return a + (b - a) * t;
}
}  // namespace

void blend_poses(const SpiderPose& from, const SpiderPose& to, float alpha, SpiderPose& out) {
  if (from.leg_count != to.leg_count) {
    out = to;
    return;
  }
  const float t = std::isfinite(alpha) ? std::clamp(alpha, 0.0f, 1.0f) : 1.0f;
  glm::quat b = to.body_orientation;
  if (glm::dot(from.body_orientation, b) < 0.0f) b = -b;  // the short way round
  // Copy what the blend reads before writing, so out may alias from or to.
  const SpiderPose a = from;
  out.leg_count = to.leg_count;
  out.body_position = lerp(a.body_position, to.body_position, t);
  out.body_orientation = glm::normalize(glm::slerp(a.body_orientation, b, t));
  for (int i = 0; i < to.leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const LegChainPose& p = a.legs[k];
    const LegChainPose& q = to.legs[k];
    out.legs[k].joint_count = q.joint_count;
    for (int j = 0; j < q.joint_count; ++j) {
      const auto m = static_cast<std::size_t>(j);
      out.legs[k].joints[m] =
          p.joint_count == q.joint_count ? lerp(p.joints[m], q.joints[m], t) : q.joints[m];
    }
    out.legs[k].reachable = t < 0.5f ? p.reachable : q.reachable;
  }
}

}  // namespace skitter::anim
