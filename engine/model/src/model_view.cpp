#include "skitter/model/model_view.hpp"

#include <utility>

namespace skitter::model {

ModelView::ModelView(render::Renderer& renderer, const assets::Model& model)
    : model_(&model), upload_(convert_model(model)) {
  upload(renderer);
}

ModelView::ModelView(render::Renderer& renderer, const assets::Model& model, ModelUpload upload)
    : model_(&model), upload_(std::move(upload)) {
  this->upload(renderer);
}

void ModelView::upload(render::Renderer& renderer) {
  std::vector<render::TextureHandle> textures;
  for (const TextureUpload& t : upload_.textures)
    textures.push_back(renderer.create_texture(t.data));
  for (const MaterialUpload& m : upload_.materials) {
    render::MaterialDesc desc = m.desc;
    if (m.base_color_texture >= 0)
      desc.base_color_texture = textures.at(static_cast<std::size_t>(m.base_color_texture));
    materials_.push_back(renderer.create_material(desc));
  }
  default_material_ = renderer.create_material(render::MaterialDesc{});
  for (const render::MeshData& mesh : upload_.meshes) meshes_.push_back(renderer.create_mesh(mesh));
  // The GPU has them now; the draws, rest pose and notes are all the view still needs.
  upload_.textures = {};
  upload_.meshes = {};
}

void ModelView::add_instances(render::Scene& scene) const {
  for (const DrawInstance& instance : instances_.instances) {
    const DrawUpload& draw = upload_.draws[instance.draw];
    const render::MeshHandle mesh = meshes_.at(static_cast<std::size_t>(draw.mesh));
    const render::MaterialHandle material =
        draw.material < 0 ? default_material_
                          : materials_.at(static_cast<std::size_t>(draw.material));
    if (instance.joint_count == 0) {
      scene.add_instance(mesh, material, instance.transform);
    } else {
      scene.add_skinned_instance(mesh, material, instance.transform,
                                 instances_.joints_of(instance));
    }
  }
}

void ModelView::add_to_scene(render::Scene& scene, std::span<const glm::mat4> globals,
                             const glm::mat4& placement) {
  pose_instances(*model_, upload_, globals, placement, instances_);
  add_instances(scene);
}

void ModelView::add_to_scene_with_joints(render::Scene& scene,
                                         std::span<const glm::mat4> joint_matrices,
                                         const glm::mat4& placement) {
  pose_instances_with_joints(upload_, joint_matrices, placement, instances_);
  add_instances(scene);
}

}  // namespace skitter::model
