#include "skitter/model/model_upload.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "skitter/assets/scene_pose.hpp"

namespace skitter::model {
namespace {

// "material 2 'Skin'": the index always, the file's name only as short printable ASCII, so a
// message never carries control bytes or a megabyte of name.
std::string label(const char* kind, std::size_t index, const std::string& name) {
  std::string out = std::string(kind) + " " + std::to_string(index);
  if (name.empty()) return out;
  constexpr std::size_t kMaxName = 40;
  std::string shown;
  for (std::size_t i = 0; i < name.size() && i < kMaxName; ++i) {
    const char c = name[i];
    shown += c >= 0x20 && c < 0x7f ? c : '?';
  }
  if (name.size() > kMaxName) shown += "...";
  return out + " '" + shown + "'";
}

// -1 means absent (false); any other value must be an index below `count`.
bool present(int index, std::size_t count, const std::string& where, const char* what) {
  if (index == -1) return false;
  if (index < 0 || static_cast<std::size_t>(index) >= count) {
    throw ModelUploadError(where + ": " + what + " " + std::to_string(index) +
                           " does not exist (there are " + std::to_string(count) + ")");
  }
  return true;
}

// The skin's joints and inverse bind matrices, checked once per skin.
void check_skin(const assets::Model& model, std::size_t skin_index) {
  const assets::Skin& skin = model.skins[skin_index];
  const std::string where = label("skin", skin_index, skin.name);
  if (skin.joints.empty()) throw ModelUploadError(where + ": has no joints");
  if (skin.inverse_bind_matrices.size() != skin.joints.size()) {
    throw ModelUploadError(where + ": " + std::to_string(skin.inverse_bind_matrices.size()) +
                           " inverse bind matrices for " + std::to_string(skin.joints.size()) +
                           " joints");
  }
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    if (skin.joints[j] < 0 || static_cast<std::size_t>(skin.joints[j]) >= model.nodes.size()) {
      throw ModelUploadError(where + ": joint " + std::to_string(j) + " names node " +
                             std::to_string(skin.joints[j]) + ", which does not exist");
    }
  }
}

std::size_t joints_used(const render::MeshData& mesh) {
  std::size_t used = 0;
  for (const glm::u16vec4& j : mesh.joints) {
    for (int k = 0; k < 4; ++k) used = std::max(used, std::size_t{j[k]} + 1);
  }
  return used;
}

}  // namespace

render::MeshData to_mesh_data(const assets::Primitive& primitive) {
  if (primitive.mode != assets::PrimitiveMode::kTriangles) {
    throw ModelUploadError("only triangle-list primitives can be drawn");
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
  const bool compute_normals = primitive.normals.empty();
  if (compute_normals) {
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
  } else {
    mesh.normals = primitive.normals;
  }
  // Before the normals are summed: that reads positions through the indices.
  try {
    mesh.validate();
  } catch (const render::Error& e) {
    throw ModelUploadError(e.what());
  }
  if (compute_normals) {
    // Smooth normals weighted by triangle area (the cross product's length).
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
      // Huge coordinates can overflow the sum; such a vertex gets the same fallback as a lone one.
      n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
    }
  }
  return mesh;
}

ModelUpload convert_model(const assets::Model& model) {
  ModelUpload out;

  // Materials, and the textures they show (one upload per image: every texture has the same
  // sampler, so two textures of one image would upload the same pixels twice).
  std::vector<int> texture_of_image(model.images.size(), -1);
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const assets::Material& m = model.materials[i];
    const std::string where = label("material", i, m.name);
    MaterialUpload material;
    material.desc.base_color_factor = m.base_color_factor;
    material.desc.double_sided = m.double_sided;
    try {
      material.desc.validate();
    } catch (const render::Error& e) {
      throw ModelUploadError(where + ": " + e.what());
    }
    if (present(m.base_color_texture, model.textures.size(), where + " base colour", "texture")) {
      const auto t = static_cast<std::size_t>(m.base_color_texture);
      const int image = model.textures[t].image;
      if (m.base_color_texcoord != 0) {
        out.skipped.push_back(where + ": base colour texture reads TEXCOORD_" +
                              std::to_string(m.base_color_texcoord) +
                              ", only TEXCOORD_0 is loaded: drawn without the texture");
      } else if (!present(image, model.images.size(), label("texture", t, ""), "image")) {
        out.skipped.push_back(where + ": base colour texture " + std::to_string(t) +
                              " has no image: drawn without the texture");
      } else {
        int& slot = texture_of_image[static_cast<std::size_t>(image)];
        if (slot < 0) {
          const assets::Image& source = model.images[static_cast<std::size_t>(image)];
          TextureUpload texture;
          texture.image = image;
          texture.data.width = static_cast<std::uint32_t>(std::max(source.width, 0));
          texture.data.height = static_cast<std::uint32_t>(std::max(source.height, 0));
          texture.data.rgba = source.rgba;
          try {
            texture.data.validate();
          } catch (const render::Error& e) {
            throw ModelUploadError(label("image", static_cast<std::size_t>(image), source.name) +
                                   ": " + e.what());
          }
          slot = static_cast<int>(out.textures.size());
          out.textures.push_back(std::move(texture));
        }
        material.base_color_texture = slot;
      }
    }
    out.materials.push_back(material);
  }

  if (!present(model.default_scene, model.scenes.size(), "the model", "default scene")) return out;
  const assets::Scene& scene = model.scenes[static_cast<std::size_t>(model.default_scene)];
  for (const int node : scene.node_order) {
    present(node, model.nodes.size(), label("scene", std::size_t(model.default_scene), scene.name),
            "node");
    const assets::Node& n = model.nodes[static_cast<std::size_t>(node)];
    present(n.parent, model.nodes.size(), label("node", std::size_t(node), n.name), "parent");
  }
  try {
    out.rest_globals = assets::compute_global_transforms(model, model.default_scene,
                                                         assets::make_rest_pose(model));
  } catch (const assets::Error& e) {
    throw ModelUploadError(e.what());
  }

  // Meshes are converted once per primitive and kind (static, skinned), however many nodes use
  // them: [mesh][primitive][skinned] -> index into out.meshes, -1 before the first use.
  std::vector<std::vector<std::array<int, 2>>> mesh_of(model.meshes.size());
  std::vector<std::size_t> mesh_joints_used;
  std::vector<bool> skin_checked(model.skins.size(), false);
  for (const int node_index : scene.node_order) {
    const assets::Node& node = model.nodes[static_cast<std::size_t>(node_index)];
    const std::string node_where = label("node", std::size_t(node_index), node.name);
    if (!present(node.mesh, model.meshes.size(), node_where, "mesh")) continue;
    const bool has_skin = present(node.skin, model.skins.size(), node_where, "skin");
    if (has_skin && !skin_checked[static_cast<std::size_t>(node.skin)]) {
      check_skin(model, static_cast<std::size_t>(node.skin));
      skin_checked[static_cast<std::size_t>(node.skin)] = true;
    }
    const auto mesh_index = static_cast<std::size_t>(node.mesh);
    const assets::Mesh& mesh = model.meshes[mesh_index];
    auto& slots = mesh_of[mesh_index];
    const bool first_use = slots.empty();
    if (first_use) slots.assign(mesh.primitives.size(), {-1, -1});
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const assets::Primitive& primitive = mesh.primitives[p];
      const std::string where =
          label("mesh", mesh_index, mesh.name) + " primitive " + std::to_string(p);
      if (primitive.mode != assets::PrimitiveMode::kTriangles) {
        if (first_use) out.skipped.push_back(where + ": not a triangle list");
        continue;
      }
      DrawUpload draw;
      draw.node = node_index;
      present(primitive.material, model.materials.size(), where, "material");
      draw.material = primitive.material;
      const bool skinned = has_skin && primitive.is_skinned();
      int& slot = slots[p][skinned ? 1 : 0];
      if (slot < 0) {
        render::MeshData data;
        try {
          data = to_mesh_data(primitive);
        } catch (const ModelUploadError& e) {
          throw ModelUploadError(where + ": " + e.what());
        }
        if (!skinned) {
          data.joints.clear();
          data.weights.clear();
        }
        slot = static_cast<int>(out.meshes.size());
        mesh_joints_used.push_back(joints_used(data));
        out.meshes.push_back(std::move(data));
      }
      draw.mesh = slot;
      if (skinned) {
        draw.skin = node.skin;
        draw.joints_used = mesh_joints_used[static_cast<std::size_t>(slot)];
        const std::size_t joints = model.skins[static_cast<std::size_t>(node.skin)].joints.size();
        if (draw.joints_used > joints) {
          throw ModelUploadError(where + ": uses joint " + std::to_string(draw.joints_used - 1) +
                                 " but " + node_where + "'s skin has " + std::to_string(joints) +
                                 " joints");
        }
      }
      out.draws.push_back(draw);
    }
  }
  return out;
}

}  // namespace skitter::model
