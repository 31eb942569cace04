#pragma once
// Checks on a glTF's JSON document that must run before tinygltf parses it: tinygltf reads every
// index into `int` (4294967296 becomes 0, -2 and 0.5 silently mean "none") and builds all objects
// however many there are, so both the indices and the object counts are checked here, on the
// parse tree, where the values are still as written.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "skitter/assets/gltf_loader.hpp"

namespace skitter::assets::detail {

// A JSON value for an error message: as JSON text, ASCII only, at most ~40 characters.
std::string quoted_json(const nlohmann::json& value);

// Counts of top-level arrays and, in all, primitives, joints, animation channels and samplers,
// against limits.max_objects. Throws LoadError naming the array that goes over.
void check_object_counts(const nlohmann::json& doc, const std::string& file,
                         const LoadLimits& limits);

// Every object index in the core glTF 2.0 schema (scene, node, mesh, skin, accessor, bufferView,
// buffer, image, texture, sampler, material and animation references) must be an exact integer
// in [0, count); the enum-like integers tinygltf also reads into `int` (componentType, mode,
// texCoord, target, filters, wraps) must fit. Throws LoadError naming the value as written.
void check_indices(const nlohmann::json& doc, const std::string& file);

}  // namespace skitter::assets::detail
