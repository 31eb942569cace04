#include "skitter/render/mesh_data.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "skitter/render/error.hpp"

namespace skitter::render {
namespace {

template <class Vec>
bool all_finite(const std::vector<Vec>& values) {
  for (const Vec& v : values) {
    for (int i = 0; i < Vec::length(); ++i) {
      if (!std::isfinite(float(v[i]))) return false;
    }
  }
  return true;
}

template <class T>
void check_size(const std::vector<T>& values, std::size_t expected, const char* name,
                bool optional) {
  if ((optional && values.empty()) || values.size() == expected) return;
  throw Error(std::string("MeshData: ") + name + " has " + std::to_string(values.size()) +
              " entries, expected " + std::to_string(expected) + (optional ? " or none" : ""));
}

}  // namespace

void MeshData::validate() const {
  if (positions.empty()) throw Error("MeshData: no positions");
  const std::size_t n = positions.size();
  if (n > (1u << 28)) throw Error("MeshData: more than 2^28 vertices");
  check_size(normals, n, "normals", false);
  check_size(uvs, n, "uvs", true);
  check_size(colors, n, "colors", true);
  check_size(joints, n, "joints", true);
  check_size(weights, n, "weights", joints.empty());
  if (!joints.empty() && weights.empty()) throw Error("MeshData: joints without weights");
  if (!all_finite(positions)) throw Error("MeshData: non-finite position");
  if (!all_finite(normals)) throw Error("MeshData: non-finite normal");
  if (!all_finite(uvs)) throw Error("MeshData: non-finite uv");
  if (!all_finite(colors)) throw Error("MeshData: non-finite colour");
  if (!all_finite(weights)) throw Error("MeshData: non-finite weight");
  const std::size_t count = indices.empty() ? n : indices.size();
  if (count % 3 != 0) {
    throw Error("MeshData: " + std::to_string(count) +
                (indices.empty() ? " vertices" : " indices") + " is not a multiple of 3");
  }
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= n) {
      throw Error("MeshData: index " + std::to_string(i) + " = " + std::to_string(indices[i]) +
                  " is out of range (" + std::to_string(n) + " vertices)");
    }
  }
}

void TextureData::validate() const {
  if (width == 0 || height == 0 || width > 16384 || height > 16384) {
    throw Error("TextureData: size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1..16384");
  }
  if (rgba.size() != std::size_t(width) * height * 4) {
    throw Error(
        "TextureData: " + std::to_string(rgba.size()) +
        " bytes, expected width * height * 4 = " + std::to_string(std::size_t(width) * height * 4));
  }
}

void MaterialDesc::validate() const {
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(base_color_factor[i]) || base_color_factor[i] < 0.0f) {
      throw Error("MaterialDesc: base_color_factor must be finite and >= 0");
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(specular_color[i]) || specular_color[i] < 0.0f) {
      throw Error("MaterialDesc: specular_color must be finite and >= 0");
    }
  }
  if (!std::isfinite(shininess) || !(shininess > 0.0f)) {
    throw Error("MaterialDesc: shininess must be finite and > 0");
  }
}

}  // namespace skitter::render
