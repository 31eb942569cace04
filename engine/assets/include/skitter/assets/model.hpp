#pragma once
// Engine-side glTF data: plain, de-interleaved arrays that a renderer or a test can use directly.
// Every index in a Model has been validated by the loader: it is either -1 (absent) or in range.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_precision.hpp>

namespace skitter::assets {

// Decoded image, always 8-bit RGBA, rows top to bottom: rgba.size() == width * height * 4.
struct Image {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

struct Texture {
  int image = -1;  // index into Model::images
};

struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};
  int base_color_texture = -1;  // index into Model::textures, -1 = none
  int base_color_texcoord = 0;  // which TEXCOORD_n the texture reads (only 0 is loaded)
  bool double_sided = false;
};

// glTF primitive topology (the numeric values are glTF's `mode`).
enum class PrimitiveMode : int {
  kPoints = 0,
  kLines = 1,
  kLineLoop = 2,
  kLineStrip = 3,
  kTriangles = 4,
  kTriangleStrip = 5,
  kTriangleFan = 6,
};

// One draw: every non-empty attribute array has positions.size() elements.
struct Primitive {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      // empty when the file has none
  std::vector<glm::vec4> tangents;     // xyz direction, w handedness (+1 or -1)
  std::vector<glm::vec2> uvs;          // TEXCOORD_0, normalised integers converted to [0,1]
  std::vector<glm::vec4> colors;       // COLOR_0 as RGBA (alpha 1 for VEC3 colours)
  std::vector<glm::u16vec4> joints;    // JOINTS_0, indices into the node's Skin::joints
  std::vector<glm::vec4> weights;      // WEIGHTS_0, normalised at load to sum to 1
  std::vector<std::uint32_t> indices;  // always filled: 0..n-1 for a non-indexed primitive
  int material = -1;                   // index into Model::materials, -1 = default material
  PrimitiveMode mode = PrimitiveMode::kTriangles;

  bool is_skinned() const { return !joints.empty() && !weights.empty(); }
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
};

// Local transform as translation, rotation, scale (glTF applies T * R * S).
struct Trs {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // glm order (w, x, y, z)
  glm::vec3 scale{1.0f};

  glm::mat4 to_matrix() const;
};

struct Node {
  std::string name;
  int parent = -1;  // -1 for a root; the loader guarantees the hierarchy is a forest
  std::vector<int> children;
  int mesh = -1;
  int skin = -1;
  // glTF gives either a matrix or TRS. A node with a matrix is never animated (the loader rejects
  // animation channels that target one, as the glTF spec requires).
  bool has_matrix = false;
  glm::mat4 matrix{1.0f};
  Trs trs;
};

struct Skin {
  std::string name;
  std::vector<int> joints;                       // node indices
  std::vector<glm::mat4> inverse_bind_matrices;  // one per joint; identity when the file has none
  int skeleton = -1;                             // optional root node, -1 when absent
};

enum class Interpolation { kStep, kLinear, kCubicSpline };
enum class AnimationPath { kTranslation, kRotation, kScale };

struct AnimationSampler {
  std::vector<float> times;  // finite, non-decreasing, at least one key
  // One value per key (three per key for kCubicSpline: in-tangent, value, out-tangent).
  // Translation and scale use xyz; rotations are stored as (x, y, z, w) like glTF.
  std::vector<glm::vec4> values;
  Interpolation interpolation = Interpolation::kLinear;
};

struct AnimationChannel {
  int sampler = 0;  // index into Animation::samplers
  int node = 0;     // target node
  AnimationPath path = AnimationPath::kTranslation;
};

struct Animation {
  std::string name;
  std::vector<AnimationChannel> channels;  // morph-target `weights` channels are not loaded
  std::vector<AnimationSampler> samplers;
  float start_time = 0.0f;  // smallest key time over all samplers
  float end_time = 0.0f;    // largest key time over all samplers

  float duration() const { return end_time - start_time; }
};

struct Scene {
  std::string name;
  std::vector<int> root_nodes;
  // Every node of the scene, depth first, parents before children (filled by the loader, or by
  // order_scene_nodes() for a hand-built Model).
  std::vector<int> node_order;
};

struct Model {
  std::string source_name;  // the file name the model was loaded from (for messages)
  std::vector<Scene> scenes;
  int default_scene = 0;  // glTF `scene`, or 0; -1 only when the file has no scenes
  std::vector<Node> nodes;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Image> images;
  std::vector<Skin> skins;
  std::vector<Animation> animations;

  // Index of the first node named `name`, or -1.
  int find_node(const std::string& name) const;
};

}  // namespace skitter::assets
