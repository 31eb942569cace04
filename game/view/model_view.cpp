#include "model_view.hpp"

#include <stdexcept>

#include <glm/geometric.hpp>

#include "skitter/assets/scene_pose.hpp"
#include "skitter/assets/skinning.hpp"

namespace skitter::view {

render::MeshData to_mesh_data(const assets::Primitive& primitive) {
  if (primitive.mode != assets::PrimitiveMode::kTriangles) {
    throw std::invalid_argument("only triangle-list primitives can be drawn");
  }
  render::MeshData mesh;
  mesh.positions = primitive.positions;
  mesh.uvs = primitive.uvs;
  mesh.colors = primitive.colors;
  mesh.indices = primitive.indices;
  if (primitive.is_skinned()) {
    mesh.joints = primitive.joints;
    mesh.weights = primitive.weights;
  }
  if (!primitive.normals.empty()) {
    mesh.normals = primitive.normals;
  } else {
    // Smooth normals weighted by triangle area (the cross product's length).
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
      const glm::vec3 n =
          glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
      mesh.normals[a] += n;
      mesh.normals[b] += n;
      mesh.normals[c] += n;
    }
    for (glm::vec3& n : mesh.normals) {
      const float len = glm::length(n);
      n = len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
    }
  }
  return mesh;
}

ModelView::ModelView(render::Renderer& renderer, const assets::Model& model) : model_(&model) {
  std::vector<render::TextureHandle> textures;
  for (const assets::Texture& t : model.textures) {
    const assets::Image& image = model.images[static_cast<std::size_t>(t.image)];
    render::TextureData data;
    data.width = static_cast<std::uint32_t>(image.width);
    data.height = static_cast<std::uint32_t>(image.height);
    data.rgba = image.rgba;
    textures.push_back(renderer.create_texture(data));
  }
  std::vector<render::MaterialHandle> materials;
  for (const assets::Material& m : model.materials) {
    render::MaterialDesc desc;
    desc.base_color_factor = m.base_color_factor;
    if (m.base_color_texture >= 0)
      desc.base_color_texture = textures[static_cast<std::size_t>(m.base_color_texture)];
    desc.double_sided = m.double_sided;
    materials.push_back(renderer.create_material(desc));
  }
  const render::MaterialHandle default_material = renderer.create_material(render::MaterialDesc{});

  if (model.default_scene < 0) return;
  rest_globals_ = assets::compute_global_transforms(model, model.default_scene, assets::make_rest_pose(model));
  const assets::Scene& scene = model.scenes[static_cast<std::size_t>(model.default_scene)];
  for (const int node_index : scene.node_order) {
    const assets::Node& node = model.nodes[static_cast<std::size_t>(node_index)];
    if (node.mesh < 0) continue;
    const assets::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const assets::Primitive& primitive = mesh.primitives[p];
      if (primitive.mode != assets::PrimitiveMode::kTriangles) {
        skipped_.push_back("mesh '" + mesh.name + "' primitive " + std::to_string(p) +
                           ": not a triangle list");
        continue;
      }
      const bool skinned = node.skin >= 0 && primitive.is_skinned();
      render::MeshData data = to_mesh_data(primitive);
      if (!skinned) {
        data.joints.clear();
        data.weights.clear();
      }
      Draw draw;
      draw.mesh = renderer.create_mesh(data);
      draw.material = primitive.material >= 0
                          ? materials[static_cast<std::size_t>(primitive.material)]
                          : default_material;
      draw.node = node_index;
      draw.skin = skinned ? node.skin : -1;
      draws_.push_back(draw);
    }
  }
}

void ModelView::add_to_scene(render::Scene& scene, std::span<const glm::mat4> globals,
                             const glm::mat4& placement) {
  for (const Draw& draw : draws_) {
    if (draw.skin < 0) {
      scene.add_instance(draw.mesh, draw.material,
                         placement * globals[static_cast<std::size_t>(draw.node)]);
      continue;
    }
    const assets::Skin& skin = model_->skins[static_cast<std::size_t>(draw.skin)];
    joint_scratch_.resize(skin.joints.size());
    assets::compute_joint_matrices(*model_, draw.skin, globals, joint_scratch_);
    scene.add_skinned_instance(draw.mesh, draw.material, placement, joint_scratch_);
  }
}

}  // namespace skitter::view

namespace skitter::view {

void ModelView::add_to_scene_with_joints(render::Scene& scene, std::span<const glm::mat4> joint_matrices,
                                         const glm::mat4& placement) {
  for (const Draw& draw : draws_) {
    if (draw.skin < 0) {
      scene.add_instance(draw.mesh, draw.material, placement * rest_globals_[static_cast<std::size_t>(draw.node)]);
    } else {
      scene.add_skinned_instance(draw.mesh, draw.material, placement, joint_matrices);
    }
  }
}

}  // namespace skitter::view
