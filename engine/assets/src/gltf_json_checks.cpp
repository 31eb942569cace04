#include "gltf_json_checks.hpp"

#include <climits>
#include <cstdint>
#include <initializer_list>

#include "skitter/core/quote.hpp"

namespace skitter::assets::detail {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxQuotedChars = 40;  // of a JSON value, in an error message

// The arrays of the core schema whose elements other objects refer to by index.
constexpr const char* kTopLevelArrays[] = {
    "accessors", "animations", "buffers",  "bufferViews", "cameras", "images",  "materials",
    "meshes",    "nodes",      "samplers", "scenes",      "skins",   "textures"};

[[noreturn]] void fail(const std::string& file, const std::string& pointer,
                       const std::string& reason) {
  throw LoadError(file, pointer, reason);
}

std::size_t array_size(const json& doc, const char* name) {
  const auto it = doc.find(name);
  return it != doc.end() && it->is_array() ? it->size() : 0;
}

// What an index names: `count` objects called `singular`/`plural`, held by the `owner`.
struct Target {
  const char* singular;
  const char* plural;
  std::size_t count;
  const char* owner = "file";
};

class IndexChecker {
 public:
  IndexChecker(const json& doc, const std::string& file) : doc_(doc), file_(file) {}

  void run();

 private:
  Target target(const char* singular, const char* plural, const char* array) const {
    return {singular, plural, array_size(doc_, array)};
  }

  void index_value(const json& v, const std::string& where, const Target& t) const {
    // JSON integers >= 0 parse as unsigned; "-0" parses as a signed zero and is still 0.
    if (v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() == 0)) {
      const auto value = v.is_number_unsigned() ? v.get<std::uint64_t>() : 0;
      if (value < t.count) return;
      fail(file_, where,
           quoted_json(v) + " is not a valid index: " + t.singular + " " + quoted_json(v) +
               " does not exist (the " + t.owner + " has " + count_text(t) + ")");
    }
    fail(file_, where,
         quoted_json(v) + " is not a valid index: indices are whole numbers from 0 (the " +
             t.owner + " has " + count_text(t) + ")");
  }

  static std::string count_text(const Target& t) {
    return std::to_string(t.count) + " " + (t.count == 1 ? t.singular : t.plural);
  }

  void index(const json& obj, const char* key, const std::string& where, const Target& t) const {
    const auto it = obj.find(key);
    if (it != obj.end()) index_value(*it, where + "/" + key, t);
  }

  void index_array(const json& obj, const char* key, const std::string& where,
                   const Target& t) const {
    const json* a = member(obj, key, where, json::value_t::array);
    if (a == nullptr) return;
    for (std::size_t i = 0; i < a->size(); ++i)
      index_value((*a)[i], where + "/" + key + "/" + std::to_string(i), t);
  }

  // Every member of the object `key` is an index (attributes, morph targets).
  void index_map(const json& obj, const char* key, const std::string& where,
                 const Target& t) const {
    const json* m = member(obj, key, where, json::value_t::object);
    if (m == nullptr) return;
    for (const auto& [name, value] : m->items())
      index_value(value, where + "/" + key + "/" + core::json_pointer_token(name), t);
  }

  // Enum-like integers that tinygltf reads into `int`: they must not wrap.
  void small_int(const json& obj, const char* key, const std::string& where) const {
    const auto it = obj.find(key);
    if (it == obj.end()) return;
    if (it->is_number_unsigned() && it->get<std::uint64_t>() <= INT_MAX) return;
    fail(file_, where + "/" + key,
         quoted_json(*it) + " is not a valid " + key + ": it must be a whole number from 0 to " +
             std::to_string(INT_MAX));
  }

  // The member `key` of `obj` when present, which must then be of `type`.
  const json* member(const json& obj, const char* key, const std::string& where,
                     json::value_t type) const {
    const auto it = obj.find(key);
    if (it == obj.end()) return nullptr;
    if (it->type() != type)
      fail(file_, where + "/" + key,
           std::string("must be a JSON ") + (type == json::value_t::array ? "array" : "object"));
    return &*it;
  }

  // The elements of the top-level array or member array `key`, each checked to be an object.
  template <class F>
  void each_object(const json& obj, const char* key, const std::string& where, F&& f) const {
    const json* a = member(obj, key, where, json::value_t::array);
    if (a == nullptr) return;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string at = where + "/" + key + "/" + std::to_string(i);
      if (!(*a)[i].is_object()) fail(file_, at, "must be a JSON object");
      f((*a)[i], at);
    }
  }

  void texture_info(const json& obj, const char* key, const std::string& where) const {
    const json* info = member(obj, key, where, json::value_t::object);
    if (info == nullptr) return;
    const std::string at = where + "/" + key;
    index(*info, "index", at, target("texture", "textures", "textures"));
    small_int(*info, "texCoord", at);
  }

  const json& doc_;
  const std::string& file_;
};

void IndexChecker::run() {
  const Target nodes = target("node", "nodes", "nodes");
  const Target accessors = target("accessor", "accessors", "accessors");
  const Target buffer_views = target("bufferView", "bufferViews", "bufferViews");
  index(doc_, "scene", "", target("scene", "scenes", "scenes"));
  each_object(doc_, "scenes", "",
              [&](const json& s, const std::string& at) { index_array(s, "nodes", at, nodes); });
  each_object(doc_, "nodes", "", [&](const json& n, const std::string& at) {
    index(n, "camera", at, target("camera", "cameras", "cameras"));
    index(n, "mesh", at, target("mesh", "meshes", "meshes"));
    index(n, "skin", at, target("skin", "skins", "skins"));
    index_array(n, "children", at, nodes);
  });
  each_object(doc_, "skins", "", [&](const json& s, const std::string& at) {
    index(s, "inverseBindMatrices", at, accessors);
    index(s, "skeleton", at, nodes);
    index_array(s, "joints", at, nodes);
  });
  each_object(doc_, "meshes", "", [&](const json& m, const std::string& at) {
    each_object(m, "primitives", at, [&](const json& p, const std::string& p_at) {
      index_map(p, "attributes", p_at, accessors);
      index(p, "indices", p_at, accessors);
      index(p, "material", p_at, target("material", "materials", "materials"));
      small_int(p, "mode", p_at);
      each_object(p, "targets", p_at, [&](const json& t, const std::string& t_at) {
        for (const auto& [name, value] : t.items())
          index_value(value, t_at + "/" + core::json_pointer_token(name), accessors);
      });
    });
  });
  each_object(doc_, "accessors", "", [&](const json& a, const std::string& at) {
    index(a, "bufferView", at, buffer_views);
    small_int(a, "componentType", at);
    const json* sparse = member(a, "sparse", at, json::value_t::object);
    if (sparse == nullptr) return;
    for (const char* part : {"indices", "values"}) {
      const json* p = member(*sparse, part, at + "/sparse", json::value_t::object);
      if (p == nullptr) continue;
      index(*p, "bufferView", at + "/sparse/" + part, buffer_views);
      small_int(*p, "componentType", at + "/sparse/" + part);
    }
  });
  each_object(doc_, "bufferViews", "", [&](const json& v, const std::string& at) {
    index(v, "buffer", at, target("buffer", "buffers", "buffers"));
    small_int(v, "target", at);
  });
  each_object(doc_, "images", "", [&](const json& i, const std::string& at) {
    index(i, "bufferView", at, buffer_views);
  });
  each_object(doc_, "textures", "", [&](const json& t, const std::string& at) {
    index(t, "source", at, target("image", "images", "images"));
    index(t, "sampler", at, target("sampler", "samplers", "samplers"));
  });
  each_object(doc_, "samplers", "", [&](const json& s, const std::string& at) {
    for (const char* key : {"magFilter", "minFilter", "wrapS", "wrapT"}) small_int(s, key, at);
  });
  each_object(doc_, "materials", "", [&](const json& m, const std::string& at) {
    if (const json* pbr = member(m, "pbrMetallicRoughness", at, json::value_t::object)) {
      texture_info(*pbr, "baseColorTexture", at + "/pbrMetallicRoughness");
      texture_info(*pbr, "metallicRoughnessTexture", at + "/pbrMetallicRoughness");
    }
    for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"})
      texture_info(m, key, at);
  });
  each_object(doc_, "animations", "", [&](const json& a, const std::string& at) {
    const Target samplers{"sampler", "samplers", array_size(a, "samplers"), "animation"};
    each_object(a, "channels", at, [&](const json& c, const std::string& c_at) {
      index(c, "sampler", c_at, samplers);
      if (const json* t = member(c, "target", c_at, json::value_t::object))
        index(*t, "node", c_at + "/target", nodes);
    });
    each_object(a, "samplers", at, [&](const json& s, const std::string& s_at) {
      index(s, "input", s_at, accessors);
      index(s, "output", s_at, accessors);
    });
  });
}

}  // namespace

std::string quoted_json(const json& value) {
  // ASCII-only JSON text is printable already; the excerpt only cuts it.
  return core::printable_excerpt(value.dump(-1, ' ', true, json::error_handler_t::replace),
                                 kMaxQuotedChars);
}

void check_object_counts(const json& doc, const std::string& file, const LoadLimits& limits) {
  for (const char* name : kTopLevelArrays) {
    const std::size_t n = array_size(doc, name);
    if (n > limits.max_objects)
      fail(file, std::string("/") + name,
           "the file has " + std::to_string(n) + " " + name + ", more than the limit of " +
               std::to_string(limits.max_objects));
  }
  // Nested arrays, summed over the file: `member` of each element of the top-level `array`.
  const auto total = [&](const char* array, const char* member, const char* what) {
    const auto it = doc.find(array);
    if (it == doc.end() || !it->is_array()) return;
    std::size_t sum = 0;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const json& element = (*it)[i];
      if (!element.is_object()) continue;  // refused by the shape check
      const auto m = element.find(member);
      if (m == element.end() || !m->is_array()) continue;
      sum += m->size();
      if (sum > limits.max_objects)
        fail(file, "/" + std::string(array) + "/" + std::to_string(i) + "/" + member,
             "this brings the file to " + std::to_string(sum) + " " + what +
                 ", more than the limit of " + std::to_string(limits.max_objects));
    }
  };
  total("meshes", "primitives", "primitives");
  total("skins", "joints", "joints");
  total("animations", "channels", "animation channels");
  total("animations", "samplers", "animation samplers");
}

void check_indices(const json& doc, const std::string& file) {
  IndexChecker(doc, file).run();
}

}  // namespace skitter::assets::detail
