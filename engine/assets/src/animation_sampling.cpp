#include "skitter/assets/animation_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "skitter/assets/error.hpp"

namespace skitter::assets {
namespace {

glm::vec4 normalize_quat(const glm::vec4& q) {
  const float len = glm::length(q);
  return len > 1e-12f ? q / len : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

// Shortest-path spherical interpolation of quaternions stored as (x, y, z, w).
glm::vec4 slerp(const glm::vec4& a, glm::vec4 b, float s) {
  float cos_theta = glm::dot(a, b);
  if (cos_theta < 0.0f) {  // q and -q are the same rotation: take the shorter arc
    b = -b;
    cos_theta = -cos_theta;
  }
  if (cos_theta > 0.9995f)
    return normalize_quat(a + s * (b - a));  // nearly equal: nlerp is exact enough
  const float theta = std::acos(std::min(cos_theta, 1.0f));
  const float sin_theta = std::sin(theta);
  return (std::sin((1.0f - s) * theta) * a + std::sin(s * theta) * b) / sin_theta;
}

}  // namespace

glm::vec4 sample_channel(const AnimationSampler& sampler, AnimationPath path, float time_seconds) {
  const auto& times = sampler.times;
  const bool cubic = sampler.interpolation == Interpolation::kCubicSpline;
  const std::size_t per_key = cubic ? 3 : 1;
  if (times.empty() || sampler.values.size() != times.size() * per_key)
    throw Error("sample_channel: sampler has " + std::to_string(times.size()) + " keys and " +
                std::to_string(sampler.values.size()) + " values");
  // The key value itself (the middle of in-tangent, value, out-tangent for cubic splines).
  const auto value = [&](std::size_t key) {
    return sampler.values[key * per_key + (cubic ? 1 : 0)];
  };
  const bool rotation = path == AnimationPath::kRotation;
  const auto finish = [&](const glm::vec4& v) { return rotation ? normalize_quat(v) : v; };

  if (!std::isfinite(time_seconds) || time_seconds <= times.front()) return finish(value(0));
  if (time_seconds >= times.back()) return finish(value(times.size() - 1));
  // First key strictly after t; t is inside (times.front(), times.back()) so 1 <= next < size.
  const std::size_t next = static_cast<std::size_t>(
      std::upper_bound(times.begin(), times.end(), time_seconds) - times.begin());
  const std::size_t key = next - 1;
  const float interval = times[next] - times[key];  // > 0: times[key] <= t < times[next]
  const float s = (time_seconds - times[key]) / interval;

  switch (sampler.interpolation) {
    case Interpolation::kStep:
      return finish(value(key));
    case Interpolation::kLinear:
      return rotation ? slerp(value(key), value(next), s)
                      : value(key) + s * (value(next) - value(key));
    case Interpolation::kCubicSpline: {
      // glTF 2.0 Appendix C: Hermite spline with tangents scaled by the key interval.
      const glm::vec4 v0 = value(key);
      const glm::vec4 out_tangent0 = sampler.values[key * 3 + 2];
      const glm::vec4 in_tangent1 = sampler.values[next * 3 + 0];
      const glm::vec4 v1 = value(next);
      const float s2 = s * s;
      const float s3 = s2 * s;
      const glm::vec4 p = (2.0f * s3 - 3.0f * s2 + 1.0f) * v0 +
                          interval * (s3 - 2.0f * s2 + s) * out_tangent0 +
                          (-2.0f * s3 + 3.0f * s2) * v1 + interval * (s3 - s2) * in_tangent1;
      return finish(p);
    }
  }
  return finish(value(key));
}

void sample_animation(const Model& model, int animation_index, float time_seconds, Pose& pose) {
  if (animation_index < 0 || static_cast<std::size_t>(animation_index) >= model.animations.size())
    throw Error("sample_animation: animation " + std::to_string(animation_index) +
                " does not exist");
  if (pose.local.size() != model.nodes.size())
    throw Error("sample_animation: pose has " + std::to_string(pose.local.size()) +
                " nodes, the model " + std::to_string(model.nodes.size()));
  const Animation& anim = model.animations[static_cast<std::size_t>(animation_index)];
  for (const AnimationChannel& channel : anim.channels) {
    if (channel.sampler < 0 || static_cast<std::size_t>(channel.sampler) >= anim.samplers.size() ||
        channel.node < 0 || static_cast<std::size_t>(channel.node) >= model.nodes.size())
      throw Error("sample_animation: channel refers to a missing sampler or node");
    const glm::vec4 v = sample_channel(anim.samplers[static_cast<std::size_t>(channel.sampler)],
                                       channel.path, time_seconds);
    Trs& trs = pose.local[static_cast<std::size_t>(channel.node)];
    switch (channel.path) {
      case AnimationPath::kTranslation:
        trs.translation = glm::vec3(v);
        break;
      case AnimationPath::kRotation:
        trs.rotation = glm::quat(v.w, v.x, v.y, v.z);
        break;
      case AnimationPath::kScale:
        trs.scale = glm::vec3(v);
        break;
    }
  }
}

}  // namespace skitter::assets
