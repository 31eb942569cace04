#pragma once
/// @file
/// The bridge from a loaded glTF model (skitter::assets) to the renderer (skitter::render):
/// converts the model without a device (convert_model, model_upload.hpp, where the checks and
/// fallbacks are documented), uploads every mesh, texture and material once, then adds the model's
/// mesh instances to a Scene for any pose (pose_instances.hpp).

#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "skitter/assets/model.hpp"
#include "skitter/model/model_upload.hpp"
#include "skitter/model/pose_instances.hpp"
#include "skitter/render/renderer.hpp"
#include "skitter/render/scene.hpp"

namespace skitter::model {

class ModelView {
 public:
  // Converts and uploads the model (which must outlive the view). Throws ModelUploadError for a
  // model that cannot be converted; what is not drawn as the file says is named in skipped().
  ModelView(render::Renderer& renderer, const assets::Model& model);
  // Uploads an already converted model (convert_model(model)); its pixels and vertices are
  // released once on the GPU.
  ModelView(render::Renderer& renderer, const assets::Model& model, ModelUpload upload);

  // Adds every mesh instance of the model's scene for the pose whose node global transforms are
  // given (assets::compute_global_transforms). `placement` is applied to every instance (e.g. to
  // put a model somewhere in a world). Allocates only until its scratch has grown.
  void add_to_scene(render::Scene& scene, std::span<const glm::mat4> globals,
                    const glm::mat4& placement = glm::mat4(1.0f));

  // The same with skinning driven from outside (e.g. a procedural rig whose joint j is the skin's
  // joint j): skinned primitives get `joint_matrices` and `placement`; static ones are placed by
  // placement * their rest-pose global transform.
  void add_to_scene_with_joints(render::Scene& scene, std::span<const glm::mat4> joint_matrices,
                                const glm::mat4& placement = glm::mat4(1.0f));

  std::size_t primitive_count() const { return upload_.draws.size(); }
  const std::vector<std::string>& skipped() const { return upload_.skipped; }

 private:
  void upload(render::Renderer& renderer);
  void add_instances(render::Scene& scene) const;

  const assets::Model* model_;
  // Kept without its pixel and vertex data (dropped once uploaded): the draws, rest pose and notes.
  ModelUpload upload_;
  std::vector<render::MeshHandle> meshes_;
  std::vector<render::MaterialHandle> materials_;
  render::MaterialHandle default_material_;
  PoseInstances instances_;
};

}  // namespace skitter::model
