// libFuzzer target for the glTF loader: every input is tried as-is (GLB when it starts with the
// magic, JSON otherwise) and, wrapped in a GLB container, as the JSON chunk. The only acceptable
// outcomes are a Model or an assets::LoadError.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "skitter/assets/gltf_loader.hpp"

namespace {

skitter::assets::LoadLimits fuzz_limits() {
  skitter::assets::LoadLimits limits;
  limits.max_image_side = 1024;  // keep a single run's decode small
  limits.max_image_pixels = std::size_t{1} << 20;
  limits.max_total_image_pixels = std::size_t{1} << 21;
  limits.max_accessor_elements = std::size_t{1} << 20;
  limits.max_total_vertices = std::size_t{1} << 20;
  limits.max_total_indices = std::size_t{1} << 20;
  limits.max_total_keyframes = std::size_t{1} << 20;
  return limits;
}

void try_load(const std::byte* data, std::size_t size, const char* name) {
  try {
    // No base folder: external URIs never touch the file system.
    (void)skitter::assets::load_gltf_from_memory({data, size}, name, {}, fuzz_limits());
  } catch (const skitter::assets::LoadError&) {
  }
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
