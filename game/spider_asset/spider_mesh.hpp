#pragma once
// The spider's skinned triangle mesh, built from the same SpiderConfig and SpiderRig the
// simulation uses, so the IK's joint positions are the mesh's joints: an ellipsoid body, a head in
// front (+Z), and per leg one tapered tube through hip, coxa end, knee and foot tip with rounded
// bends, a knee bulge and rounded ends. Vertices sit in the bind (rest) pose, model space = the
// body frame with the body centre at the origin.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "skitter/anim/spider_config.hpp"
#include "skitter/anim/spider_rig.hpp"

namespace skitter::spider_asset {

struct SkinnedVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
  std::array<std::uint8_t, 4> joints{};  // unused slots: joint 0 with weight 0
  std::array<float, 4> weights{};        // sum to 1
};

struct SpiderMesh {
  std::vector<SkinnedVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
};

// Texture atlas regions (u0, v0, u1, v1) the mesh's parts map to; the texture generator paints
// the same regions.
struct AtlasRegion {
  float u0, v0, u1, v1;
};
inline constexpr AtlasRegion kBodyRegion{0.0f, 0.0f, 0.5f, 0.5f};
inline constexpr AtlasRegion kLegRegion{0.5f, 0.0f, 1.0f, 0.5f};
inline constexpr AtlasRegion kHeadRegion{0.0f, 0.5f, 0.5f, 1.0f};

// Ellipsoid proportions of body and head (semi-axes in units of config.body_radius), shared with
// the texture generator so painted details land where the geometry puts them.
inline constexpr glm::vec3 kBodySemiAxes{1.0f, 0.55f, 1.2f};
inline constexpr glm::vec3 kHeadSemiAxes{0.42f, 0.34f, 0.40f};
// Head centre relative to the head joint, in units of body_radius.
inline constexpr glm::vec3 kHeadCentreOffset{0.0f, -0.05f, 0.2f};

// The unit-sphere direction of latitude/longitude texture coordinates (u, v) in [0, 1]^2: v = 0 at
// +Y, u = 0.5 facing +Z.
glm::vec3 sphere_direction(float u, float v);

// Throws anim::Error (from the rig) for an invalid config.
SpiderMesh build_spider_mesh(const anim::SpiderConfig& config, const anim::SpiderRig& rig);

}  // namespace skitter::spider_asset
