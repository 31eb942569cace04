#include "skitter/rig/walk_bake.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

// Debian's libtinygltf is a shared library: include the declarations only.
#include <tiny_gltf.h>

namespace skitter::rig {

WalkClip::WalkClip(const Retargeter& retargeter, std::size_t keys)
    : rotated(retargeter.rotated_nodes().begin(), retargeter.rotated_nodes().end()),
      translated(retargeter.translated_nodes().begin(), retargeter.translated_nodes().end()) {
  times.reserve(keys);
  rotations.reserve(keys * rotated.size());
  translations.reserve(keys * translated.size());
}

void WalkClip::record(const Retargeter& retargeter, float time) {
  const std::vector<assets::Trs>& local = retargeter.pose().local;
  const bool first = times.empty();
  times.push_back(time);
  for (std::size_t i = 0; i < rotated.size(); ++i) {
    glm::quat q = local[static_cast<std::size_t>(rotated[i])].rotation;
    if (!first && glm::dot(q, rotations[rotations.size() - rotated.size()]) < 0.0f) q = -q;
    rotations.push_back(q);
  }
  for (const int node : translated)
    translations.push_back(local[static_cast<std::size_t>(node)].translation);
}

namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// Raw (undecoded) image bytes by image index: tinygltf hands them to the image loader, which
// keeps them so that images given by URI can be embedded unchanged.
using RawImages = std::map<int, std::vector<unsigned char>>;

bool keep_image(tinygltf::Image*, const int index, std::string*, std::string*, int, int,
                const unsigned char* bytes, int size, void* user) {
  (*static_cast<RawImages*>(user))[index].assign(bytes, bytes + size);
  return true;
}

void align(std::vector<unsigned char>& bytes) {
  while (bytes.size() % 4 != 0) bytes.push_back(0);
}

int add_view(tinygltf::Model& model, const void* data, std::size_t size) {
  std::vector<unsigned char>& bytes = model.buffers[0].data;
  align(bytes);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bytes.size();
  view.byteLength = size;
  const auto* begin = static_cast<const unsigned char*>(data);
  bytes.insert(bytes.end(), begin, begin + size);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& model, const void* data, std::size_t count, int type,
                 std::size_t components) {
  tinygltf::Accessor accessor;
  accessor.bufferView = add_view(model, data, count * components * sizeof(float));
  accessor.componentType = kFloat;
  accessor.type = type;
  accessor.count = count;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

// One binary chunk: every buffer appended to the first, the views moved with them.
void merge_buffers(tinygltf::Model& model) {
  if (model.buffers.empty()) model.buffers.emplace_back();
  std::vector<std::size_t> offset(model.buffers.size(), 0);
  for (std::size_t b = 1; b < model.buffers.size(); ++b) {
    std::vector<unsigned char>& bytes = model.buffers[0].data;
    align(bytes);
    offset[b] = bytes.size();
    bytes.insert(bytes.end(), model.buffers[b].data.begin(), model.buffers[b].data.end());
  }
  for (tinygltf::BufferView& view : model.bufferViews) {
    view.byteOffset += offset[static_cast<std::size_t>(view.buffer)];
    view.buffer = 0;
  }
  model.buffers.resize(1);
  model.buffers[0].uri.clear();
}

std::string mime_of(const std::vector<unsigned char>& bytes, const std::string& fallback) {
  if (bytes.size() >= 4 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N')
    return "image/png";
  if (bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8) return "image/jpeg";
  return fallback;
}

void add_clip(tinygltf::Model& model, const WalkClip& clip) {
  tinygltf::Animation animation;
  animation.name = kWalkClipName;
  const std::size_t keys = clip.times.size();
  const int input = add_accessor(model, clip.times.data(), keys, TINYGLTF_TYPE_SCALAR, 1);
  if (keys > 0) {
    model.accessors[static_cast<std::size_t>(input)].minValues = {clip.times.front()};
    model.accessors[static_cast<std::size_t>(input)].maxValues = {clip.times.back()};
  }
  auto channel = [&](int node, const std::vector<float>& values, int type, std::size_t n,
                     const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = add_accessor(model, values.data(), keys, type, n);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(animation.samplers.size()) - 1;
    c.target_node = node;
    c.target_path = path;
    animation.channels.push_back(c);
  };
  std::vector<float> values;
  for (std::size_t i = 0; i < clip.rotated.size(); ++i) {
    values.clear();
    for (std::size_t k = 0; k < keys; ++k) {
      const glm::quat& q = clip.rotations[k * clip.rotated.size() + i];
      values.insert(values.end(), {q.x, q.y, q.z, q.w});  // glTF's order
    }
    channel(clip.rotated[i], values, TINYGLTF_TYPE_VEC4, 4, "rotation");
  }
  for (std::size_t i = 0; i < clip.translated.size(); ++i) {
    values.clear();
    for (std::size_t k = 0; k < keys; ++k) {
      const glm::vec3& t = clip.translations[k * clip.translated.size() + i];
      values.insert(values.end(), {t.x, t.y, t.z});
    }
    channel(clip.translated[i], values, TINYGLTF_TYPE_VEC3, 3, "translation");
  }
  // First, so that viewers which play the first clip (skitter-view among them) play the walk.
  model.animations.insert(model.animations.begin(), animation);
}

}  // namespace

std::vector<std::uint8_t> bake_walk_glb(const std::filesystem::path& source, const WalkClip& clip) {
  tinygltf::TinyGLTF loader;
  RawImages raw;
  loader.SetImageLoader(&keep_image, &raw);
  tinygltf::Model model;
  std::string err;
  std::string warn;
  const std::string name = source.string();
  std::string ext = source.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, name)
                                : loader.LoadASCIIFromFile(&model, &err, &warn, name);
  if (!ok)
    throw std::runtime_error("cannot read " + name + ": " +
                             (err.empty() ? "tinygltf failed" : err));

  merge_buffers(model);
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    tinygltf::Image& image = model.images[i];
    if (image.bufferView >= 0) continue;
    const auto it = raw.find(static_cast<int>(i));
    if (it == raw.end()) continue;
    image.mimeType = mime_of(it->second, image.mimeType);
    image.bufferView = add_view(model, it->second.data(), it->second.size());
    image.uri.clear();
  }
  add_clip(model, clip);
  align(model.buffers[0].data);

  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/false, /*writeBinary=*/true))
    throw std::runtime_error("tinygltf could not write the baked model");
  const std::string bytes = stream.str();
  return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

}  // namespace skitter::rig
