#pragma once
// glTF 2.0 loading (.gltf with external or data-URI buffers and images, and .glb) into an
// assets::Model. Every index, accessor range, component type and count is validated before use;
// a bad file gives exactly one LoadError, never a crash, hang or unbounded allocation.

#include <cstddef>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "skitter/assets/model.hpp"

namespace skitter::assets {

// what() is "FILE: /json/pointer: reason", e.g.
//   "broken.gltf: /accessors/3: byteOffset 64 + 10 elements of 12 bytes runs past bufferView
//   length 96". Whole-file problems (GLB container, JSON syntax) use the pointer "/".
class LoadError : public std::runtime_error {
 public:
  LoadError(std::string file, std::string json_pointer, std::string reason);

  const std::string& file() const { return file_; }
  const std::string& json_pointer() const { return json_pointer_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string json_pointer_;
  std::string reason_;
};

// Limits that bound memory and time on hostile input. The defaults fit any real asset.
struct LoadLimits {
  std::size_t max_file_bytes = std::size_t{1} << 30;  // the .gltf/.glb and each external file
  int max_json_depth = 64;                            // nesting of arrays and objects
  int max_image_side = 16384;                         // pixels per side of a decoded image
  std::size_t max_accessor_elements = std::size_t{1} << 24;  // accessors without a bufferView
};

// Loads a .gltf or .glb (chosen by content: a GLB starts with the magic "glTF").
// Relative URIs resolve against the file's folder. Throws LoadError.
Model load_gltf(const std::filesystem::path& path, const LoadLimits& limits = {});

// Same from bytes in memory. `name_for_errors` starts every error message; relative URIs resolve
// against `base_dir` only (never the current directory). Throws LoadError.
Model load_gltf_from_memory(std::span<const std::byte> bytes, std::string_view name_for_errors,
                            const std::filesystem::path& base_dir, const LoadLimits& limits = {});

}  // namespace skitter::assets
