#pragma once
/// @file
/// Everything in skitter::rig: binding a skinned glTF model's joints to a creature (the body
/// joint and the leg chains, found from the bind pose or named by glob patterns) and the creature
/// it walks as. Link `skitter::rig` (it brings skitter::anim and skitter::assets).

#include "skitter/rig/glob.hpp"
#include "skitter/rig/rig_bind_error.hpp"
#include "skitter/rig/rig_binding.hpp"
#include "skitter/rig/rig_creature.hpp"

/// Rig binding: which joints of a rigged model are the creature's body and legs.
namespace skitter::rig {}
