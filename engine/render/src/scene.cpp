#include "skitter/render/scene.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "skitter/render/error.hpp"

namespace skitter::render {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

void check_color(const glm::vec3& color, const char* what) {
  if (!finite(color) || color.x < 0.0f || color.y < 0.0f || color.z < 0.0f) {
    throw Error(std::string(what) + ": colour must be finite and non-negative");
  }
}

glm::vec3 unit_direction(const glm::vec3& direction, const char* what) {
  const float length = glm::length(direction);
  if (!finite(direction) || !(length > 1e-12f)) {
    throw Error(std::string(what) + ": direction must be finite and non-zero");
  }
  return direction / length;
}

void check_attenuation(const Attenuation& a, const char* what) {
  const bool finite_values =
      std::isfinite(a.constant) && std::isfinite(a.linear) && std::isfinite(a.quadratic);
  if (!finite_values || a.constant < 0.0f || a.linear < 0.0f || a.quadratic < 0.0f ||
      a.constant + a.linear + a.quadratic <= 0.0f) {
    throw Error(std::string(what) +
                ": attenuation kc, kl, kq must be finite, >= 0 and not all zero");
  }
}

void check_range(float range, const char* what) {
  // At least the smallest normal float, so that the shader's 1 / range stays finite.
  if (!(range >= std::numeric_limits<float>::min())) {
    throw Error(std::string(what) + ": range must be > 0 (infinite: unlimited)");
  }
}

void check_handles(MeshHandle mesh, MaterialHandle material) {
  if (!mesh.valid()) throw Error("Scene: invalid mesh handle");
  if (!material.valid()) throw Error("Scene: invalid material handle");
}

}  // namespace

bool is_affine(const glm::mat4& m) {
  constexpr float kTolerance = 1e-4f;
  return std::abs(m[0][3]) <= kTolerance && std::abs(m[1][3]) <= kTolerance &&
         std::abs(m[2][3]) <= kTolerance && std::abs(m[3][3] - 1.0f) <= kTolerance;
}

void Scene::clear() {
  lights_.clear();
  instances_.clear();
  joints_.clear();
  lines_.clear();
}

void Scene::push_light(const Light& light) {
  if (lights_.size() >= kMaxLights) {
    throw Error("Scene: more than " + std::to_string(kMaxLights) + " lights");
  }
  lights_.push_back(light);
}

void Scene::add_light(const DirectionalLight& light) {
  check_color(light.color, "DirectionalLight");
  push_light({LightType::kDirectional,
              glm::vec3(0.0f),
              unit_direction(light.direction, "DirectionalLight"),
              light.color,
              0.0f,
              {},
              kUnlimitedRange});
}

void Scene::add_light(const PointLight& light) {
  check_color(light.color, "PointLight");
  check_attenuation(light.attenuation, "PointLight");
  check_range(light.range, "PointLight");
  if (!finite(light.position)) throw Error("PointLight: position must be finite");
  push_light({LightType::kPoint, light.position, glm::vec3(0.0f, -1.0f, 0.0f), light.color, 0.0f,
              light.attenuation, light.range});
}

void Scene::add_light(const SpotLight& light) {
  check_color(light.color, "SpotLight");
  check_attenuation(light.attenuation, "SpotLight");
  check_range(light.range, "SpotLight");
  if (!finite(light.position)) throw Error("SpotLight: position must be finite");
  if (!std::isfinite(light.exponent) || light.exponent < 0.0f) {
    throw Error("SpotLight: exponent must be finite and >= 0");
  }
  push_light({LightType::kSpot, light.position, unit_direction(light.direction, "SpotLight"),
              light.color, light.exponent, light.attenuation, light.range});
}

void Scene::add_instance(MeshHandle mesh, MaterialHandle material, const glm::mat4& model) {
  check_handles(mesh, material);
  if (!finite(model)) throw Error("Scene::add_instance: model matrix is not finite");
  instances_.push_back({mesh, material, model, 0, 0});
}

void Scene::add_skinned_instance(MeshHandle mesh, MaterialHandle material, const glm::mat4& model,
                                 std::span<const glm::mat4> joint_matrices) {
  check_handles(mesh, material);
  if (!finite(model)) {
    throw Error("Scene::add_skinned_instance: model matrix is not finite");
  }
  if (joint_matrices.empty()) {
    throw Error("Scene::add_skinned_instance: no joint matrices");
  }
  for (const glm::mat4& joint : joint_matrices) {
    if (!finite(joint)) {
      throw Error("Scene::add_skinned_instance: a joint matrix is not finite");
    }
    if (!is_affine(joint)) {
      throw Error(
          "Scene::add_skinned_instance: a joint matrix is not affine (last row must be 0 0 0 1)");
    }
  }
  const auto offset = std::uint32_t(joints_.size());
  joints_.insert(joints_.end(), joint_matrices.begin(), joint_matrices.end());
  instances_.push_back({mesh, material, model, offset, std::uint32_t(joint_matrices.size())});
}

void Scene::add_line(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color) {
  if (!finite(from) || !finite(to)) throw Error("Scene::add_line: non-finite end");
  check_color(color, "Scene::add_line");
  lines_.push_back({glm::vec4(from, 1.0f), glm::vec4(color, 1.0f)});
  lines_.push_back({glm::vec4(to, 1.0f), glm::vec4(color, 1.0f)});
}

}  // namespace skitter::render
