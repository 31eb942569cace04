#include "spider_gltf.hpp"

#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

#include <glm/gtc/type_ptr.hpp>

// Debian's libtinygltf is a shared library: include the declarations only.
#include <tiny_gltf.h>

#include "spider_texture.hpp"

namespace skitter::spider_asset {
namespace {

constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

// Appends raw bytes to buffer 0 at a 4-byte boundary and returns the new buffer view's index.
int add_view(tinygltf::Model& model, const void* data, std::size_t size, int target) {
  std::vector<unsigned char>& bytes = model.buffers[0].data;
  while (bytes.size() % 4 != 0) bytes.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bytes.size();
  view.byteLength = size;
  view.target = target;
  const auto* begin = static_cast<const unsigned char*>(data);
  bytes.insert(bytes.end(), begin, begin + size);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& model, int view, int component_type, int type, std::size_t count,
                 bool normalized = false) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = 0;
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  accessor.normalized = normalized;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

template <typename T, typename F>
std::vector<T> gather(const SpiderMesh& mesh, F&& field) {
  std::vector<T> out;
  out.reserve(mesh.vertices.size());
  for (const SkinnedVertex& v : mesh.vertices) out.push_back(field(v));
  return out;
}

int add_image(tinygltf::Model& model, const std::vector<std::uint8_t>& png,
              const std::string& name) {
  tinygltf::Image image;
  image.name = name;
  image.mimeType = "image/png";
  image.bufferView = add_view(model, png.data(), png.size(), 0);
  model.images.push_back(image);
  tinygltf::Texture texture;
  texture.source = static_cast<int>(model.images.size()) - 1;
  texture.sampler = 0;
  model.textures.push_back(texture);
  return static_cast<int>(model.textures.size()) - 1;
}

}  // namespace

std::vector<std::uint8_t> write_spider_glb(const anim::SpiderRig& rig, const SpiderMesh& mesh) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "skitter-spider-gen";
  model.buffers.emplace_back();

  // Vertex attributes, one tightly packed view each.
  const std::size_t count = mesh.vertices.size();
  const auto positions = gather<glm::vec3>(mesh, [](const SkinnedVertex& v) { return v.position; });
  const auto normals = gather<glm::vec3>(mesh, [](const SkinnedVertex& v) { return v.normal; });
  const auto uvs = gather<glm::vec2>(mesh, [](const SkinnedVertex& v) { return v.uv; });
  const auto joints =
      gather<std::array<std::uint8_t, 4>>(mesh, [](const SkinnedVertex& v) { return v.joints; });
  const auto weights =
      gather<std::array<float, 4>>(mesh, [](const SkinnedVertex& v) { return v.weights; });

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  const int position_accessor = add_accessor(
      model, add_view(model, positions.data(), count * sizeof(glm::vec3), kArrayBuffer),
      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count);
  glm::vec3 lo(positions.front());
  glm::vec3 hi(positions.front());
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  model.accessors[static_cast<std::size_t>(position_accessor)].minValues = {lo.x, lo.y, lo.z};
  model.accessors[static_cast<std::size_t>(position_accessor)].maxValues = {hi.x, hi.y, hi.z};
  primitive.attributes["POSITION"] = position_accessor;
  primitive.attributes["NORMAL"] =
      add_accessor(model, add_view(model, normals.data(), count * sizeof(glm::vec3), kArrayBuffer),
                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count);
  primitive.attributes["TEXCOORD_0"] =
      add_accessor(model, add_view(model, uvs.data(), count * sizeof(glm::vec2), kArrayBuffer),
                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, count);
  primitive.attributes["JOINTS_0"] =
      add_accessor(model, add_view(model, joints.data(), count * 4, kArrayBuffer),
                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, count);
  primitive.attributes["WEIGHTS_0"] =
      add_accessor(model, add_view(model, weights.data(), count * sizeof(float) * 4, kArrayBuffer),
                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, count);
  if (count <= 65535) {
    std::vector<std::uint16_t> indices(mesh.indices.begin(), mesh.indices.end());
    primitive.indices =
        add_accessor(model,
                     add_view(model, indices.data(), indices.size() * sizeof(std::uint16_t),
                              kElementArrayBuffer),
                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, indices.size());
  } else {
    primitive.indices = add_accessor(
        model,
        add_view(model, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t),
                 kElementArrayBuffer),
        TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, mesh.indices.size());
  }
  primitive.material = 0;

  // Material: textures modulated by white, so the painted colours are what the lights see.
  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  sampler.wrapS = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  model.samplers.push_back(sampler);
  tinygltf::Material material;
  material.name = "spider_metal";
  material.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  material.pbrMetallicRoughness.baseColorTexture.index =
      add_image(model, encode_png(paint_base_colour()), "spider_base_colour");
  material.pbrMetallicRoughness.metallicFactor = 0.5;
  material.pbrMetallicRoughness.roughnessFactor = 0.45;
  material.emissiveTexture.index = add_image(model, encode_png(paint_emissive()), "spider_eyes");
  material.emissiveFactor = {1.0, 1.0, 1.0};
  model.materials.push_back(material);

  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = "spider";
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);

  // Skin: inverse bind matrices from the rest pose, joints = nodes 1 .. joint_count.
  std::vector<float> ibm;
  ibm.reserve(static_cast<std::size_t>(rig.joint_count) * 16);
  for (int j = 0; j < rig.joint_count; ++j) {
    const float* m = glm::value_ptr(rig.inverse_binds[static_cast<std::size_t>(j)]);
    ibm.insert(ibm.end(), m, m + 16);  // column-major, as glTF stores them
  }
  tinygltf::Skin skin;
  skin.name = "spider_skeleton";
  skin.inverseBindMatrices = add_accessor(
      model, add_view(model, ibm.data(), ibm.size() * sizeof(float), 0),
      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, static_cast<std::size_t>(rig.joint_count));
  // A buffer view without a target for non-vertex data: tinygltf writes target only when > 0.
  skin.skeleton = 1;

  tinygltf::Node mesh_node;
  mesh_node.name = "spider";
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  model.nodes.push_back(mesh_node);
  for (int j = 0; j < rig.joint_count; ++j) {
    const auto index = static_cast<std::size_t>(j);
    tinygltf::Node joint;
    joint.name = rig.joint_name(j);
    const int parent = rig.parents[index];
    const glm::vec3 local = parent < 0 ? rig.bind_positions[index]
                                       : rig.bind_positions[index] -
                                             rig.bind_positions[static_cast<std::size_t>(parent)];
    if (local != glm::vec3(0.0f)) joint.translation = {local.x, local.y, local.z};
    model.nodes.push_back(joint);
    skin.joints.push_back(j + 1);
    if (parent >= 0) model.nodes[static_cast<std::size_t>(parent + 1)].children.push_back(j + 1);
  }
  model.skins.push_back(skin);

  tinygltf::Scene scene;
  scene.name = "spider";
  scene.nodes = {0, 1};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/false, /*writeBinary=*/true)) {
    throw std::runtime_error("skitter-spider-gen: tinygltf could not write the model");
  }
  const std::string bytes = stream.str();
  return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

std::vector<std::uint8_t> generate_spider_glb(int leg_count) {
  const anim::SpiderConfig config = anim::default_spider_config(leg_count);
  const anim::SpiderRig rig(config);
  return write_spider_glb(rig, build_spider_mesh(config, rig));
}

}  // namespace skitter::spider_asset
