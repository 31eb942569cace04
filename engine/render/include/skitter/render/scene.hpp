#pragma once
// What one frame shows: camera, lights, fog, mesh instances (static and skinned) and debug lines.
// Fill it each frame (clear() keeps its storage, so a warmed-up frame allocates nothing) and pass
// it to Renderer::draw.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "skitter/render/camera.hpp"
#include "skitter/render/error.hpp"
#include "skitter/render/handle.hpp"
#include "skitter/render/lighting.hpp"

namespace skitter::render {

// Last row (0, 0, 0, 1) within 1e-4: what skinned joint matrices must be.
bool is_affine(const glm::mat4& m);

class Scene {
 public:
  static constexpr std::size_t kMaxLights = 16;  // the fragment shader's light array

  enum class LightType : std::int32_t { kDirectional = 0, kPoint = 1, kSpot = 2 };
  struct Light {
    LightType type;
    glm::vec3 position;
    glm::vec3 direction;  // unit
    glm::vec3 color;
    float exponent;
    Attenuation attenuation;
    float range;  // kUnlimitedRange for a directional light
  };
  struct Instance {
    MeshHandle mesh;
    MaterialHandle material;
    glm::mat4 model;
    std::uint32_t joint_offset;  // into joint_matrices()
    std::uint32_t joint_count;   // 0 for a static instance
  };
  struct LineVertex {
    glm::vec4 position;  // w = 1
    glm::vec4 color;
  };

  Camera camera;
  glm::vec3 ambient{0.1f};  // A
  Fog fog;
  Shadows shadows;  // on by default
  glm::vec4 clear_color{0.0f, 0.0f, 0.0f, 1.0f};

  // Removes instances, joint matrices, lights and lines; camera, ambient, fog, shadows and clear
  // colour stay.
  void clear();

  // Each throws render::Error for non-finite values, a zero direction, a negative colour,
  // an attenuation with a negative or all-zero coefficient, a negative exponent, a range that is
  // not a positive normal float, or more than kMaxLights lights. The renderer specialises its
  // shader to the sequence of light types that reach an instance (a pipeline per sequence, built
  // the first time the sequence is drawn), so keep the scene's sequence stable from frame to frame;
  // positions, colours and the rest may change freely.
  void add_light(const DirectionalLight& light);
  void add_light(const PointLight& light);
  void add_light(const SpotLight& light);

  // Throws render::Error for a non-finite model matrix or an invalid handle.
  void add_instance(MeshHandle mesh, MaterialHandle material, const glm::mat4& model);
  // The joint matrices (global(joint) * inverse bind matrix, in the mesh's model space) are copied.
  // They must be affine (last row 0 0 0 1 within 1e-4): the GPU keeps only their top three rows.
  // Also throws for an empty joint span or a non-affine joint matrix.
  void add_skinned_instance(MeshHandle mesh, MaterialHandle material, const glm::mat4& model,
                            std::span<const glm::mat4> joint_matrices);
  // A debug line (IK target, step target, ray), depth tested, one pixel wide.
  void add_line(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color);

  std::span<const Light> lights() const { return lights_; }
  std::span<const Instance> instances() const { return instances_; }
  std::span<const glm::mat4> joint_matrices() const { return joints_; }
  std::span<const LineVertex> line_vertices() const { return lines_; }

 private:
  void push_light(const Light& light);

  std::vector<Light> lights_;
  std::vector<Instance> instances_;
  std::vector<glm::mat4> joints_;
  std::vector<LineVertex> lines_;
};

}  // namespace skitter::render
