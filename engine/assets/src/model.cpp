#include "skitter/assets/model.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace skitter::assets {

glm::mat4 Trs::to_matrix() const {
  const glm::mat4 t = glm::translate(glm::mat4(1.0f), translation);
  const glm::mat4 r = glm::mat4_cast(rotation);
  return glm::scale(t * r, scale);
}

int Model::find_node(const std::string& name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace skitter::assets
