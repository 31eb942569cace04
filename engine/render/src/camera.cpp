#include "skitter/render/camera.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "skitter/render/error.hpp"

namespace skitter::render {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::mat4 checked_view(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up,
                       float near_plane, float far_plane) {
  if (!finite(eye) || !finite(target) || !finite(up)) {
    throw Error("Camera: eye, target and up must be finite");
  }
  const glm::vec3 forward = target - eye;
  if (!(glm::length(forward) > 1e-9f)) throw Error("Camera: eye equals target");
  if (!(glm::length(glm::cross(forward, up)) > 1e-9f * glm::length(forward))) {
    throw Error("Camera: up is zero or parallel to the view direction");
  }
  if (!(near_plane > 0.0f) || !(far_plane > near_plane) || !std::isfinite(far_plane)) {
    throw Error("Camera: need 0 < near < far (finite)");
  }
  return glm::lookAtRH(eye, target, up);
}

}  // namespace

Camera Camera::perspective(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up,
                           float fov_y_radians, float aspect, float near_plane, float far_plane) {
  Camera camera;
  camera.view = checked_view(eye, target, up, near_plane, far_plane);
  if (!(fov_y_radians > 0.0f) || !(fov_y_radians < 3.14159f)) {
    throw Error("Camera: fov_y must be in (0, pi)");
  }
  if (!(aspect > 0.0f) || !std::isfinite(aspect)) throw Error("Camera: aspect must be > 0");
  camera.projection = glm::perspectiveRH_ZO(fov_y_radians, aspect, near_plane, far_plane);
  camera.projection[1][1] *= -1.0f;  // Vulkan's framebuffer y points down
  camera.position = eye;
  return camera;
}

Camera Camera::orthographic(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up,
                            float half_width, float half_height, float near_plane,
                            float far_plane) {
  Camera camera;
  camera.view = checked_view(eye, target, up, near_plane, far_plane);
  if (!(half_width > 0.0f) || !(half_height > 0.0f) || !std::isfinite(half_width) ||
      !std::isfinite(half_height)) {
    throw Error("Camera: orthographic half sizes must be finite and > 0");
  }
  camera.projection =
      glm::orthoRH_ZO(-half_width, half_width, -half_height, half_height, near_plane, far_plane);
  camera.projection[1][1] *= -1.0f;
  camera.position = eye;
  return camera;
}

}  // namespace skitter::render
