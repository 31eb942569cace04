#pragma once
/// @file
/// The creature a bound rig walks as: its legs from the bind pose, and every other setting of the
/// built-in spider scaled to its size.
///
/// Size rule: scale = leg_length_mean / kBuiltInLegLength (the built-in spider's leg reach,
/// 0.76 m). Every length of the spider's step and gait settings (step threshold and height, cast
/// distances, rest tolerance) and every speed (walk, run, speed_for_half_duration, rest_speed) is
/// multiplied by it; times, frequencies, fractions and the turn rate are kept. The creature is
/// then the spider's walk played geometrically similar at its own size: a 5 cm spider takes
/// 5/76 as long steps at 5/76 of the speed, with the same step timing.

#include <filesystem>
#include <optional>
#include <string>

#include "skitter/anim/creature.hpp"
#include "skitter/anim/spider_config.hpp"
#include "skitter/assets/model.hpp"
#include "skitter/rig/rig_binding.hpp"

namespace skitter::rig {

/// Reach of one leg of default_spider_config() (0.08 + 0.30 + 0.38 m).
inline constexpr float kBuiltInLegLength = 0.76f;

/// leg_length_mean / kBuiltInLegLength.
float size_scale(const BoundRig& rig);

/// The derived config: the bound legs, rest height, body radius (the farthest hip from the body
/// origin, at least a quarter of the mean leg length), and the built-in spider's settings scaled
/// by size_scale(). Throws RigBindError (naming the model) when the result does not validate.
anim::SpiderConfig derive_config(const BoundRig& rig);

/// A bound model and the creature that walks it.
struct RigCreature {
  BoundRig rig;
  anim::CreatureHandle creature;
};

/// The glTF model a creature file's `rig.model` names, relative to the creature file's folder
/// (an absolute path as given); nullopt when the file names none. Throws anim::CreatureFileError
/// for a file that cannot be read or parsed, or whose `rig.model` is not a string.
std::optional<std::filesystem::path> model_named_in(const std::filesystem::path& creature_file);

/// Binds `model` and builds its creature. With a creature file, its `rig` section names the body
/// and leg joints (rig_binding.hpp), and every other key the file gives wins over the derived
/// value (the file is applied to the derived creature as a JSON merge patch, RFC 7386: objects
/// merge key by key, arrays such as `legs` are replaced whole). Throws RigBindError, or
/// anim::CreatureFileError for a creature file that cannot be used.
RigCreature bind_creature(const assets::Model& model,
                          const std::optional<std::filesystem::path>& creature_file = {});

}  // namespace skitter::rig
