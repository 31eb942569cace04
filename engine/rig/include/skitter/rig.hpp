#pragma once
/// @file
/// Everything in skitter::rig: binding a skinned glTF model's joints to a creature (the body
/// joint and the leg chains, found from the bind pose or named by glob patterns) the creature
/// it walks as, retargeting its solved pose onto the model's joints and baking the walk into a
/// glTF clip. Link `skitter::rig` (it brings skitter::anim and skitter::assets).

#include "skitter/rig/foot_vertex.hpp"
#include "skitter/rig/glob.hpp"
#include "skitter/rig/retarget.hpp"
#include "skitter/rig/rig_bind_error.hpp"
#include "skitter/rig/rig_binding.hpp"
#include "skitter/rig/rig_creature.hpp"
#include "skitter/rig/walk_bake.hpp"

/// Rig binding: which joints of a rigged model are the creature's body and legs.
namespace skitter::rig {}
