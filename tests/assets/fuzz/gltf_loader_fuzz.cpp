// libFuzzer target for the whole path a user's glTF takes, short of the GPU: every input is tried
// as-is (GLB when it starts with the magic, JSON otherwise) and, wrapped in a GLB container, as
// the JSON chunk. Each model that loads then goes through the glTF bridge's device-free conversion
// (skitter/model/model_upload.hpp), animation sampling, global transforms, the bridge's pose
// instances, joint matrices, CPU skinning and bounds. The only acceptable outcomes are a Model or
// an assets::LoadError, then a ModelUpload or a model::ModelUploadError; anything else (another
// exception, a broken invariant, a sanitizer report) is a finding.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "skitter/assets/animation_sampling.hpp"
#include "skitter/assets/bounds.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/assets/scene_pose.hpp"
#include "skitter/assets/skinning.hpp"
#include "skitter/model/model_upload.hpp"
#include "skitter/model/pose_instances.hpp"

namespace {

namespace assets = skitter::assets;
namespace model = skitter::model;

assets::LoadLimits fuzz_limits() {
  assets::LoadLimits limits;
  limits.max_image_side = 1024;  // keep a single run's decode small
  limits.max_image_pixels = std::size_t{1} << 20;
  limits.max_total_image_pixels = std::size_t{1} << 21;
  limits.max_accessor_elements = std::size_t{1} << 20;
  limits.max_total_vertices = std::size_t{1} << 20;
  limits.max_total_indices = std::size_t{1} << 20;
  limits.max_total_keyframes = std::size_t{1} << 20;
  return limits;
}

// Stops the run loudly: libFuzzer saves the input as a crash.
void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
  }
}

// What the renderer would be handed: every index in range, every input accepted by its checks.
void check_upload(const assets::Model& model, const model::ModelUpload& upload) {
  for (const skitter::render::MeshData& mesh : upload.meshes) mesh.validate();
  for (const model::TextureUpload& texture : upload.textures) {
    texture.data.validate();
    require(texture.image >= 0 && static_cast<std::size_t>(texture.image) < model.images.size(),
            "texture upload names an image");
  }
  require(upload.materials.size() == model.materials.size(), "one material upload per material");
  for (const model::MaterialUpload& material : upload.materials) {
    material.desc.validate();
    require(material.base_color_texture >= -1 &&
                material.base_color_texture < static_cast<int>(upload.textures.size()),
            "material texture in range");
  }
  for (const model::DrawUpload& draw : upload.draws) {
    require(draw.mesh >= 0 && static_cast<std::size_t>(draw.mesh) < upload.meshes.size(),
            "draw mesh in range");
    require(draw.material >= -1 && draw.material < static_cast<int>(upload.materials.size()),
            "draw material in range");
    require(draw.node >= 0 && static_cast<std::size_t>(draw.node) < model.nodes.size(),
            "draw node in range");
    const auto& mesh = upload.meshes[static_cast<std::size_t>(draw.mesh)];
    require((draw.skin >= 0) == mesh.is_skinned(), "skinned draws have skinned meshes");
    if (draw.skin >= 0) {
      require(static_cast<std::size_t>(draw.skin) < model.skins.size(), "draw skin in range");
      require(draw.joints_used <= model.skins[static_cast<std::size_t>(draw.skin)].joints.size(),
              "skinned mesh reads only its skin's joints");
    }
  }
  require(upload.rest_globals.size() == (model.default_scene >= 0 ? model.nodes.size() : 0),
          "rest pose has one global per node");
}

// One pose through the bridge and the assets functions the tools run on it.
void check_pose(const assets::Model& model, const model::ModelUpload& upload,
                const assets::Pose& pose, model::PoseInstances& instances) {
  if (model.default_scene < 0) return;
  const std::vector<glm::mat4> globals =
      assets::compute_global_transforms(model, model.default_scene, pose);
  model::pose_instances(model, upload, globals, glm::mat4(1.0f), instances);
  require(instances.instances.size() == upload.draws.size(), "one instance per draw");
  // CPU skinning is the costly part: a bounded number of vertices per input.
  std::size_t skin_budget = std::size_t{1} << 15;
  std::vector<glm::vec3> positions, normals;
  for (const model::DrawInstance& instance : instances.instances) {
    require(instance.draw < upload.draws.size(), "instance draw in range");
    require(instance.joint_offset + instance.joint_count <= instances.joints.size(),
            "instance joints in range");
    const model::DrawUpload& draw = upload.draws[instance.draw];
    if (draw.skin < 0) continue;
    require(instance.joint_count >= draw.joints_used, "instance has every joint its mesh reads");
    const auto& mesh = upload.meshes[static_cast<std::size_t>(draw.mesh)];
    if (mesh.positions.size() > skin_budget) continue;
    skin_budget -= mesh.positions.size();
    assets::Primitive primitive;  // the converted mesh as an assets primitive, normals included
    primitive.positions = mesh.positions;
    primitive.normals = mesh.normals;
    primitive.joints = mesh.joints;
    primitive.weights = mesh.weights;
    positions.resize(mesh.positions.size());
    normals.resize(mesh.positions.size());
    assets::skin_vertices_cpu(primitive, instances.joints_of(instance), positions, normals);
  }
  (void)assets::compute_bounds(model, model.default_scene, globals);
  // The same draws driven by an outside rig with the skin's joint count.
  std::size_t joints = 0;
  for (const model::DrawUpload& draw : upload.draws) joints = std::max(joints, draw.joints_used);
  const std::vector<glm::mat4> rig(joints, glm::mat4(1.0f));
  model::pose_instances_with_joints(upload, rig, glm::mat4(1.0f), instances);
}

void exercise(const assets::Model& model) {
  model::ModelUpload upload;
  try {
    upload = model::convert_model(model);
  } catch (const model::ModelUploadError&) {
    return;
  }
  check_upload(model, upload);
  model::PoseInstances instances;
  assets::Pose pose = assets::make_rest_pose(model);
  check_pose(model, upload, pose, instances);
  // Bounds skin every vertex on the CPU for each pose: big models get the rest pose only, so one
  // input stays well under a second.
  std::size_t vertices = 0;
  for (const auto& mesh : upload.meshes) vertices += mesh.positions.size();
  const std::size_t animations =
      vertices > (std::size_t{1} << 16) ? 0 : std::min<std::size_t>(model.animations.size(), 4);
  for (std::size_t a = 0; a < animations; ++a) {
    const assets::Animation& animation = model.animations[a];
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const float t : {animation.start_time - 1.0f, animation.start_time,
                          0.5f * (animation.start_time + animation.end_time), animation.end_time,
                          animation.end_time + 1.0f, nan}) {
      pose = assets::make_rest_pose(model);
      assets::sample_animation(model, static_cast<int>(a), t, pose);
      check_pose(model, upload, pose, instances);
    }
  }
}

void try_load(const std::byte* data, std::size_t size, const char* name) {
  assets::Model model;
  try {
    // No base folder: external URIs never touch the file system.
    model = assets::load_gltf_from_memory({data, size}, name, {}, fuzz_limits());
  } catch (const assets::LoadError&) {
    return;
  }
  exercise(model);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto* bytes = reinterpret_cast<const std::byte*>(data);
  try_load(bytes, size, "fuzz.gltf");
  if (size > (1u << 20)) return 0;
  // Wrap the same bytes as the JSON chunk of a GLB with an empty BIN chunk.
  std::string glb(20, '\0');
  const std::uint32_t padded = static_cast<std::uint32_t>((size + 3) / 4 * 4);
  const std::uint32_t header[5] = {0x46546C67u, 2u, 20u + padded + 8u + 4u, padded, 0x4E4F534Au};
  std::memcpy(glb.data(), header, sizeof(header));
  glb.append(reinterpret_cast<const char*>(data), size);
  glb.append(padded - size, ' ');
  const std::uint32_t bin[3] = {4u, 0x004E4942u, 0u};
  glb.append(reinterpret_cast<const char*>(bin), sizeof(bin));
  try_load(reinterpret_cast<const std::byte*>(glb.data()), glb.size(), "fuzz.glb");
  return 0;
}
