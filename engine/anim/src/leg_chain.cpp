#include "skitter/anim/leg_chain.hpp"

#include <cmath>

#include "skitter/anim/two_bone_ik.hpp"
#include "skitter/core/math.hpp"

namespace skitter::anim {

bool LegChainJob::Validate() const {
  return layout != nullptr && core::is_finite(body_position) && core::is_finite(body_orientation) &&
         core::is_finite(foot_target) && std::isfinite(soften) && soften > 0.0f && soften <= 1.0f;
}

bool LegChainJob::Run() {
  if (!Validate()) return false;
  const glm::quat q = core::normalize_or_identity(body_orientation);
  const glm::vec3 up = q * glm::vec3(0, 1, 0);
  const glm::vec3 hip = body_position + q * layout->hip_local;
  const glm::vec3 outward_local(layout->hip_local.x, 0.0f, layout->hip_local.z);
  const glm::vec3 outward = core::normalize_or(q * outward_local, q * glm::vec3(0, 0, 1));

  // The coxa turns about the body's up axis to face the foot; a foot straight below the hip keeps
  // it pointing outward.
  const glm::vec3 to_foot = foot_target - hip;
  const glm::vec3 coxa_dir = core::normalize_or(to_foot - up * glm::dot(to_foot, up), outward);
  const glm::vec3 coxa_end = hip + coxa_dir * layout->coxa_length;

  TwoBoneIkJob ik;
  ik.root_position = coxa_end;
  ik.target_position = foot_target;
  ik.pole_direction = up + coxa_dir * 0.5f;
  ik.upper_length = layout->femur_length;
  ik.lower_length = layout->tibia_length;
  ik.soften = soften;
  if (!ik.Run()) return false;

  output.hip = hip;
  output.coxa_end = coxa_end;
  output.knee = ik.mid_position;
  output.foot = ik.end_position;
  output.reachable = ik.reachable;
  return true;
}

}  // namespace skitter::anim
