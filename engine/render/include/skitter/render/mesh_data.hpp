#pragma once
// Plain input types for renderer resources: meshes, textures and materials. No Vulkan here; a
// loader (skitter::assets) or a generator fills them, Renderer uploads them.

#include <cstdint>
#include <vector>

#include <glm/gtc/type_precision.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "skitter/render/error.hpp"
#include "skitter/render/handle.hpp"

namespace skitter::render {

// One primitive, de-interleaved. Optional attributes are empty or have one entry per position.
struct MeshData {
  std::vector<glm::vec3> positions;  // required, at least one
  std::vector<glm::vec3> normals;    // required, one per position
  std::vector<glm::vec2> uvs;        // optional (0, 0)
  std::vector<glm::vec4> colors;     // optional (1, 1, 1, 1)
  std::vector<glm::u16vec4> joints;  // optional; present = skinned, then weights too
  std::vector<glm::vec4> weights;    // with joints; each sums to 1 (normalised by the loader)
  // Triangle list, counter-clockwise front faces. Empty: non-indexed, vertices 0, 1, 2, ...
  std::vector<std::uint32_t> indices;

  bool is_skinned() const { return !joints.empty(); }
  // Throws render::Error naming the first problem: no positions, a size mismatch, an
  // index out of range, a count that is not a multiple of 3, a non-finite value.
  void validate() const;
};

// Tightly packed RGBA8 rows, top row first; colours are used as stored (no sRGB decode).
struct TextureData {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  // Throws render::Error for a zero or absurd size (> 16384) or a wrong byte count.
  void validate() const;
};

enum class TextureFilter {
  kNearest,    // nearest texel, base level only
  kBilinear,   // linear within the base level
  kTrilinear,  // linear within and between mip levels
};

// Where the light sum of lighting.hpp is evaluated: per pixel (Phong) or per vertex and
// interpolated (Gouraud). The sun's shadow is applied per pixel in both.
enum class Shading : std::uint8_t { kPhong, kGouraud };

struct MaterialDesc {
  glm::vec4 base_color_factor{1.0f};
  TextureHandle base_color_texture{};  // invalid: plain white
  TextureFilter filter = TextureFilter::kTrilinear;
  bool double_sided = false;       // no back-face culling; back faces lit with the flipped normal
  glm::vec3 specular_color{0.2f};  // Blinn-Phong Ks; zero leaves the specular term out
  float shininess = 32.0f;         // Blinn-Phong exponent, > 0
  Shading shading = Shading::kPhong;
  // Whether instances with this material are drawn into the sun's shadow map. Every material
  // receives shadows; leave this off for ground that nothing lies under (cheaper, and a tighter
  // shadow map for what does cast).
  bool casts_shadows = true;
  // Materials are drawn in increasing draw_order (within one order the renderer groups draws by
  // pipeline). Give a large surface that the rest stands on, such as terrain, a later order: the
  // depth test then rejects the parts of it that others hide before they are shaded, and on a CPU
  // device a hidden pixel shaded costs as much as a visible one. Where two surfaces meet at equal
  // depth, the one drawn last is the one seen.
  int draw_order = 0;

  // Throws render::Error for non-finite or negative factors or shininess <= 0.
  void validate() const;
};

}  // namespace skitter::render
