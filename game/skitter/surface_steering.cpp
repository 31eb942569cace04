#include "surface_steering.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "skitter/core/math.hpp"

namespace skitter::game {

namespace {

bool is_zero(const glm::vec3& v) {
  return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f;
}

// Signed angle from a to b about axis (all in the plane normal to axis), in (-pi, pi].
float angle_about(const glm::vec3& a, const glm::vec3& b, const glm::vec3& axis) {
  return std::atan2(glm::dot(glm::cross(a, b), axis), glm::dot(a, b));
}

}  // namespace

anim::SpiderInput steer_on_surface(const glm::vec3& forward, const glm::vec3& up,
                                   const glm::vec3& want) {
  const glm::vec3 in_plane = want - up * glm::dot(want, up);
  anim::SpiderInput input;
  input.forward = 1.0f;
  if (glm::dot(in_plane, in_plane) > 1e-8f) {
    const float a = angle_about(forward, glm::normalize(in_plane), up);
    input.turn = std::clamp(-2.0f * a, -1.0f, 1.0f);
  }
  return input;
}

bool SurfaceStage::done(const glm::vec3& position, const glm::vec3& up) const {
  if (!is_zero(up_along) && glm::dot(up, up_along) < up_min) return false;
  if (!is_zero(past_axis) && glm::dot(position, past_axis) < past) return false;
  return true;
}

glm::vec3 SurfaceStage::want(const glm::vec3& position, const glm::vec3& up) const {
  glm::vec3 w = heading;
  if (around != 0.0f) {
    w += around * core::normalize_or(glm::cross(glm::vec3(0, 1, 0), up), glm::vec3(1, 0, 0));
  }
  if (!is_zero(keep_normal)) {
    w -= 0.5f * (glm::dot(position, keep_normal) - keep_offset) * keep_normal;
  }
  return w;
}

}  // namespace skitter::game
