#pragma once
/// @file
/// The device-free half of the glTF-to-renderer bridge: an assets::Model becomes the plain inputs
/// the renderer takes (render::MeshData, TextureData, MaterialDesc), which ModelView then uploads.
/// Nothing here needs Vulkan, so tests and the fuzzer run the same conversion a user's file takes.
///
/// Every index the bridge follows is checked here (material -> texture -> image, texCoord set,
/// primitive -> material, scene -> node -> mesh / skin -> joints), not trusted from the loader, so
/// a hand-built Model gets the same guarantees. Valid glTF the renderer cannot show gets a
/// fallback, named once in ModelUpload::skipped:
///  - a base colour texture read through TEXCOORD_n, n != 0: only TEXCOORD_0 is loaded, so the
///    texture is dropped and the material shows its base colour factor. (Set 0 is usually a
///    different unwrap, so sampling it would paint the image in the wrong place.)
///  - a texture with no `source` image: no texture, the factor alone (glTF leaves it undefined).
///  - samplers: the loader keeps none, so every texture uses the default sampler, trilinear with
///    repeat wrapping; that is also what a texture whose sampler is absent or unresolved gets.
///  - a primitive that is not a triangle list: not drawn.
/// Genuinely invalid input (an index out of range, a primitive or image the renderer would refuse)
/// throws ModelUploadError naming the object and what is wrong.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "skitter/assets/model.hpp"
#include "skitter/model/error.hpp"
#include "skitter/render/mesh_data.hpp"

namespace skitter::model {

struct TextureUpload {
  int image = -1;  // the assets::Model::images entry the pixels come from
  render::TextureData data;
};

struct MaterialUpload {
  // Everything but the texture handle, which only exists once uploaded (ModelView fills it in).
  // desc.filter is the sampler state.
  render::MaterialDesc desc;
  int base_color_texture = -1;  // into ModelUpload::textures, -1: none
};

// One mesh primitive placed by one scene node.
struct DrawUpload {
  int mesh = 0;                 // into ModelUpload::meshes
  int material = -1;            // into ModelUpload::materials, -1: the renderer's default material
  int node = 0;                 // the assets node that places it
  int skin = -1;                // assets skin when drawn skinned, -1: static
  std::size_t joints_used = 0;  // 1 + the largest joint index the mesh reads (0 when static)
};

struct ModelUpload {
  std::vector<render::MeshData> meshes;   // one per (primitive, skinned or not), shared by nodes
  std::vector<TextureUpload> textures;    // only those a material shows, one per image
  std::vector<MaterialUpload> materials;  // one per assets material, same order
  std::vector<DrawUpload> draws;          // in scene order (parents first), then primitive order
  // Node global transforms of the default scene's rest pose (empty without a scene).
  std::vector<glm::mat4> rest_globals;
  std::vector<std::string> skipped;  // what was not drawn as the file says, one line each
};

// An assets primitive as renderer input: normals are computed (area-weighted, smooth) when the
// file has none. Throws ModelUploadError for a primitive that is not a triangle list or that
// render::MeshData::validate() refuses (the message names the problem).
render::MeshData to_mesh_data(const assets::Primitive& primitive);

// The whole model's default scene. Throws ModelUploadError (see above).
ModelUpload convert_model(const assets::Model& model);

}  // namespace skitter::model
