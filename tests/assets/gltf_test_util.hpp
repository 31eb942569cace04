#pragma once
// Helpers for the assets tests: build small glTF documents in memory with data-URI buffers.
// The JSON of nodes, meshes, skins and animations is written by hand in each test; only the
// binary accessors are assembled here.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "skitter/assets/gltf_loader.hpp"

namespace skitter::assets::test {

inline std::string base64(const std::vector<std::uint8_t>& data) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == data.size()) {
    const std::uint32_t v = data[i] << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == data.size()) {
    const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

constexpr int kByte = 5120, kUbyte = 5121, kShort = 5122, kUshort = 5123, kUint = 5125,
              kFloat = 5126;

// Collects accessors in one buffer; json() wraps them around hand-written top-level members.
class GltfBuilder {
 public:
  template <class T>
  int add(const std::vector<T>& values, int component_type, const std::string& type,
          bool normalized = false, std::size_t count_override = 0) {
    while (bytes_.size() % 4 != 0) bytes_.push_back(0);
    const std::size_t offset = bytes_.size();
    const std::size_t size = values.size() * sizeof(T);
    bytes_.resize(offset + size);
    if (size > 0) std::memcpy(bytes_.data() + offset, values.data(), size);
    const int components = type == "SCALAR" ? 1
                           : type == "VEC2" ? 2
                           : type == "VEC3" ? 3
                           : type == "VEC4" ? 4
                                            : 16;
    const std::size_t count =
        count_override != 0 ? count_override : values.size() / static_cast<std::size_t>(components);
    const int index = static_cast<int>(accessors_.size());
    views_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                     ",\"byteLength\":" + std::to_string(size) + "}");
    accessors_.push_back("{\"bufferView\":" + std::to_string(index) +
                         ",\"componentType\":" + std::to_string(component_type) +
                         (normalized ? ",\"normalized\":true" : "") +
                         ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"}");
    return index;
  }

  // `members` are the remaining top-level members, e.g. "\"nodes\":[...],\"meshes\":[...]".
  std::string json(const std::string& members) const {
    std::string doc = "{\"asset\":{\"version\":\"2.0\"}";
    if (!bytes_.empty()) {
      doc += ",\"buffers\":[{\"byteLength\":" + std::to_string(bytes_.size()) +
             ",\"uri\":\"data:application/octet-stream;base64," + base64(bytes_) + "\"}]";
      doc += ",\"bufferViews\":[" + join(views_) + "]";
      doc += ",\"accessors\":[" + join(accessors_) + "]";
    }
    if (!members.empty()) doc += "," + members;
    return doc + "}";
  }

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  static std::string join(const std::vector<std::string>& parts) {
    std::string out;
    for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "," : "") + parts[i];
    return out;
  }
  std::vector<std::uint8_t> bytes_;
  std::vector<std::string> views_;
  std::vector<std::string> accessors_;
};

inline std::span<const std::byte> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

inline Model load_text(const std::string& json, const std::string& name = "test.gltf") {
  return load_gltf_from_memory(as_bytes(json), name, {});
}

// A GLB container around `json` (padded with spaces) and `bin` (padded with zeros).
inline std::string make_glb(std::string json, std::vector<std::uint8_t> bin) {
  while (json.size() % 4 != 0) json += ' ';
  while (bin.size() % 4 != 0) bin.push_back(0);
  std::string out;
  const auto u32 = [&out](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  const std::uint32_t total =
      static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size()));
  u32(0x46546C67);
  u32(2);
  u32(total);
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534A);
  out += json;
  if (!bin.empty()) {
    u32(static_cast<std::uint32_t>(bin.size()));
    u32(0x004E4942);
    out.append(reinterpret_cast<const char*>(bin.data()), bin.size());
  }
  return out;
}

// The first 33 bytes of a PNG (signature and IHDR, RGBA, zero CRC) declaring width x height: enough
// for a header check, nothing to decode.
inline std::vector<std::uint8_t> png_header(std::uint32_t width, std::uint32_t height) {
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                   0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  for (const std::uint32_t v : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8)
      png.push_back(static_cast<std::uint8_t>(v >> shift));
  png.insert(png.end(), {8, 6, 0, 0, 0, 0, 0, 0, 0});
  return png;
}

// A fresh, empty folder under the system temp folder, named after the running test.
inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("skitter_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string shared_models_dir() {
  return std::string(SKITTER_SHARED_DIR) + "/testdata/models";
}

}  // namespace skitter::assets::test
