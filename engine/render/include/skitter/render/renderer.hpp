#pragma once
// Uploads meshes, textures and materials and draws Scenes into FrameTargets.
//
// Instances that share a mesh and a material are drawn with one instanced draw call (their model
// matrices and joint-matrix offsets come from one storage buffer, the joint matrices of every
// skinned instance from another), so 64 spiders cost one draw per primitive, not 64.

#include <cstdint>
#include <memory>

#include "skitter/render/error.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/handle.hpp"
#include "skitter/render/mesh_data.hpp"
#include "skitter/render/scene.hpp"

namespace skitter::render {

class Device;
class ImGuiLayer;
namespace detail {
struct Access;  // src/impl_access.hpp
}

struct FrameStats {
  bool drawn = false;  // false: the target had nothing to draw into (minimised), frame skipped
  // Mesh draws plus the line draw; a mesh run that receives the sun's shadow over part of the
  // screen only is drawn in scissored parts (with the shadow lookup where the shadow can fall,
  // without it around), each counted.
  std::uint32_t draw_calls = 0;
  std::uint32_t instances = 0;
  std::uint64_t triangles = 0;
  std::uint32_t lines = 0;
  std::uint32_t shadow_draw_calls = 0;  // into the sun's shadow map; 0 when nothing cast
  std::uint32_t shadow_casters = 0;     // instances drawn into it
  // Instances drawn with the shadow lookup: those under a caster's shadow, not every one the map
  // covers.
  std::uint32_t shadow_receivers = 0;
  // (instance, light) pairs left out of per-pixel (Phong) draws: a point or spot light whose range
  // cannot reach the instance's bounds, or a spot light it lies behind.
  std::uint32_t lights_left_out = 0;
};

// What a renderer holds on the device: everything it created lives until the renderer does.
struct ResourceCounts {
  std::size_t meshes = 0;
  std::size_t textures = 0;  // including the plain white one every renderer makes
  std::size_t materials = 0;
  bool operator==(const ResourceCounts&) const = default;
};

// The Renderer and every FrameTarget must be destroyed before their Device.
class Renderer {
 public:
  static constexpr std::uint32_t kFramesInFlight = 2;

  explicit Renderer(Device& device);
  ~Renderer();  // waits for the GPU, then frees everything in reverse order of creation
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Each validates its input (render::Error) and uploads it; resources live as long as the
  // Renderer.
  MeshHandle create_mesh(const MeshData& mesh);
  TextureHandle create_texture(const TextureData& texture);  // builds the full mip chain
  MaterialHandle create_material(const MaterialDesc& material);

  // Draws the scene into the target and submits it (does not wait). Returns false when the frame
  // was skipped (minimised window). Throws render::Error for a scene naming unknown
  // handles, a skinned instance of a static mesh, too few joint matrices for the mesh, fog with
  // start >= end, or a non-finite or negative ambient / non-finite clear colour.
  bool draw(FrameTarget& target, const Scene& scene);
  // Same, then the overlay's ImGui draw data (ImGui::Render() of this frame) over the scene; a
  // null overlay draws none. Throws render::Error when the overlay was made for a target
  // of another colour format.
  bool draw(FrameTarget& target, const Scene& scene, ImGuiLayer* overlay);
  // Waits until every submitted frame is finished.
  void wait_idle();

  const FrameStats& last_frame_stats() const { return stats_; }
  ResourceCounts resource_counts() const;

  struct Impl;  // opaque; defined in src/renderer.cpp

 private:
  friend struct detail::Access;
  std::unique_ptr<Impl> impl_;
  FrameStats stats_;
};

}  // namespace skitter::render
