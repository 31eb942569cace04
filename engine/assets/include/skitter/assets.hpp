#pragma once
/// @file
/// Everything in skitter::assets: glTF 2.0 loading into plain engine types, scene poses, animation
/// sampling, joint matrices and CPU reference skinning, bounds. Link `skitter::assets`; it needs no
/// Vulkan and no window.

#include "skitter/assets/animation_sampling.hpp"
#include "skitter/assets/bounds.hpp"
#include "skitter/assets/error.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/assets/model.hpp"
#include "skitter/assets/scene_pose.hpp"
#include "skitter/assets/skinning.hpp"

/// glTF assets: models, skins, animations, loaded and checked.
namespace skitter::assets {}
