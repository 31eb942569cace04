#pragma once
// The game's world as the renderer sees it: the terrain and boxes of WorldGeometry with vertex
// colours (grass by height, bare rock where steep, a faint 1 m checker so motion reads, the
// climbing yard in pale stone), and the thesis's four light types: ambient, a sun, three point
// lights and a spot light, plus two lamps in the climbing yard and fog.

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include "skitter/render/renderer.hpp"
#include "skitter/render/scene.hpp"
#include "world_geometry.hpp"

namespace skitter::game {

// The terrain and boxes with colours per vertex, cut into square chunks of `chunk_cells` cells so
// a frame draws only the chunks in view (boxes get their own vertices, so their faces stay
// flat-shaded; each box goes with the chunk under its centre). The boxes are a mesh apart: they
// cast the sun's shadow, the ground only receives it.
struct WorldChunk {
  // The terrain at every grid vertex, then a skirt: a strip hanging kSkirtDepth down from each
  // edge, facing out, which closes the cracks where this chunk meets a distant (coarser) one.
  render::MeshData mesh;
  std::size_t skirt_triangles = 0;  // the last ones of mesh
  // The same terrain at every kDistantStep-th grid vertex, with its skirt, drawn past
  // kDistantLodDistance: sub-pixel triangles far off cost lavapipe more than their pixels.
  render::MeshData distant;
  render::MeshData props;  // the boxes whose centre lies over this chunk; may be empty
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};
};
inline constexpr int kDistantStep = 4;
inline constexpr float kDistantLodDistance = 20.0f;  // m from the eye to the chunk's box
inline constexpr float kSkirtDepth = 0.5f;
std::vector<WorldChunk> world_chunks(const WorldGeometry& world, int chunk_cells);

// Whether an axis-aligned box is at least partly inside the view frustum of view_projection
// (Vulkan clip space: -w <= x, y <= w, 0 <= z <= w). Conservative: may keep a box that is just
// outside near a corner, never drops one that is inside.
bool box_in_frustum(const glm::mat4& view_projection, const glm::vec3& bounds_min,
                    const glm::vec3& bounds_max);

class WorldScene {
 public:
  WorldScene(render::Renderer& renderer, const WorldGeometry& world);

  // Lights, fog, sky colour and the chunks the scene's camera sees (the camera must be set); the
  // caller adds creatures.
  void add_to_scene(render::Scene& scene) const;
  // Chunks drawn by the last add_to_scene, out of chunk_count().
  std::size_t chunks_drawn() const { return chunks_drawn_; }
  std::size_t chunk_count() const { return chunks_.size(); }

 private:
  struct Chunk {
    render::MeshHandle mesh;
    render::MeshHandle distant;
    render::MeshHandle props;  // invalid: no boxes here
    glm::vec3 bounds_min, bounds_max;
  };
  std::vector<Chunk> chunks_;
  mutable std::size_t chunks_drawn_ = 0;
  render::MaterialHandle ground_material_;
  render::MaterialHandle prop_material_;
  glm::vec3 spot_position_{0.0f};
  glm::vec3 point_positions_[3]{};
  glm::vec3 yard_lamps_[2]{};
};

}  // namespace skitter::game
