#pragma once
// View and projection for Vulkan clip space (y down, depth 0..1), right-handed world, Y up.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "skitter/render/error.hpp"

namespace skitter::render {

struct Camera {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 position{0.0f};  // eye, for specular and fog

  // Throws render::Error for non-finite input, eye == target, up parallel to the view
  // direction, fov outside (0, pi), aspect <= 0, or not 0 < near < far.
  static Camera perspective(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up,
                            float fov_y_radians, float aspect, float near_plane, float far_plane);
  // A box of 2*half_width x 2*half_height metres around the view axis.
  static Camera orthographic(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up,
                             float half_width, float half_height, float near_plane,
                             float far_plane);
};

}  // namespace skitter::render
