#pragma once
// The spider's procedural textures, painted in code so the asset is reproducible byte for byte:
// a 256 x 256 RGB base-colour atlas (dark panelled metal body with an orange spine stripe,
// lighter grooved legs, a dark head with glowing red eyes) and a matching emissive map that is
// black except for the eyes. Regions follow spider_mesh.hpp's atlas.

#include <cstdint>
#include <vector>

namespace skitter::spider_asset {

inline constexpr int kTextureSize = 256;

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // row 0 is the top (glTF's v = 0)
};

RgbImage paint_base_colour();
RgbImage paint_emissive();

// PNG bytes of an image (stb_image_write, deterministic).
std::vector<std::uint8_t> encode_png(const RgbImage& image);

}  // namespace skitter::spider_asset
