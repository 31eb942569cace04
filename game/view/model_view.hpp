#pragma once
// The bridge from a loaded glTF model (skitter::assets) to the renderer (skitter::render): uploads
// every triangle primitive, texture and material once, then adds the model's mesh instances to a
// Scene for any pose. Static meshes are placed by their node's global transform; skinned meshes
// get identity and the joint matrices global(joint) * IBM (the skinned node's own transform is
// ignored, as glTF says).

#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "skitter/assets/model.hpp"
#include "skitter/render/renderer.hpp"
#include "skitter/render/scene.hpp"

namespace skitter::view {

// An assets primitive as renderer input: normals are computed (area-weighted, smooth) when the
// file has none. Throws std::invalid_argument for a primitive that is not a triangle list.
render::MeshData to_mesh_data(const assets::Primitive& primitive);

class ModelView {
 public:
  // Uploads the model. Primitives that are not triangle lists (points, lines, strips, fans) are
  // skipped and named in skipped(). `placement` is applied to every instance (e.g. to put a model
  // somewhere in a world).
  ModelView(render::Renderer& renderer, const assets::Model& model);

  // Adds every mesh instance of the model's scene for the pose whose node global transforms are
  // given (assets::compute_global_transforms). Allocates only until its scratch has grown.
  void add_to_scene(render::Scene& scene, std::span<const glm::mat4> globals,
                    const glm::mat4& placement = glm::mat4(1.0f));

  // The same with skinning driven from outside (e.g. a procedural rig whose joint j is the skin's
  // joint j): skinned primitives get `joint_matrices` and `placement`; static ones are placed by
  // placement * their rest-pose global transform.
  void add_to_scene_with_joints(render::Scene& scene, std::span<const glm::mat4> joint_matrices,
                                const glm::mat4& placement = glm::mat4(1.0f));

  std::size_t primitive_count() const { return draws_.size(); }
  const std::vector<std::string>& skipped() const { return skipped_; }

 private:
  struct Draw {
    render::MeshHandle mesh;
    render::MaterialHandle material;
    int node;
    int skin;  // -1: static
  };
  const assets::Model* model_;
  std::vector<Draw> draws_;
  std::vector<std::string> skipped_;
  std::vector<glm::mat4> joint_scratch_;
  std::vector<glm::mat4> rest_globals_;
};

}  // namespace skitter::view
