#include "skitter/model/framing.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace skitter::model {

render::Camera frame_camera(const assets::Aabb& box, float aspect) {
  const glm::vec3 center = box.empty ? glm::vec3(0.0f) : box.center();
  const float radius = std::max(box.empty ? 1.0f : 0.5f * glm::length(box.extent()), 1e-3f);
  const float fov = 0.7f;  // 40 degrees vertically
  // The horizontal field of view is narrower than the vertical one when aspect < 1.
  const float fit = std::min(fov, 2.0f * std::atan(std::tan(0.5f * fov) * aspect));
  const float distance = radius / std::sin(0.5f * fit) * 1.05f;
  const glm::vec3 eye = center + glm::normalize(glm::vec3(0.35f, 0.3f, 1.0f)) * distance;
  return render::Camera::perspective(eye, center, glm::vec3(0, 1, 0), fov, aspect,
                                     std::max(distance - 2.0f * radius, distance * 0.01f),
                                     distance + 2.0f * radius);
}

}  // namespace skitter::model
