#pragma once
// Packs the spider mesh, its skeleton and textures into one binary glTF (.glb) with tinygltf:
// one skinned mesh node plus the joint node hierarchy (bind-pose translations), one skin with the
// rig's inverse bind matrices, one material with base-colour and emissive textures embedded as
// PNG. The bytes depend only on the inputs.

#include <cstdint>
#include <vector>

#include "skitter/anim/spider_config.hpp"
#include "skitter/anim/spider_rig.hpp"
#include "spider_mesh.hpp"

namespace skitter::spider_asset {

std::vector<std::uint8_t> write_spider_glb(const anim::SpiderRig& rig, const SpiderMesh& mesh);

// Builds rig and mesh from the default config with `leg_count` legs and returns the .glb bytes.
// Throws anim::Error for an unsupported leg count.
std::vector<std::uint8_t> generate_spider_glb(int leg_count);

}  // namespace skitter::spider_asset
