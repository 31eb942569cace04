#pragma once
// Where the sun's shadow map lies: the light-space box of the shadow casters that are in view,
// made square and snapped to whole texels so that a still caster's shadow edges do not crawl as
// the camera moves. Pure arithmetic, no Vulkan.

#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "skitter/render/camera.hpp"

namespace skitter::render::detail {

constexpr std::uint32_t kShadowMapSize = 1024;

// An axis-aligned box, empty until a point is added.
struct Box3 {
  glm::vec3 lo{3.4e38f};
  glm::vec3 hi{-3.4e38f};
  void add(const glm::vec3& p);
  // The 8 corners of `box` through `transform` (an affine matrix).
  void add_transformed(const Box3& box, const glm::mat4& transform);
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
};

// The overlap of two boxes (empty when they do not overlap).
Box3 intersect(const Box3& a, const Box3& b);

// World to light space, a rotation: z along `direction` (the way the light travels, unit), x and y
// across it.
glm::mat4 light_rotation(const glm::vec3& direction);

// The bounds, in the space `to_box` maps world points into, of the camera's view volume cut off at
// `distance` metres of view depth.
Box3 frustum_bounds(const glm::mat4& to_box, const Camera& camera, float distance);

struct ShadowFit {
  bool valid = false;            // false: no caster lies in view; no shadow pass this frame
  glm::mat4 view_projection{1};  // world -> shadow clip space: xy in -1..1, depth 0..1
  float texel_metres = 0.0f;
  Box3 region;  // in light space: what the map covers (xy) and its depth range (z)
};

// Fits a `size` x `size` map over the light-space xy overlap of `casters` and `receivers` (a
// caster's shadow falls at its own light-space xy), with depth over the casters' z range. The side
// is the next power of two of metres at or above the overlap plus two texels, and its origin a
// whole number of texels, so both change only in steps.
ShadowFit fit_shadow_map(const glm::mat4& light_rotation, const Box3& casters,
                         const Box3& receivers, std::uint32_t size);

}  // namespace skitter::render::detail
