#include "skitter/assets/gltf_loader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <stb_image.h>
#include <tiny_gltf.h>

#include "gltf_json_checks.hpp"
#include "skitter/assets/scene_pose.hpp"
#include "skitter/core/quote.hpp"
#include "uri_resolver.hpp"

namespace skitter::assets {

LoadError::LoadError(std::string file, std::string json_pointer, std::string reason)
    : Error(file + ": " + json_pointer + ": " + reason),
      file_(std::move(file)),
      json_pointer_(std::move(json_pointer)),
      reason_(std::move(reason)) {}

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;

std::string ptr(std::string_view array, std::size_t index) {
  return "/" + std::string(array) + "/" + std::to_string(index);
}

struct Context {
  std::string file;
  detail::ModelFolder folder;
  LoadLimits limits;

  [[noreturn]] void fail(const std::string& pointer, const std::string& reason) const {
    throw LoadError(file, pointer, reason);
  }
};

std::uint32_t read_u32(const std::byte* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);  // GLB is little-endian, as is every machine we build for
  return v;
}

// --- Container: GLB header and chunks, checked before tinygltf sees anything ------------------

struct Container {
  std::string_view json;
  std::size_t bin_size = 0;
  bool has_bin = false;
  bool is_glb = false;
};

Container split_container(std::span<const std::byte> bytes, const Context& ctx) {
  Container c;
  if (bytes.size() >= 4 && read_u32(bytes.data()) == kGlbMagic) {
    c.is_glb = true;
    if (bytes.size() < 20)
      ctx.fail("/", "truncated GLB: " + std::to_string(bytes.size()) +
                        " bytes, the header and first chunk header need 20");
    const std::uint32_t version = read_u32(bytes.data() + 4);
    const std::uint32_t length = read_u32(bytes.data() + 8);
    if (version != 2) ctx.fail("/", "unsupported GLB version " + std::to_string(version));
    if (length > bytes.size())
      ctx.fail("/", "truncated GLB: the header says " + std::to_string(length) +
                        " bytes but the file has " + std::to_string(bytes.size()));
    if (length < 20) ctx.fail("/", "GLB length " + std::to_string(length) + " is too small");
    const std::uint32_t json_length = read_u32(bytes.data() + 12);
    const std::uint32_t json_type = read_u32(bytes.data() + 16);
    if (json_type != kChunkJson) ctx.fail("/", "the first GLB chunk is not JSON");
    if (std::uint64_t{20} + json_length > length)
      ctx.fail("/", "GLB JSON chunk length " + std::to_string(json_length) +
                        " runs past the end of the file (" + std::to_string(length) + " bytes)");
    if (json_length == 0 || json_length % 4 != 0)
      ctx.fail("/", "GLB JSON chunk length " + std::to_string(json_length) +
                        " is not a positive multiple of 4");
    c.json = std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, json_length);
    const std::uint64_t bin_header = std::uint64_t{20} + json_length;
    if (bin_header < length) {
      if (bin_header + 8 > length) ctx.fail("/", "truncated GLB: incomplete BIN chunk header");
      const std::uint32_t bin_length = read_u32(bytes.data() + bin_header);
      const std::uint32_t bin_type = read_u32(bytes.data() + bin_header + 4);
      if (bin_type != kChunkBin) ctx.fail("/", "the second GLB chunk is not BIN");
      if (bin_header + 8 + bin_length > length)
        ctx.fail("/", "GLB BIN chunk length " + std::to_string(bin_length) +
                          " runs past the end of the file (" + std::to_string(length) + " bytes)");
      c.has_bin = bin_length > 0;
      c.bin_size = bin_length;
    }
  } else {
    c.json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  return c;
}

// tinygltf converts `extras` and `extensions` recursively: bound the nesting before it runs. The
// values are bounded too, before any parse tree is built: each costs ~50 bytes or more there, in
// ours and again in tinygltf's. A value starts at '[' or '{' or follows a ',' (or is the first).
void check_json_structure(std::string_view json, const Context& ctx) {
  std::size_t values = 1;
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (const char ch : json) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (ch == '\\') {
        escaped = true;
      } else if (ch == '"') {
        in_string = false;
      }
      continue;
    }
    if (ch == '"') {
      in_string = true;
    } else if (ch == ',' || ch == '[' || ch == '{') {
      if (++values > ctx.limits.max_json_values)
        ctx.fail("/", "the JSON has more than " + std::to_string(ctx.limits.max_json_values) +
                          " values");
      if (ch == ',') continue;
      if (++depth > ctx.limits.max_json_depth)
        ctx.fail("/",
                 "JSON nests deeper than " + std::to_string(ctx.limits.max_json_depth) + " levels");
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
}

// --- URIs: data URIs and external files, checked with JSON pointers before tinygltf loads them --

bool is_data_uri(std::string_view uri) {
  return uri.rfind("data:", 0) == 0;
}

// Decoded size of a base64 data URI, or an error reason.
bool data_uri_size(std::string_view uri, std::size_t& out_size, std::string& reason) {
  const std::size_t marker = uri.find(";base64,");
  const std::size_t comma = uri.find(',');
  if (marker == std::string_view::npos || comma < marker) {
    reason = "data URI is not base64-encoded";
    return false;
  }
  const std::string_view payload = uri.substr(marker + 8);
  std::size_t padding = 0;
  for (std::size_t i = 0; i < payload.size(); ++i) {
    const char c = payload[i];
    const bool alnum = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (c == '=') {
      ++padding;
      if (padding > 2) {
        reason = "data URI has too much base64 padding";
        return false;
      }
    } else if ((!alnum && c != '+' && c != '/') || padding > 0) {
      reason = "data URI has an invalid base64 character at offset " + std::to_string(i);
      return false;
    }
  }
  if (payload.size() % 4 != 0) {
    reason = "data URI base64 length " + std::to_string(payload.size()) + " is not a multiple of 4";
    return false;
  }
  out_size = payload.size() / 4 * 3 - padding;
  return true;
}

// tinygltf skips top-level members of the wrong JSON type silently; a model must not lose its
// nodes that way, so the shape is checked here.
void precheck_shape(const nlohmann::json& doc, const Context& ctx) {
  const auto asset = doc.find("asset");
  if (asset == doc.end() || !asset->is_object()) ctx.fail("/asset", "asset object is missing");
  for (const char* name :
       {"accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
        "meshes", "nodes", "samplers", "scenes", "skins", "textures"}) {
    const auto it = doc.find(name);
    if (it == doc.end()) continue;
    if (!it->is_array()) ctx.fail(std::string("/") + name, "must be an array");
    for (std::size_t i = 0; i < it->size(); ++i)
      if (!(*it)[i].is_object()) ctx.fail(ptr(name, i), "must be a JSON object");
  }
}

// --- External files: checked here, then read only through tinygltf's file-system callbacks ------

// A file a uri was allowed to name: its resolved path and its size when it was checked.
struct AllowedFile {
  std::filesystem::path path;
  std::size_t size = 0;
};

// The files tinygltf may read, keyed by the name it will ask for (detail::tinygltf_file_name).
struct FsState {
  std::map<std::string, AllowedFile> files;
};

bool regular_file_size(const std::filesystem::path& path, std::size_t& size) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) return false;
  size = static_cast<std::size_t>(bytes);
  return true;
}

// The size of the data a buffer's or image's uri names (a data URI or a file inside the model's
// folder), failing at `where`/uri when it is not a string, malformed, outside the folder, missing
// or over the size limit. An allowed file is recorded in `fs` for the callbacks.
std::size_t checked_uri_size(const nlohmann::json& uri_json, const std::string& where,
                             const char* kind, const Context& ctx, FsState& fs) {
  if (!uri_json.is_string()) ctx.fail(where + "/uri", "uri is not a string");
  const auto& uri = uri_json.get_ref<const std::string&>();
  std::size_t size = 0;
  std::string reason;
  if (is_data_uri(uri)) {
    if (!data_uri_size(uri, size, reason)) ctx.fail(where + "/uri", reason);
    return size;
  }
  std::filesystem::path path;
  if (!ctx.folder.resolve(uri, path, reason))
    ctx.fail(where + "/uri", std::string(kind) + " " + reason);
  const std::string quoted = core::quoted_excerpt(uri, detail::kMaxQuotedUriChars);
  if (!regular_file_size(path, size))
    ctx.fail(where + "/uri",
             std::string("missing ") + kind + ": " + quoted + " is missing or not a regular file");
  if (size > ctx.limits.max_file_bytes)
    ctx.fail(where + "/uri", std::string(kind) + " file " + quoted + " has " +
                                 std::to_string(size) + " bytes, more than the limit of " +
                                 std::to_string(ctx.limits.max_file_bytes) + " per file");
  const auto [it, added] =
      fs.files.try_emplace(detail::tinygltf_file_name(uri), AllowedFile{path, size});
  if (!added && it->second.path != path)
    ctx.fail(where + "/uri", std::string(kind) + " uri " + quoted +
                                 " reads to tinygltf as the same file name as an earlier uri " +
                                 "that names another file (write spaces as %20, '+' as %2B)");
  return size;
}

void precheck_uris(const nlohmann::json& doc, const Container& c, const Context& ctx, FsState& fs) {
  // Buffers by their byteLength (before any file is looked at), images by their file size.
  std::size_t total = 0;
  const auto add_to_total = [&](std::size_t bytes, const std::string& where) {
    total += bytes;  // each is at most max_file_bytes: no overflow
    if (total > ctx.limits.max_total_data_bytes)
      ctx.fail(where, "this brings the buffers and images to " + std::to_string(total) +
                          " bytes, more than the limit of " +
                          std::to_string(ctx.limits.max_total_data_bytes) + " per model");
  };
  if (auto it = doc.find("buffers"); it != doc.end() && it->is_array()) {
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& b = (*it)[i];
      const std::string where = ptr("buffers", i);
      if (!b.is_object()) ctx.fail(where, "buffer is not a JSON object");
      const auto length_it = b.find("byteLength");
      if (length_it == b.end() || !length_it->is_number_integer() || length_it->get<double>() < 1)
        ctx.fail(where + "/byteLength", "byteLength is missing or not a positive integer");
      const auto byte_length = length_it->get<std::uint64_t>();
      if (byte_length > ctx.limits.max_file_bytes)
        ctx.fail(where + "/byteLength",
                 "byteLength " + std::to_string(byte_length) + " is more than the limit of " +
                     std::to_string(ctx.limits.max_file_bytes) + " per file");
      add_to_total(static_cast<std::size_t>(byte_length), where + "/byteLength");
      const auto uri_it = b.find("uri");
      if (uri_it == b.end()) {
        if (!c.is_glb || i != 0) ctx.fail(where, "buffer has no uri (only a GLB's buffer 0 may)");
        if (!c.has_bin) ctx.fail(where, "buffer refers to the GLB BIN chunk but there is none");
        if (byte_length > c.bin_size)
          ctx.fail(where + "/byteLength", "byteLength " + std::to_string(byte_length) +
                                              " exceeds the GLB BIN chunk (" +
                                              std::to_string(c.bin_size) + " bytes)");
        continue;
      }
      const std::size_t size = checked_uri_size(*uri_it, where, "buffer", ctx, fs);
      if (size != byte_length)
        ctx.fail(where + "/byteLength", "byteLength " + std::to_string(byte_length) +
                                            " differs from the data size " + std::to_string(size));
    }
  }
  if (auto it = doc.find("images"); it != doc.end() && it->is_array()) {
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& image = (*it)[i];
      const std::string where = ptr("images", i);
      if (!image.is_object()) ctx.fail(where, "image is not a JSON object");
      const auto uri_it = image.find("uri");
      if (uri_it == image.end()) continue;  // bufferView images are checked after parsing
      add_to_total(checked_uri_size(*uri_it, where, "image", ctx, fs), where + "/uri");
    }
  }
}

// --- tinygltf callbacks: only the allowed files, each at its checked size; image bytes kept raw -

bool fs_file_exists(const std::string& name, void* user) {
  return static_cast<const FsState*>(user)->files.count(name) > 0;
}

std::string fs_expand(const std::string& path, void*) {
  return path;
}

// Reads exactly `expected` bytes of a regular file. The path has no symlinks left (it was
// resolved), so O_NOFOLLOW only refuses one swapped in since; O_NONBLOCK keeps a FIFO swapped in
// from blocking the open.
bool read_exactly(const std::filesystem::path& path, std::size_t expected,
                  std::vector<unsigned char>& out) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return false;
  struct stat st {};
  bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
            static_cast<std::uintmax_t>(st.st_size) == expected;
  if (ok) {
    out.resize(expected);
    std::size_t done = 0;
    while (ok && done < expected) {
      const ssize_t n = ::read(fd, out.data() + done, expected - done);
      if (n > 0) {
        done += static_cast<std::size_t>(n);
      } else if (!(n < 0 && errno == EINTR)) {
        ok = false;
      }
    }
  }
  ::close(fd);
  return ok;
}

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& name,
             void* user) {
  const auto* fs = static_cast<const FsState*>(user);
  const auto it = fs->files.find(name);
  if (it == fs->files.end() || !read_exactly(it->second.path, it->second.size, *out)) {
    if (err) *err += "cannot read the file, or it changed since it was checked\n";
    return false;
  }
  return true;
}

bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not supported\n";
  return false;
}

// tinygltf hands images from a bufferView to this callback before checking the view's range, so
// those are ignored here and decoded later from the validated view. URI images are kept raw.
struct CapturedImages {
  std::vector<std::vector<unsigned char>> bytes;
  std::vector<bool> present;
};

bool capture_image(tinygltf::Image* image, const int image_index, std::string*, std::string*, int,
                   int, const unsigned char* data, int size, void* user) {
  auto* captured = static_cast<CapturedImages*>(user);
  if (image->bufferView >= 0 || image_index < 0 || size < 0) return true;
  const auto index = static_cast<std::size_t>(image_index);
  if (captured->bytes.size() <= index) {
    captured->bytes.resize(index + 1);
    captured->present.resize(index + 1, false);
  }
  captured->bytes[index].assign(data, data + size);
  captured->present[index] = true;
  return true;
}

std::string first_line(const std::string& s) {
  std::string line = s.substr(0, s.find('\n'));
  while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
  return line.empty() ? "tinygltf rejected the file" : line;
}

// --- Accessors ---------------------------------------------------------------------------------

struct ComponentRule {
  int component_type;
  bool normalized;
};

constexpr ComponentRule kFloat{TINYGLTF_COMPONENT_TYPE_FLOAT, false};
constexpr ComponentRule kUbyteNorm{TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, true};
constexpr ComponentRule kUshortNorm{TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, true};
constexpr ComponentRule kByteNorm{TINYGLTF_COMPONENT_TYPE_BYTE, true};
constexpr ComponentRule kShortNorm{TINYGLTF_COMPONENT_TYPE_SHORT, true};
constexpr ComponentRule kUbyte{TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, false};
constexpr ComponentRule kUshort{TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, false};
constexpr ComponentRule kUint{TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, false};

std::size_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

std::string type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "unknown type " + std::to_string(type);
  }
}

std::string rule_name(const ComponentRule& rule) {
  std::string name;
  switch (rule.component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      name = "byte";
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      name = "unsigned byte";
      break;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      name = "short";
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      name = "unsigned short";
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      name = "unsigned int";
      break;
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "float";
    default:
      return "componentType " + std::to_string(rule.component_type);
  }
  return rule.normalized ? "normalized " + name : name;
}

// A validated accessor: element i, component k lives at data + i * stride + k * component size.
struct AccessorView {
  const unsigned char* data = nullptr;  // nullptr: no bufferView, all zeros
  std::size_t stride = 0;
  std::size_t count = 0;
  int component_type = 0;
  int components = 0;
  bool normalized = false;

  float component(std::size_t i, int k) const {
    if (data == nullptr) return 0.0f;
    const unsigned char* p =
        data + i * stride + static_cast<std::size_t>(k) * component_size(component_type);
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? *p / 255.0f : static_cast<float>(*p);
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const auto v = static_cast<signed char>(*p);
        return normalized ? std::max(v / 127.0f, -1.0f) : static_cast<float>(v);
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.0f : static_cast<float>(v);
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.0f, -1.0f) : static_cast<float>(v);
      }
      default:
        return 0.0f;
    }
  }

  std::uint32_t unsigned_component(std::size_t i, int k) const {
    if (data == nullptr) return 0;
    const unsigned char* p =
        data + i * stride + static_cast<std::size_t>(k) * component_size(component_type);
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
      default:
        return 0;
    }
  }
};

class Converter {
 public:
  Converter(const tinygltf::Model& gltf, const Context& ctx, const CapturedImages& images,
            std::size_t bin_size)
      : g_(gltf), ctx_(ctx), captured_(images), bin_size_(bin_size) {}

  Model run();

 private:
  // `referrer` is the JSON pointer of the property that names the accessor; `usage` says what it
  // is for (e.g. "POSITION"), both for messages.
  AccessorView view(int accessor_index, const std::string& referrer, const std::string& usage,
                    std::initializer_list<int> types, std::initializer_list<ComponentRule> rules);
  void check_buffers();
  void check_accessors();
  void convert_nodes(Model& m);
  void convert_scenes(Model& m);
  void convert_images(Model& m);
  void convert_materials(Model& m);
  void convert_meshes(Model& m);
  void convert_skins(Model& m);
  void check_skinned_nodes(const Model& m);
  void convert_animations(Model& m);
  // Adds `n` to a model-wide `total` before the conversion allocates for it: accessors can be
  // shared, so a small file could otherwise make the loader build millions of elements.
  void spend(std::size_t& total, std::size_t n, std::size_t limit, const std::string& where,
             const char* what) const;

  const tinygltf::Model& g_;
  const Context& ctx_;
  const CapturedImages& captured_;
  std::size_t bin_size_;
  std::size_t total_vertices_ = 0;
  std::size_t total_indices_ = 0;
  std::size_t total_keyframes_ = 0;
};

void Converter::spend(std::size_t& total, std::size_t n, std::size_t limit,
                      const std::string& where, const char* what) const {
  total += n;  // n is an accessor count, at most the element limit or a buffer's bytes
  if (total > limit)
    ctx_.fail(where, "this brings the model to " + std::to_string(total) + " " + what +
                         ", more than the limit of " + std::to_string(limit));
}

AccessorView Converter::view(int accessor_index, const std::string& referrer,
                             const std::string& usage, std::initializer_list<int> types,
                             std::initializer_list<ComponentRule> rules) {
  if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= g_.accessors.size())
    ctx_.fail(referrer, "accessor " + std::to_string(accessor_index) + " does not exist (" +
                            std::to_string(g_.accessors.size()) + " accessors)");
  const auto& a = g_.accessors[static_cast<std::size_t>(accessor_index)];
  const std::string where = ptr("accessors", static_cast<std::size_t>(accessor_index));
  if (a.sparse.isSparse) ctx_.fail(where, "sparse accessors are not supported");
  if (std::find(types.begin(), types.end(), a.type) == types.end()) {
    std::string allowed;
    for (int t : types) allowed += (allowed.empty() ? "" : " or ") + type_name(t);
    ctx_.fail(where,
              "wrong type " + type_name(a.type) + " for " + usage + " (allowed: " + allowed + ")");
  }
  const bool rule_ok = std::any_of(rules.begin(), rules.end(), [&](const ComponentRule& r) {
    return r.component_type == a.componentType && r.normalized == a.normalized;
  });
  if (!rule_ok) {
    std::string allowed;
    for (const auto& r : rules) allowed += (allowed.empty() ? "" : ", ") + rule_name(r);
    ctx_.fail(where, "wrong component type " + rule_name({a.componentType, a.normalized}) +
                         " for " + usage + " (allowed: " + allowed + ")");
  }
  if (a.count < 1) ctx_.fail(where, "count must be at least 1");

  AccessorView v;
  v.count = a.count;
  v.component_type = a.componentType;
  v.components = component_count(a.type);
  v.normalized = a.normalized;
  const std::size_t element_size =
      component_size(a.componentType) * static_cast<std::size_t>(v.components);
  if (a.bufferView < 0) {
    if (a.count > ctx_.limits.max_accessor_elements)
      ctx_.fail(where, "absurd count " + std::to_string(a.count) + " for an accessor without data");
    return v;
  }
  if (static_cast<std::size_t>(a.bufferView) >= g_.bufferViews.size())
    ctx_.fail(where + "/bufferView", "bufferView " + std::to_string(a.bufferView) +
                                         " does not exist (" +
                                         std::to_string(g_.bufferViews.size()) + " bufferViews)");
  const auto& bv = g_.bufferViews[static_cast<std::size_t>(a.bufferView)];
  const std::string bv_where = ptr("bufferViews", static_cast<std::size_t>(a.bufferView));
  // Buffer views were range-checked against their buffers in check_buffers().
  const auto& buffer = g_.buffers[static_cast<std::size_t>(bv.buffer)];
  const std::size_t stride = bv.byteStride != 0 ? bv.byteStride : element_size;
  if (stride < element_size)
    ctx_.fail(bv_where + "/byteStride", "byteStride " + std::to_string(bv.byteStride) +
                                            " is smaller than the " + std::to_string(element_size) +
                                            "-byte elements of accessor " +
                                            std::to_string(accessor_index));
  if (a.byteOffset > bv.byteLength || bv.byteLength - a.byteOffset < element_size)
    ctx_.fail(where + "/byteOffset", "byteOffset " + std::to_string(a.byteOffset) +
                                         " leaves no room for one element in bufferView " +
                                         std::to_string(a.bufferView) + " (" +
                                         std::to_string(bv.byteLength) + " bytes)");
  // Largest count that fits, computed without overflow, compared before anything is allocated.
  const std::size_t max_count = (bv.byteLength - a.byteOffset - element_size) / stride + 1;
  if (a.count > max_count)
    ctx_.fail(where + "/count", "count " + std::to_string(a.count) + " of " +
                                    std::to_string(element_size) + "-byte elements runs past " +
                                    "bufferView " + std::to_string(a.bufferView) + " (room for " +
                                    std::to_string(max_count) + ")");
  v.data = buffer.data.data() + bv.byteOffset + a.byteOffset;
  v.stride = stride;
  return v;
}

void Converter::check_buffers() {
  for (std::size_t i = 0; i < g_.bufferViews.size(); ++i) {
    const auto& bv = g_.bufferViews[i];
    const std::string where = ptr("bufferViews", i);
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= g_.buffers.size())
      ctx_.fail(where + "/buffer", "buffer " + std::to_string(bv.buffer) + " does not exist (" +
                                       std::to_string(g_.buffers.size()) + " buffers)");
    const std::size_t size = g_.buffers[static_cast<std::size_t>(bv.buffer)].data.size();
    if (bv.byteOffset > size || bv.byteLength > size - bv.byteOffset)
      ctx_.fail(where, "byteOffset " + std::to_string(bv.byteOffset) + " + byteLength " +
                           std::to_string(bv.byteLength) + " runs past buffer " +
                           std::to_string(bv.buffer) + " (" + std::to_string(size) + " bytes)");
    if (bv.byteStride != 0 && (bv.byteStride < 4 || bv.byteStride > 252 || bv.byteStride % 4 != 0))
      ctx_.fail(where + "/byteStride", "byteStride " + std::to_string(bv.byteStride) +
                                           " is not a multiple of 4 in [4, 252]");
  }
  (void)bin_size_;
}

// Every accessor must be consistent, used or not: one that names a missing bufferView or runs past
// one makes the file broken even where nothing reads it.
void Converter::check_accessors() {
  static constexpr int kComponentTypes[] = {5120, 5121, 5122, 5123, 5125, 5126};
  for (std::size_t i = 0; i < g_.accessors.size(); ++i) {
    const auto& a = g_.accessors[i];
    const std::string where = ptr("accessors", i);
    if (std::find(std::begin(kComponentTypes), std::end(kComponentTypes), a.componentType) ==
        std::end(kComponentTypes))
      ctx_.fail(where + "/componentType",
                "unknown componentType " + std::to_string(a.componentType));
    if (component_count(a.type) <= 0) ctx_.fail(where + "/type", "unknown accessor type");
    view(static_cast<int>(i), where, "an accessor", {a.type},
         {ComponentRule{a.componentType, a.normalized}});
  }
}

bool all_finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

void Converter::convert_nodes(Model& m) {
  const std::size_t n = g_.nodes.size();
  m.nodes.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& src = g_.nodes[i];
    auto& dst = m.nodes[i];
    const std::string where = ptr("nodes", i);
    dst.name = src.name;
    if (src.mesh >= 0 && static_cast<std::size_t>(src.mesh) >= g_.meshes.size())
      ctx_.fail(where + "/mesh", "mesh " + std::to_string(src.mesh) + " does not exist");
    if (src.skin >= 0 && static_cast<std::size_t>(src.skin) >= g_.skins.size())
      ctx_.fail(where + "/skin", "skin " + std::to_string(src.skin) + " does not exist");
    dst.mesh = src.mesh < 0 ? -1 : src.mesh;
    dst.skin = src.skin < 0 ? -1 : src.skin;
    if (!src.matrix.empty()) {
      if (src.matrix.size() != 16) ctx_.fail(where + "/matrix", "matrix needs 16 numbers");
      for (int k = 0; k < 16; ++k) {
        const double v = src.matrix[static_cast<std::size_t>(k)];
        if (!std::isfinite(v)) ctx_.fail(where + "/matrix", "matrix has a non-finite number");
        dst.matrix[k / 4][k % 4] = static_cast<float>(v);  // glTF matrices are column-major
      }
      dst.has_matrix = true;
    }
    if (!src.translation.empty()) {
      const auto& t = src.translation;
      if (t.size() != 3 || !all_finite({t[0], t[1], t[2]}))
        ctx_.fail(where + "/translation", "translation needs 3 finite numbers");
      dst.trs.translation = glm::vec3(t[0], t[1], t[2]);
    }
    if (!src.rotation.empty()) {
      const auto& r = src.rotation;
      if (r.size() != 4 || !all_finite({r[0], r[1], r[2], r[3]}))
        ctx_.fail(where + "/rotation", "rotation needs 4 finite numbers");
      const glm::quat q(static_cast<float>(r[3]), static_cast<float>(r[0]),
                        static_cast<float>(r[1]), static_cast<float>(r[2]));
      const float len = glm::length(q);
      if (!(len > 1e-6f)) ctx_.fail(where + "/rotation", "rotation is a zero quaternion");
      dst.trs.rotation = q / len;
    }
    if (!src.scale.empty()) {
      const auto& s = src.scale;
      if (s.size() != 3 || !all_finite({s[0], s[1], s[2]}))
        ctx_.fail(where + "/scale", "scale needs 3 finite numbers");
      dst.trs.scale = glm::vec3(s[0], s[1], s[2]);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto& children = g_.nodes[i].children;
    for (std::size_t k = 0; k < children.size(); ++k) {
      const int child = children[k];
      const std::string where = ptr("nodes", i) + "/children/" + std::to_string(k);
      if (child < 0 || static_cast<std::size_t>(child) >= n)
        ctx_.fail(where, "node " + std::to_string(child) + " does not exist (" + std::to_string(n) +
                             " nodes)");
      if (static_cast<std::size_t>(child) == i) ctx_.fail(where, "node is its own child (cycle)");
      auto& c = m.nodes[static_cast<std::size_t>(child)];
      if (c.parent >= 0)
        ctx_.fail(where, "node " + std::to_string(child) + " has two parents (" +
                             std::to_string(c.parent) + " and " + std::to_string(i) + ")");
      c.parent = static_cast<int>(i);
      m.nodes[i].children.push_back(child);
    }
  }
  // Every node has at most one parent now, so a node that no root reaches lies on or under a cycle.
  std::vector<bool> reached(n, false);
  std::vector<int> stack;
  for (std::size_t i = 0; i < n; ++i) {
    if (m.nodes[i].parent >= 0) continue;
    stack.push_back(static_cast<int>(i));
    while (!stack.empty()) {
      const int at = stack.back();
      stack.pop_back();
      reached[static_cast<std::size_t>(at)] = true;
      for (int c : m.nodes[static_cast<std::size_t>(at)].children) stack.push_back(c);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!reached[i]) ctx_.fail(ptr("nodes", i), "node hierarchy has a cycle through this node");
}

void Converter::convert_scenes(Model& m) {
  for (std::size_t s = 0; s < g_.scenes.size(); ++s) {
    Scene scene;
    scene.name = g_.scenes[s].name;
    const auto& roots = g_.scenes[s].nodes;
    for (std::size_t k = 0; k < roots.size(); ++k) {
      const int node = roots[k];
      const std::string where = ptr("scenes", s) + "/nodes/" + std::to_string(k);
      if (node < 0 || static_cast<std::size_t>(node) >= m.nodes.size())
        ctx_.fail(where, "node " + std::to_string(node) + " does not exist");
      if (m.nodes[static_cast<std::size_t>(node)].parent >= 0)
        ctx_.fail(where, "node " + std::to_string(node) + " is not a root node");
      if (std::find(scene.root_nodes.begin(), scene.root_nodes.end(), node) !=
          scene.root_nodes.end())
        ctx_.fail(where, "node " + std::to_string(node) + " is listed twice");
      scene.root_nodes.push_back(node);
    }
    m.scenes.push_back(std::move(scene));
  }
  if (g_.defaultScene >= 0 && static_cast<std::size_t>(g_.defaultScene) >= m.scenes.size())
    ctx_.fail("/scene", "scene " + std::to_string(g_.defaultScene) + " does not exist");
  m.default_scene = m.scenes.empty() ? -1 : std::max(g_.defaultScene, 0);
  order_scene_nodes(m);  // the hierarchy is a checked forest here, so this cannot throw
}

void Converter::convert_images(Model& m) {
  // First every image's bytes and header, so that the pixel budget is spent before anything is
  // decoded: a 2 MB PNG can declare gigabytes of pixels.
  struct Encoded {
    const unsigned char* data = nullptr;
    std::size_t size = 0;
  };
  std::vector<Encoded> encoded(g_.images.size());
  std::size_t total_pixels = 0;
  for (std::size_t i = 0; i < g_.images.size(); ++i) {
    const auto& src = g_.images[i];
    const std::string where = ptr("images", i);
    const unsigned char* data = nullptr;
    std::size_t size = 0;
    if (src.bufferView >= 0) {
      if (static_cast<std::size_t>(src.bufferView) >= g_.bufferViews.size())
        ctx_.fail(where + "/bufferView",
                  "bufferView " + std::to_string(src.bufferView) + " does not exist");
      const auto& bv = g_.bufferViews[static_cast<std::size_t>(src.bufferView)];
      data = g_.buffers[static_cast<std::size_t>(bv.buffer)].data.data() + bv.byteOffset;
      size = bv.byteLength;
    } else if (i < captured_.present.size() && captured_.present[i]) {
      data = captured_.bytes[i].data();
      size = captured_.bytes[i].size();
    } else {
      ctx_.fail(where, "image data is missing or could not be read");
    }
    const bool png = size >= 8 && std::memcmp(data, "\x89PNG\r\n\x1a\n", 8) == 0;
    const bool jpeg = size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF;
    if (!png && !jpeg) ctx_.fail(where, "unsupported image format (only PNG and JPEG are)");
    if (size > static_cast<std::size_t>(INT_MAX)) ctx_.fail(where, "image data is too large");
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(data, static_cast<int>(size), &w, &h, &channels))
      ctx_.fail(where, std::string("cannot decode image: ") + stbi_failure_reason());
    if (w < 1 || h < 1 || w > ctx_.limits.max_image_side || h > ctx_.limits.max_image_side)
      ctx_.fail(where, "image size " + std::to_string(w) + "x" + std::to_string(h) +
                           " is outside 1.." + std::to_string(ctx_.limits.max_image_side));
    const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    if (pixels > ctx_.limits.max_image_pixels)
      ctx_.fail(where, "image is " + std::to_string(w) + "x" + std::to_string(h) + " = " +
                           std::to_string(pixels) + " pixels, more than the limit of " +
                           std::to_string(ctx_.limits.max_image_pixels) + " per image");
    total_pixels += pixels;
    if (total_pixels > ctx_.limits.max_total_image_pixels)
      ctx_.fail(where, "this brings the images to " + std::to_string(total_pixels) +
                           " pixels, more than the limit of " +
                           std::to_string(ctx_.limits.max_total_image_pixels) + " per model");
    encoded[i] = Encoded{data, size};
  }
  for (std::size_t i = 0; i < g_.images.size(); ++i) {
    const std::string where = ptr("images", i);
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels = stbi_load_from_memory(
        encoded[i].data, static_cast<int>(encoded[i].size), &w, &h, &channels, 4);
    if (pixels == nullptr)
      ctx_.fail(where, std::string("cannot decode image: ") + stbi_failure_reason());
    Image image;
    image.name = g_.images[i].name;
    image.width = w;
    image.height = h;
    image.rgba.assign(pixels,
                      pixels + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    stbi_image_free(pixels);
    m.images.push_back(std::move(image));
  }
  for (std::size_t i = 0; i < g_.textures.size(); ++i) {
    const int source = g_.textures[i].source;
    if (source >= 0 && static_cast<std::size_t>(source) >= m.images.size())
      ctx_.fail(ptr("textures", i) + "/source",
                "image " + std::to_string(source) + " does not exist");
    m.textures.push_back(Texture{source < 0 ? -1 : source});
  }
}

void Converter::convert_materials(Model& m) {
  for (std::size_t i = 0; i < g_.materials.size(); ++i) {
    const auto& src = g_.materials[i];
    const std::string where = ptr("materials", i);
    Material mat;
    mat.name = src.name;
    mat.double_sided = src.doubleSided;
    const auto& f = src.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4 || !all_finite({f[0], f[1], f[2], f[3]}))
      ctx_.fail(where + "/pbrMetallicRoughness/baseColorFactor",
                "baseColorFactor needs 4 finite numbers");
    mat.base_color_factor = glm::vec4(f[0], f[1], f[2], f[3]);
    const auto& tex = src.pbrMetallicRoughness.baseColorTexture;
    if (tex.index >= 0) {
      if (static_cast<std::size_t>(tex.index) >= m.textures.size())
        ctx_.fail(where + "/pbrMetallicRoughness/baseColorTexture/index",
                  "texture " + std::to_string(tex.index) + " does not exist");
      mat.base_color_texture = tex.index;
      mat.base_color_texcoord = tex.texCoord;
    }
    m.materials.push_back(std::move(mat));
  }
}

void Converter::convert_meshes(Model& m) {
  for (std::size_t mi = 0; mi < g_.meshes.size(); ++mi) {
    Mesh mesh;
    mesh.name = g_.meshes[mi].name;
    for (std::size_t pi = 0; pi < g_.meshes[mi].primitives.size(); ++pi) {
      const auto& src = g_.meshes[mi].primitives[pi];
      const std::string where = ptr("meshes", mi) + "/primitives/" + std::to_string(pi);
      Primitive p;
      const int mode = src.mode < 0 ? TINYGLTF_MODE_TRIANGLES : src.mode;
      if (mode > 6) ctx_.fail(where + "/mode", "mode " + std::to_string(mode) + " is not 0..6");
      p.mode = static_cast<PrimitiveMode>(mode);
      if (src.material >= 0 && static_cast<std::size_t>(src.material) >= m.materials.size())
        ctx_.fail(where + "/material",
                  "material " + std::to_string(src.material) + " does not exist");
      p.material = src.material < 0 ? -1 : src.material;
      const auto attribute = [&](const char* name) -> int {
        const auto it = src.attributes.find(name);
        return it == src.attributes.end() ? -1 : it->second;
      };
      const std::string attr_where = where + "/attributes/";
      const int position_index = attribute("POSITION");
      if (position_index < 0) ctx_.fail(attr_where + "POSITION", "POSITION attribute is missing");
      const AccessorView pos =
          view(position_index, attr_where + "POSITION", "POSITION", {TINYGLTF_TYPE_VEC3}, {kFloat});
      const std::size_t n = pos.count;
      spend(total_vertices_, n, ctx_.limits.max_total_vertices, where, "vertices");
      p.positions.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        p.positions[i] = glm::vec3(pos.component(i, 0), pos.component(i, 1), pos.component(i, 2));
        if (!std::isfinite(p.positions[i].x) || !std::isfinite(p.positions[i].y) ||
            !std::isfinite(p.positions[i].z))
          ctx_.fail(ptr("accessors", static_cast<std::size_t>(position_index)),
                    "POSITION element " + std::to_string(i) + " is not finite");
      }
      // Reads attribute `name` (count must match POSITION) or returns an empty view.
      const auto optional_view = [&](const char* name, std::initializer_list<int> types,
                                     std::initializer_list<ComponentRule> rules) {
        const int index = attribute(name);
        if (index < 0) return AccessorView{};
        AccessorView v = view(index, attr_where + name, name, types, rules);
        if (v.count != n)
          ctx_.fail(attr_where + name, std::string(name) + " count " + std::to_string(v.count) +
                                           " differs from POSITION count " + std::to_string(n));
        return v;
      };
      if (auto v = optional_view("NORMAL", {TINYGLTF_TYPE_VEC3}, {kFloat}); v.count > 0) {
        p.normals.resize(n);
        for (std::size_t i = 0; i < n; ++i)
          p.normals[i] = glm::vec3(v.component(i, 0), v.component(i, 1), v.component(i, 2));
      }
      if (auto v = optional_view("TANGENT", {TINYGLTF_TYPE_VEC4}, {kFloat}); v.count > 0) {
        p.tangents.resize(n);
        for (std::size_t i = 0; i < n; ++i)
          p.tangents[i] =
              glm::vec4(v.component(i, 0), v.component(i, 1), v.component(i, 2), v.component(i, 3));
      }
      if (auto v =
              optional_view("TEXCOORD_0", {TINYGLTF_TYPE_VEC2}, {kFloat, kUbyteNorm, kUshortNorm});
          v.count > 0) {
        p.uvs.resize(n);
        for (std::size_t i = 0; i < n; ++i)
          p.uvs[i] = glm::vec2(v.component(i, 0), v.component(i, 1));
      }
      if (auto v = optional_view("COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                                 {kFloat, kUbyteNorm, kUshortNorm});
          v.count > 0) {
        p.colors.resize(n);
        for (std::size_t i = 0; i < n; ++i)
          p.colors[i] = glm::vec4(v.component(i, 0), v.component(i, 1), v.component(i, 2),
                                  v.components == 4 ? v.component(i, 3) : 1.0f);
      }
      const AccessorView joints =
          optional_view("JOINTS_0", {TINYGLTF_TYPE_VEC4}, {kUbyte, kUshort});
      const AccessorView weights =
          optional_view("WEIGHTS_0", {TINYGLTF_TYPE_VEC4}, {kFloat, kUbyteNorm, kUshortNorm});
      if ((joints.count > 0) != (weights.count > 0))
        ctx_.fail(attr_where + (joints.count > 0 ? "JOINTS_0" : "WEIGHTS_0"),
                  "JOINTS_0 and WEIGHTS_0 must come together");
      if (joints.count > 0) {
        p.joints.resize(n);
        p.weights.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
          glm::vec4 w(weights.component(i, 0), weights.component(i, 1), weights.component(i, 2),
                      weights.component(i, 3));
          glm::u16vec4 j;
          for (int k = 0; k < 4; ++k) {
            j[k] = static_cast<std::uint16_t>(joints.unsigned_component(i, k));
            if (!(w[k] >= 0.0f) || !std::isfinite(w[k]))
              ctx_.fail(attr_where + "WEIGHTS_0", "weight " + std::to_string(k) + " of vertex " +
                                                      std::to_string(i) +
                                                      " is negative or not finite");
          }
          // Exporters leave sums like 0.19..0.99 (CesiumMan); the spec wants exactly 1.
          const float sum = w.x + w.y + w.z + w.w;
          if (sum > 0.0f) {
            w /= sum;
          } else {
            w = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);  // unweighted vertex: follow joint 0 of its set
          }
          for (int k = 0; k < 4; ++k)
            if (w[k] == 0.0f) j[k] = 0;  // unused slots may hold any index: make them harmless
          p.joints[i] = j;
          p.weights[i] = w;
        }
      }
      if (src.indices >= 0) {
        const AccessorView idx = view(src.indices, where + "/indices", "indices",
                                      {TINYGLTF_TYPE_SCALAR}, {kUbyte, kUshort, kUint});
        spend(total_indices_, idx.count, ctx_.limits.max_total_indices, where + "/indices",
              "indices");
        p.indices.resize(idx.count);
        for (std::size_t i = 0; i < idx.count; ++i) {
          const std::uint32_t value = idx.unsigned_component(i, 0);
          if (value >= n)
            ctx_.fail(where + "/indices",
                      "index " + std::to_string(value) + " at element " + std::to_string(i) +
                          " of accessor " + std::to_string(src.indices) + " is out of range for " +
                          std::to_string(n) + " vertices");
          p.indices[i] = value;
        }
      } else {
        spend(total_indices_, n, ctx_.limits.max_total_indices, where, "indices");
        p.indices.resize(n);
        for (std::size_t i = 0; i < n; ++i) p.indices[i] = static_cast<std::uint32_t>(i);
      }
      mesh.primitives.push_back(std::move(p));
    }
    m.meshes.push_back(std::move(mesh));
  }
}

void Converter::convert_skins(Model& m) {
  for (std::size_t s = 0; s < g_.skins.size(); ++s) {
    const auto& src = g_.skins[s];
    const std::string where = ptr("skins", s);
    Skin skin;
    skin.name = src.name;
    if (src.joints.empty()) ctx_.fail(where + "/joints", "skin has no joints");
    for (std::size_t k = 0; k < src.joints.size(); ++k) {
      const int j = src.joints[k];
      if (j < 0 || static_cast<std::size_t>(j) >= m.nodes.size())
        ctx_.fail(where + "/joints/" + std::to_string(k),
                  "node " + std::to_string(j) + " does not exist");
      skin.joints.push_back(j);
    }
    if (src.skeleton >= 0 && static_cast<std::size_t>(src.skeleton) >= m.nodes.size())
      ctx_.fail(where + "/skeleton", "node " + std::to_string(src.skeleton) + " does not exist");
    skin.skeleton = src.skeleton < 0 ? -1 : src.skeleton;
    skin.inverse_bind_matrices.assign(skin.joints.size(), glm::mat4(1.0f));
    if (src.inverseBindMatrices >= 0) {
      const AccessorView v = view(src.inverseBindMatrices, where + "/inverseBindMatrices",
                                  "inverseBindMatrices", {TINYGLTF_TYPE_MAT4}, {kFloat});
      if (v.count < skin.joints.size())
        ctx_.fail(where + "/inverseBindMatrices",
                  "accessor has " + std::to_string(v.count) + " matrices for " +
                      std::to_string(skin.joints.size()) + " joints");
      for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        for (int k = 0; k < 16; ++k) {
          const float value = v.component(j, k);
          if (!std::isfinite(value))
            ctx_.fail(ptr("accessors", static_cast<std::size_t>(src.inverseBindMatrices)),
                      "inverse bind matrix " + std::to_string(j) + " is not finite");
          skin.inverse_bind_matrices[j][k / 4][k % 4] = value;
        }
      }
    }
    m.skins.push_back(std::move(skin));
  }
}

void Converter::check_skinned_nodes(const Model& m) {
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const Node& node = m.nodes[i];
    if (node.skin < 0 || node.mesh < 0) continue;
    const std::size_t joint_count = m.skins[static_cast<std::size_t>(node.skin)].joints.size();
    const Mesh& mesh = m.meshes[static_cast<std::size_t>(node.mesh)];
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      for (const auto& j : mesh.primitives[pi].joints) {
        for (int k = 0; k < 4; ++k)
          if (j[k] >= joint_count)
            ctx_.fail(ptr("nodes", i), "mesh " + std::to_string(node.mesh) + " primitive " +
                                           std::to_string(pi) + " uses joint " +
                                           std::to_string(j[k]) + " but skin " +
                                           std::to_string(node.skin) + " has " +
                                           std::to_string(joint_count) + " joints");
      }
    }
  }
}

void Converter::convert_animations(Model& m) {
  for (std::size_t ai = 0; ai < g_.animations.size(); ++ai) {
    const auto& src = g_.animations[ai];
    const std::string where = ptr("animations", ai);
    Animation anim;
    anim.name = src.name;
    std::vector<int> remap(src.samplers.size(), -1);
    std::vector<AnimationPath> sampler_path(src.samplers.size());
    bool any_time = false;
    for (std::size_t ci = 0; ci < src.channels.size(); ++ci) {
      const auto& ch = src.channels[ci];
      const std::string ch_where = where + "/channels/" + std::to_string(ci);
      if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= src.samplers.size())
        ctx_.fail(ch_where + "/sampler",
                  "sampler " + std::to_string(ch.sampler) + " does not exist");
      AnimationPath path;
      if (ch.target_path == "translation") {
        path = AnimationPath::kTranslation;
      } else if (ch.target_path == "rotation") {
        path = AnimationPath::kRotation;
      } else if (ch.target_path == "scale") {
        path = AnimationPath::kScale;
      } else if (ch.target_path == "weights") {
        continue;  // morph targets are not supported; the channel is skipped
      } else {
        ctx_.fail(ch_where + "/target/path", "unknown path '" + ch.target_path + "'");
      }
      if (ch.target_node < 0) continue;  // no target: the spec says ignore it
      if (static_cast<std::size_t>(ch.target_node) >= m.nodes.size())
        ctx_.fail(ch_where + "/target/node",
                  "node " + std::to_string(ch.target_node) + " does not exist");
      if (m.nodes[static_cast<std::size_t>(ch.target_node)].has_matrix)
        ctx_.fail(ch_where + "/target/node", "animated node " + std::to_string(ch.target_node) +
                                                 " has a matrix (glTF requires TRS)");
      const auto si = static_cast<std::size_t>(ch.sampler);
      if (remap[si] >= 0) {
        if (sampler_path[si] != path)
          ctx_.fail(ch_where + "/sampler", "sampler is shared by channels of different paths");
        anim.channels.push_back(AnimationChannel{remap[si], ch.target_node, path});
        continue;
      }
      const auto& s = src.samplers[si];
      const std::string s_where = where + "/samplers/" + std::to_string(si);
      AnimationSampler out;
      if (s.interpolation == "STEP") {
        out.interpolation = Interpolation::kStep;
      } else if (s.interpolation == "LINEAR" || s.interpolation.empty()) {
        out.interpolation = Interpolation::kLinear;
      } else if (s.interpolation == "CUBICSPLINE") {
        out.interpolation = Interpolation::kCubicSpline;
      } else {
        ctx_.fail(s_where + "/interpolation", "unknown interpolation '" + s.interpolation + "'");
      }
      const AccessorView input =
          view(s.input, s_where + "/input", "animation input", {TINYGLTF_TYPE_SCALAR}, {kFloat});
      spend(total_keyframes_, input.count, ctx_.limits.max_total_keyframes, s_where + "/input",
            "keyframes");
      out.times.resize(input.count);
      for (std::size_t k = 0; k < input.count; ++k) {
        const float t = input.component(k, 0);
        if (!std::isfinite(t))
          ctx_.fail(s_where + "/input", "key time " + std::to_string(k) + " is not finite");
        if (k > 0 && t < out.times[k - 1])
          ctx_.fail(s_where + "/input", "key times decrease at key " + std::to_string(k));
        out.times[k] = t;
      }
      const AccessorView output =
          path == AnimationPath::kRotation
              ? view(s.output, s_where + "/output", "rotation output", {TINYGLTF_TYPE_VEC4},
                     {kFloat, kByteNorm, kUbyteNorm, kShortNorm, kUshortNorm})
              : view(s.output, s_where + "/output",
                     path == AnimationPath::kScale ? "scale output" : "translation output",
                     {TINYGLTF_TYPE_VEC3}, {kFloat});
      const std::size_t per_key = out.interpolation == Interpolation::kCubicSpline ? 3 : 1;
      if (output.count / per_key != input.count || output.count % per_key != 0)
        ctx_.fail(s_where + "/output", "output has " + std::to_string(output.count) +
                                           " values for " + std::to_string(input.count) + " keys" +
                                           (per_key == 3 ? " (CUBICSPLINE needs 3 per key)" : ""));
      out.values.resize(output.count);
      for (std::size_t k = 0; k < output.count; ++k) {
        glm::vec4 v(output.component(k, 0), output.component(k, 1), output.component(k, 2),
                    output.components == 4 ? output.component(k, 3) : 0.0f);
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) ||
            !std::isfinite(v.w))
          ctx_.fail(s_where + "/output", "output value " + std::to_string(k) + " is not finite");
        const bool is_tangent = per_key == 3 && k % 3 != 1;
        if (path == AnimationPath::kRotation && !is_tangent) {
          const float len = glm::length(v);
          if (!(len > 1e-6f))
            ctx_.fail(s_where + "/output", "rotation " + std::to_string(k) + " is zero");
          v /= len;
        }
        out.values[k] = v;
      }
      if (!any_time) {
        anim.start_time = out.times.front();
        anim.end_time = out.times.back();
        any_time = true;
      } else {
        anim.start_time = std::min(anim.start_time, out.times.front());
        anim.end_time = std::max(anim.end_time, out.times.back());
      }
      remap[si] = static_cast<int>(anim.samplers.size());
      sampler_path[si] = path;
      anim.samplers.push_back(std::move(out));
      anim.channels.push_back(AnimationChannel{remap[si], ch.target_node, path});
    }
    m.animations.push_back(std::move(anim));
  }
}

Model Converter::run() {
  for (std::size_t i = 0; i < g_.extensionsRequired.size(); ++i)
    ctx_.fail("/extensionsRequired/" + std::to_string(i),
              "required extension " + g_.extensionsRequired[i] + " is not supported");
  check_buffers();
  check_accessors();
  Model m;
  m.source_name = ctx_.file;
  convert_nodes(m);
  convert_scenes(m);
  convert_images(m);
  convert_materials(m);
  convert_meshes(m);
  convert_skins(m);
  check_skinned_nodes(m);
  convert_animations(m);
  return m;
}

Model load(std::span<const std::byte> bytes, const Context& ctx) {
  if (bytes.empty()) ctx.fail("/", "the file is empty");
  if (bytes.size() > ctx.limits.max_file_bytes)
    ctx.fail("/", "the file has " + std::to_string(bytes.size()) +
                      " bytes, more than the limit of " +
                      std::to_string(ctx.limits.max_file_bytes));
  const Container container = split_container(bytes, ctx);
  check_json_structure(container.json, ctx);
  FsState fs_state;
  {
    // Our parse tree is dropped before tinygltf builds its own.
    nlohmann::json doc;
    try {
      doc = nlohmann::json::parse(container.json.begin(), container.json.end());
    } catch (const nlohmann::json::exception& e) {
      ctx.fail("/", std::string("invalid JSON: ") + e.what());
    }
    if (!doc.is_object()) ctx.fail("/", "the JSON document is not an object");
    precheck_shape(doc, ctx);
    detail::check_object_counts(doc, ctx.file, ctx.limits);
    detail::check_indices(doc, ctx.file);
    precheck_uris(doc, container, ctx, fs_state);
  }

  tinygltf::FsCallbacks fs{};
  fs.FileExists = &fs_file_exists;
  fs.ExpandFilePath = &fs_expand;
  fs.ReadWholeFile = &fs_read;
  fs.WriteWholeFile = &fs_write;
  fs.user_data = &fs_state;

  CapturedImages captured;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(fs);
  loader.SetImageLoader(&capture_image, &captured);
  loader.SetStoreOriginalJSONForExtrasAndExtensions(false);
  tinygltf::Model gltf;
  std::string err;
  std::string warn;
  // No base folder: tinygltf asks the callbacks for the decoded uri itself, which is the key of
  // the file checked for it (see FsState).
  const std::string base;
  bool ok = false;
  if (container.is_glb) {
    ok = loader.LoadBinaryFromMemory(&gltf, &err, &warn,
                                     reinterpret_cast<const unsigned char*>(bytes.data()),
                                     static_cast<unsigned int>(bytes.size()), base);
  } else {
    ok = loader.LoadASCIIFromString(&gltf, &err, &warn, container.json.data(),
                                    static_cast<unsigned int>(container.json.size()), base);
  }
  if (!ok) ctx.fail("/", "invalid glTF: " + first_line(err));
  return Converter(gltf, ctx, captured, container.bin_size).run();
}

}  // namespace

Model load_gltf_from_memory(std::span<const std::byte> bytes, std::string_view name_for_errors,
                            const std::filesystem::path& base_dir, const LoadLimits& limits) {
  const Context ctx{std::string(name_for_errors), detail::ModelFolder(base_dir), limits};
  return load(bytes, ctx);
}

Model load_gltf(const std::filesystem::path& path, const LoadLimits& limits) {
  const Context ctx{path.string(),
                    detail::ModelFolder(path.parent_path().empty() ? "." : path.parent_path()),
                    limits};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    ctx.fail("/", "the file does not exist or is not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) ctx.fail("/", "cannot read the file size");
  if (size > limits.max_file_bytes)
    ctx.fail("/", "the file has " + std::to_string(size) + " bytes, more than the limit of " +
                      std::to_string(limits.max_file_bytes));
  std::vector<std::byte> bytes(static_cast<std::size_t>(size));
  std::ifstream in(path, std::ios::binary);
  if (size > 0) in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in) ctx.fail("/", "cannot read the file");
  return load(bytes, ctx);
}

}  // namespace skitter::assets
