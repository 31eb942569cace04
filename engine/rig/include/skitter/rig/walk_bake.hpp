#pragma once
/// @file
/// Baking: the retargeted walk as a glTF animation clip, written into a copy of the source model.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "skitter/rig/retarget.hpp"

namespace skitter::rig {

/// The name of the baked clip.
inline constexpr const char* kWalkClipName = "skitter_walk";

/// The retargeted pose of every node a Retargeter drives, one key per recorded step.
struct WalkClip {
  std::vector<int> rotated;             ///< Retargeter::rotated_nodes()
  std::vector<int> translated;          ///< Retargeter::translated_nodes()
  std::vector<float> times;             ///< seconds, increasing
  std::vector<glm::quat> rotations;     ///< key-major: key * rotated.size() + node
  std::vector<glm::vec3> translations;  ///< key-major: key * translated.size() + node

  explicit WalkClip(const Retargeter& retargeter, std::size_t keys = 0);
  /// Appends the retargeter's current pose at `time` (greater than the last key's). Rotations
  /// keep the sign of the previous key, so linear interpolation turns the short way.
  void record(const Retargeter& retargeter, float time);
};

/// The glTF or GLB file at `source`, every part of it kept as the file has it (scenes, nodes,
/// meshes, skins, materials, textures, samplers, extensions and its own animations), with `clip`
/// inserted as the first animation, named kWalkClipName: one LINEAR sampler per animated node
/// and path, inputs shared (min/max set). Buffers are merged into the GLB's one binary chunk and
/// images given by URI are embedded, so the result stands alone. Returns the GLB's bytes; throws
/// std::runtime_error "cannot read SOURCE: reason" when tinygltf cannot load the source.
std::vector<std::uint8_t> bake_walk_glb(const std::filesystem::path& source, const WalkClip& clip);

}  // namespace skitter::rig
