#pragma once
// glTF 2.0 loading (.gltf with external or data-URI buffers and images, and .glb) into an
// assets::Model. Every index, accessor range, component type and count is validated before use;
// a bad file gives exactly one LoadError, never a crash, hang, unbounded allocation or a read
// outside the model's folder.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "skitter/assets/error.hpp"
#include "skitter/assets/model.hpp"

namespace skitter::assets {

// what() is "FILE: /json/pointer: reason", e.g.
//   "broken.gltf: /accessors/3: byteOffset 64 + 10 elements of 12 bytes runs past bufferView
//   length 96". Whole-file problems (GLB container, JSON syntax) use the pointer "/".
class LoadError : public Error {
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

// --- Limits ----------------------------------------------------------------------------------
// What one model may cost, so that no file can exhaust memory or time (README, "Limits and failure
// modes"). The real models in the shared test data use under 1% of each. Exceeding one is a
// LoadError naming the object that went over and the limit.

// Bytes of the .gltf/.glb and of each external buffer or image file (checked before reading).
inline constexpr std::size_t kMaxFileBytes = std::size_t{256} << 20;
// Bytes of all buffers (their byteLength) and all image files or data URIs of one model together.
inline constexpr std::size_t kMaxTotalDataBytes = std::size_t{256} << 20;
// Nesting of JSON arrays and objects, and JSON values in all (a parse tree costs ~50x the text).
inline constexpr int kMaxJsonDepth = 64;
inline constexpr std::size_t kMaxJsonValues = std::size_t{1} << 21;
// Decoded images, checked from the PNG/JPEG header before anything is decoded (4 bytes a pixel).
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::size_t kMaxImagePixels = std::size_t{1} << 26;       // 8192 x 8192
inline constexpr std::size_t kMaxTotalImagePixels = std::size_t{1} << 27;  // all images together
// Objects: each top-level array (nodes, meshes, accessors, bufferViews, buffers, materials,
// textures, images, samplers, skins, animations, scenes, cameras), and in all over the file the
// mesh primitives, skin joints, animation channels and animation samplers.
inline constexpr std::size_t kMaxObjects = std::size_t{1} << 16;
// Elements the conversion creates, in all over the model: accessors may be shared, so these
// bound what a small file can make the loader allocate.
inline constexpr std::size_t kMaxAccessorElements = std::size_t{1} << 24;  // one without data
inline constexpr std::size_t kMaxTotalVertices = std::size_t{1} << 22;
inline constexpr std::size_t kMaxTotalIndices = std::size_t{1} << 24;
inline constexpr std::size_t kMaxTotalKeyframes = std::size_t{1} << 22;

// The limits one load runs under; tests and the fuzzer lower them.
struct LoadLimits {
  std::size_t max_file_bytes = kMaxFileBytes;
  std::size_t max_total_data_bytes = kMaxTotalDataBytes;
  int max_json_depth = kMaxJsonDepth;
  std::size_t max_json_values = kMaxJsonValues;
  int max_image_side = kMaxImageSide;
  std::size_t max_image_pixels = kMaxImagePixels;
  std::size_t max_total_image_pixels = kMaxTotalImagePixels;
  std::size_t max_objects = kMaxObjects;
  std::size_t max_accessor_elements = kMaxAccessorElements;
  std::size_t max_total_vertices = kMaxTotalVertices;
  std::size_t max_total_indices = kMaxTotalIndices;
  std::size_t max_total_keyframes = kMaxTotalKeyframes;
};

// Loads a .gltf or .glb (chosen by content: a GLB starts with the magic "glTF").
// External files: a uri is percent-decoded and resolved (".." and symlinks) against the file's
// folder and must stay inside it, checked before anything is opened or stat'ed; absolute paths
// and schemes other than data: are refused. Every object index must be an exact non-negative
// integer below the count of what it names. Throws LoadError, and only LoadError.
Model load_gltf(const std::filesystem::path& path, const LoadLimits& limits = {});

// Same from bytes in memory. `name_for_errors` starts every error message; relative URIs resolve
// against `base_dir` only (never the current directory); with an empty `base_dir` every external
// uri is refused. Throws LoadError.
Model load_gltf_from_memory(std::span<const std::byte> bytes, std::string_view name_for_errors,
                            const std::filesystem::path& base_dir, const LoadLimits& limits = {});

}  // namespace skitter::assets
