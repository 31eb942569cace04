#include "skitter/anim/creature_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "skitter/core/quote.hpp"

namespace skitter::anim {

CreatureFileError::CreatureFileError(std::string file, std::string key_path, std::string reason)
    : Error(file + ": " + (key_path.empty() ? "" : key_path + ": ") + reason),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      reason_(std::move(reason)) {}

namespace {

// Keeps the keys in file order: errors name the first unknown key, and files are written in the
// documented order.
using Json = nlohmann::ordered_json;

constexpr std::string_view kFormat = "skitter-creature";
constexpr int kVersion = 1;
constexpr std::size_t kMaxDepth = 64;       // nested arrays and objects
constexpr std::size_t kMaxObjectKeys = 64;  // far more than any object of the format has
constexpr double kMaxMagnitude = 1e6;       // no creature is kilometres across
constexpr std::size_t kMaxQuotedChars = core::kMaxExcerptBytes;  // of file text, in a message
constexpr int kColumns = 100;                                    // of a written file's lines

// --- Error text ---

std::string index_path(const std::string& path, std::size_t index) {
  return path + "/" + std::to_string(index);
}

std::string number_text(double v) {
  return Json(v).dump();
}

// What a value is, for "(got ...)".
std::string describe(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return j.get<bool>() ? "true" : "false";
    case Json::value_t::string:
      return "the string \"" + core::printable_excerpt(j.get_ref<const std::string&>()) + "\"";
    case Json::value_t::array:
      return "an array of " + std::to_string(j.size()) + (j.size() == 1 ? " value" : " values");
    case Json::value_t::object:
      return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return j.dump();
    default:
      return "binary data";
  }
}

// "line L, column C" of a byte position counted as nlohmann's parser does: the number of bytes
// read, the offending one included (one past the end for an unexpected end of input).
std::string location(std::string_view text, std::size_t position) {
  const std::string_view read = text.substr(0, std::min(position, text.size()));
  const auto lines = std::count(read.begin(), read.end(), '\n');
  const std::size_t last_newline = read.rfind('\n');
  const std::size_t line_start = last_newline == std::string_view::npos ? 0 : last_newline + 1;
  return "line " + std::to_string(lines + 1) + ", column " + std::to_string(position - line_start);
}

// The file being read: names it in every error.
class Source {
 public:
  explicit Source(const std::string& file) : file_(file) {}
  [[noreturn]] void fail(const std::string& key_path, const std::string& reason) const {
    throw CreatureFileError(file_, key_path, reason);
  }

 private:
  const std::string& file_;
};

// --- JSON text to a document ---

// nlohmann's SAX events to a document, refusing what its own parser accepts but a creature file
// must not have: nesting deeper than kMaxDepth, duplicate keys, objects with more than
// kMaxObjectKeys keys (which keeps the ordered objects' linear look-ups cheap). Syntax errors
// become CreatureFileErrors with the line and column.
class DocumentBuilder {
 public:
  DocumentBuilder(const Source& source, std::string_view text) : source_(source), text_(text) {}

  Json& document() { return document_; }

  bool null() { return add(Json(nullptr)); }
  bool boolean(bool value) { return add(Json(value)); }
  bool number_integer(Json::number_integer_t value) { return add(Json(value)); }
  bool number_unsigned(Json::number_unsigned_t value) { return add(Json(value)); }
  bool number_float(Json::number_float_t value, const Json::string_t& /*text*/) {
    return add(Json(value));
  }
  bool string(Json::string_t& value) { return add(Json(std::move(value))); }
  bool binary(Json::binary_t& value) { return add(Json::binary(std::move(value))); }
  bool start_object(std::size_t /*size*/) { return open(Json::object()); }
  bool start_array(std::size_t /*size*/) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(Json::string_t& key) {
    Level& top = levels_.back();
    if (top.container->contains(key)) source_.fail(key_path(key), "duplicate key");
    if (top.container->size() >= kMaxObjectKeys) {
      source_.fail(key_path(key),
                   "more than " + std::to_string(kMaxObjectKeys) + " keys in one object");
    }
    top.key = std::move(key);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& /*last_token*/,
                   const Json::exception& error) {
    source_.fail("", location(text_, position) + ": " + error_detail(error.what()));
  }

 private:
  struct Level {
    Json* container;
    std::string key;  // objects: the key whose value comes next
  };

  bool open(Json container) {
    if (levels_.size() >= kMaxDepth) {
      source_.fail(value_path(),
                   "nested deeper than " + std::to_string(kMaxDepth) + " arrays and objects");
    }
    levels_.push_back({insert(std::move(container)), {}});
    return true;
  }
  bool close() {
    levels_.pop_back();
    return true;
  }
  bool add(Json value) {
    insert(std::move(value));
    return true;
  }
  // Puts the value where the next one goes. The pointer stays valid while the value is the
  // innermost open container: nothing is added to its parent until it is closed.
  Json* insert(Json value) {
    if (levels_.empty()) {
      document_ = std::move(value);
      return &document_;
    }
    Json& container = *levels_.back().container;
    if (container.is_array()) {
      container.push_back(std::move(value));
      return &container.back();
    }
    Json& slot = container[levels_.back().key];
    slot = std::move(value);
    return &slot;
  }

  // The key path of a key of the innermost open object, or of the next value that goes into the
  // innermost open container.
  std::string key_path(std::string_view key) const {
    return path(false) + "/" + core::json_pointer_token(key);
  }
  std::string value_path() const { return path(true); }
  std::string path(bool with_next_value) const {
    std::string out;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      const bool innermost = i + 1 == levels_.size();
      if (innermost && !with_next_value) break;
      const Level& level = levels_[i];
      out += '/';
      if (level.container->is_array()) {
        out += std::to_string(level.container->size() - (innermost ? 0 : 1));  // next or current
      } else {
        out += core::json_pointer_token(level.key);
      }
    }
    return out;
  }

  // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..." to
  // "syntax error ..." (location() gives the place, also for errors whose text has none).
  static std::string error_detail(std::string_view what) {
    if (const auto end = what.find("] "); end != std::string_view::npos) {
      what.remove_prefix(end + 2);
    }
    if (what.starts_with("parse error")) {
      if (const auto colon = what.find(": "); colon != std::string_view::npos) {
        what.remove_prefix(colon + 2);
      }
    }
    return core::printable_excerpt(what, 2 * kMaxQuotedChars + 32);
  }

  const Source& source_;
  std::string_view text_;
  Json document_;
  std::vector<Level> levels_;
};

Json parse_document(const Source& source, std::string_view text) {
  if (text.empty()) source.fail("", "the file is empty");
  if (text.size() > kMaxCreatureFileBytes) {
    source.fail("", "is " + std::to_string(text.size()) + " bytes; creature files are at most " +
                        std::to_string(kMaxCreatureFileBytes) + " bytes");
  }
  // nlohmann's parser takes a NUL byte for the end of the input and would ignore what follows.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    source.fail("", location(text, nul + 1) + ": a NUL byte: this is not a JSON text file");
  }
  DocumentBuilder builder(source, text);
  Json::sax_parse(text.begin(), text.end(), &builder);
  return std::move(builder.document());
}

// --- A document to a creature ---

void to_value(const Source& source, const Json& j, const std::string& path, float& out) {
  if (!j.is_number()) source.fail(path, "must be a number (got " + describe(j) + ")");
  const double v = j.get<double>();
  if (!(std::abs(v) <= kMaxMagnitude)) {
    source.fail(path, "must be a number from -1e6 to 1e6 (got " + number_text(v) + ")");
  }
  out = static_cast<float>(v);
}
void to_value(const Source& source, const Json& j, const std::string& path, bool& out) {
  if (!j.is_boolean()) source.fail(path, "must be true or false (got " + describe(j) + ")");
  out = j.get<bool>();
}
void to_value(const Source& source, const Json& j, const std::string& path, std::string& out) {
  if (!j.is_string()) source.fail(path, "must be a string (got " + describe(j) + ")");
  out = j.get<std::string>();
}
void to_value(const Source& source, const Json& j, const std::string& path, glm::vec3& out) {
  if (!j.is_array() || j.size() != 3) {
    source.fail(path, "must be an array of 3 numbers (got " + describe(j) + ")");
  }
  for (int i = 0; i < 3; ++i) {
    to_value(source, j[static_cast<std::size_t>(i)], index_path(path, static_cast<std::size_t>(i)),
             out[i]);
  }
}

// An array of min_size to max_size values; `what` names them ("legs").
void require_array(const Source& source, const Json& j, const std::string& path,
                   std::size_t min_size, std::size_t max_size, const std::string& what) {
  const std::string rule =
      "must hold " + std::to_string(min_size) + " to " + std::to_string(max_size) + " " + what;
  if (!j.is_array()) source.fail(path, rule + " (got " + describe(j) + ")");
  if (j.size() < min_size || j.size() > max_size) {
    source.fail(path, rule + " (got " + std::to_string(j.size()) + ")");
  }
}

// One JSON object of the format: refuses anything but an object with the given keys.
class ObjectReader {
 public:
  ObjectReader(const Source& source, const Json& json, std::string path,
               std::initializer_list<std::string_view> keys)
      : ObjectReader(source, json, std::move(path),
                     std::span<const std::string_view>(keys.begin(), keys.size())) {}
  ObjectReader(const Source& source, const Json& json, std::string path,
               std::span<const std::string_view> keys)
      : source_(source), json_(json), path_(std::move(path)) {
    if (!json.is_object()) source.fail(path_, "must be an object (got " + describe(json) + ")");
    for (auto it = json.begin(); it != json.end(); ++it) {
      if (std::find(keys.begin(), keys.end(), it.key()) != keys.end()) continue;
      std::string expected;
      for (const std::string_view key : keys) {
        if (!expected.empty()) expected += ", ";
        expected += key;
      }
      source.fail(path_ + "/" + core::json_pointer_token(it.key()),
                  "unknown key (expected one of: " + expected + ")");
    }
  }

  const Source& source() const { return source_; }
  std::string path_of(std::string_view key) const { return path_ + "/" + std::string(key); }

  const Json* find(std::string_view key) const {
    const auto it = json_.find(std::string(key));
    return it == json_.end() ? nullptr : &*it;
  }
  const Json& require(std::string_view key) const {
    const Json* j = find(key);
    if (j == nullptr) source_.fail(path_of(key), "required key is missing");
    return *j;
  }
  /// The value of an optional key, when it is there.
  template <class T>
  void read(std::string_view key, T& out) const {
    if (const Json* j = find(key)) to_value(source_, *j, path_of(key), out);
  }
  template <class T>
  void read_required(std::string_view key, T& out) const {
    to_value(source_, require(key), path_of(key), out);
  }
  /// The object of an optional key, when it is there.
  std::optional<ObjectReader> object(std::string_view key,
                                     std::initializer_list<std::string_view> keys) const {
    return object(key, std::span<const std::string_view>(keys.begin(), keys.size()));
  }
  std::optional<ObjectReader> object(std::string_view key,
                                     std::span<const std::string_view> keys) const {
    const Json* j = find(key);
    if (j == nullptr) return std::nullopt;
    return ObjectReader(source_, *j, path_of(key), keys);
  }

 private:
  const Source& source_;
  const Json& json_;
  std::string path_;
};

void check_format(const Source& source, const Json& document) {
  const auto format = document.find("format");
  if (format == document.end()) source.fail("/format", "required key is missing");
  if (!format->is_string() || format->get_ref<const std::string&>() != kFormat) {
    source.fail("/format",
                "must be \"" + std::string(kFormat) + "\" (got " + describe(*format) + ")");
  }
  const auto version = document.find("version");
  if (version == document.end()) source.fail("/version", "required key is missing");
  if (!version->is_number_integer()) {
    source.fail("/version", "must be the integer " + std::to_string(kVersion) + " (got " +
                                describe(*version) + ")");
  }
  if (*version != kVersion) {
    source.fail("/version", "unsupported version " + version->dump() +
                                " (this build reads version " + std::to_string(kVersion) + ")");
  }
}

// A section of float keys, each bound to a member: the one list the reader (allowed keys, values)
// and the writer both use, so the two cannot drift apart.
template <class Owner>
struct FloatKey {
  std::string_view key;
  float Owner::*member;
};

constexpr std::array<FloatKey<SpiderConfig>, 2> kBodyKeys{
    {{"radius", &SpiderConfig::body_radius}, {"rest_height", &SpiderConfig::rest_height}}};
constexpr std::array<FloatKey<StepSettings>, 10> kStepKeys{
    {{"threshold", &StepSettings::threshold},
     {"height", &StepSettings::height},
     {"duration", &StepSettings::duration},
     {"min_duration", &StepSettings::min_duration},
     {"speed_for_half_duration", &StepSettings::speed_for_half_duration},
     {"lead_seconds", &StepSettings::lead_seconds},
     {"lead_max_fraction", &StepSettings::lead_max_fraction},
     {"overreach_fraction", &StepSettings::overreach_fraction},
     {"cast_up", &StepSettings::cast_up},
     {"cast_down", &StepSettings::cast_down}}};
constexpr std::array<FloatKey<GaitSettings>, 5> kGaitKeys{
    {{"max_airborne_fraction", &GaitSettings::max_airborne_fraction},
     {"group_join_fraction", &GaitSettings::group_join_fraction},
     {"rest_tolerance", &GaitSettings::rest_tolerance},
     {"rest_speed", &GaitSettings::rest_speed},
     {"rest_angular_speed", &GaitSettings::rest_angular_speed}}};
constexpr std::array<FloatKey<DynamicsParams>, 3> kDynamicsKeys{
    {{"frequency_hz", &DynamicsParams::frequency_hz},
     {"damping", &DynamicsParams::damping},
     {"response", &DynamicsParams::response}}};
constexpr std::array<FloatKey<SpiderConfig>, 3> kSpeedKeys{{{"walk", &SpiderConfig::walk_speed},
                                                            {"run", &SpiderConfig::run_speed},
                                                            {"turn", &SpiderConfig::turn_speed}}};

// Reads the optional object `section` of parent, allowing exactly the table's keys.
template <class Owner, std::size_t N>
void read_floats(const ObjectReader& parent, std::string_view section,
                 const std::array<FloatKey<Owner>, N>& keys, Owner& out) {
  std::array<std::string_view, N> names{};
  for (std::size_t i = 0; i < N; ++i) names[i] = keys[i].key;
  if (const auto object = parent.object(section, names)) {
    for (const FloatKey<Owner>& k : keys) object->read(k.key, out.*k.member);
  }
}

void read_bones(const ObjectReader& leg, LegLayout& out) {
  const Json& bones = leg.require("bones");
  const std::string path = leg.path_of("bones");
  require_array(leg.source(), bones, path, kMinLegBones, kMaxLegBones, "bones");
  out.bone_count = static_cast<int>(bones.size());
  out.bone_lengths.fill(0.0f);
  for (std::size_t b = 0; b < bones.size(); ++b) {
    const ObjectReader bone(leg.source(), bones[b], index_path(path, b), {"length"});
    bone.read_required("length", out.bone_lengths[b]);
  }
}

void read_legs(const ObjectReader& root, SpiderConfig& config) {
  const Json& legs = root.require("legs");
  const std::string path = root.path_of("legs");
  require_array(root.source(), legs, path, kMinLegs, kMaxLegs, "legs");
  config.leg_count = static_cast<int>(legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const ObjectReader leg(root.source(), legs[i], index_path(path, i),
                           {"hip", "home", "bones", "knee", "coxa", "tip_clearance"});
    LegLayout& out = config.legs[i];
    out = LegLayout{};
    leg.read_required("hip", out.hip_local);
    leg.read_required("home", out.home_local);
    read_bones(leg, out);
    leg.read("knee", out.knee_direction);
    leg.read("coxa", out.coxa);
    leg.read("tip_clearance", out.tip_clearance);
  }
}

void read_dynamics(const ObjectReader& root, SpiderConfig& config) {
  if (const auto d = root.object("dynamics", {"position", "height", "orientation"})) {
    read_floats(*d, "position", kDynamicsKeys, config.position_dynamics);
    read_floats(*d, "height", kDynamicsKeys, config.height_dynamics);
    read_floats(*d, "orientation", kDynamicsKeys, config.orientation_dynamics);
  }
}

// Per leg, hip to tip, 1 to kMaxLegBones + 1 joint names; none at all, or one chain per leg.
void read_rig_legs(const Source& source, const Json& legs, const std::string& path, int leg_count,
                   std::vector<std::vector<std::string>>& out) {
  if (!legs.is_array()) {
    source.fail(path, "must be an array of joint name arrays (got " + describe(legs) + ")");
  }
  if (!legs.empty() && legs.size() != static_cast<std::size_t>(leg_count)) {
    source.fail(path, "must be empty or hold one joint chain per leg (" +
                          std::to_string(leg_count) + ") (got " + std::to_string(legs.size()) +
                          ")");
  }
  out.assign(legs.size(), {});
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::string chain_path = index_path(path, i);
    require_array(source, legs[i], chain_path, 1, kMaxLegBones + 1, "joint names");
    for (std::size_t j = 0; j < legs[i].size(); ++j) {
      std::string name;
      to_value(source, legs[i][j], index_path(chain_path, j), name);
      if (name.empty()) source.fail(index_path(chain_path, j), "must not be empty");
      out[i].push_back(std::move(name));
    }
  }
}

RigBinding read_rig(const ObjectReader& root, int leg_count) {
  RigBinding rig;
  if (const auto r = root.object("rig", {"model", "body", "legs"})) {
    r->read("model", rig.model);
    r->read("body", rig.body_joint);
    if (const Json* legs = r->find("legs")) {
      read_rig_legs(root.source(), *legs, r->path_of("legs"), leg_count, rig.leg_joints);
    }
  }
  return rig;
}

CreatureHandle read_creature(const Source& source, const Json& document) {
  if (!document.is_object()) {
    source.fail("", "must be a JSON object (got " + describe(document) + ")");
  }
  check_format(source, document);  // first: a newer version may have keys this one does not know
  const ObjectReader root(source, document, "",
                          {"format", "version", "name", "body", "legs", "step", "gait", "dynamics",
                           "speeds", "climbing", "rig"});
  std::string name;
  root.read("name", name);
  SpiderConfig config;
  root.read("climbing", config.climbing);
  read_floats(root, "body", kBodyKeys, config);
  read_legs(root, config);
  read_floats(root, "step", kStepKeys, config.step);
  read_floats(root, "gait", kGaitKeys, config.gait);
  read_dynamics(root, config);
  read_floats(root, "speeds", kSpeedKeys, config);
  RigBinding rig = read_rig(root, config.leg_count);
  try {
    return make_creature(config, std::move(name), std::move(rig));
  } catch (const ConfigError& e) {
    source.fail(e.key_path(), e.reason());
  } catch (const Error& e) {
    source.fail("", core::printable_excerpt(e.what(), 4 * kMaxQuotedChars));
  }
}

// --- A creature to JSON text ---

// The shortest decimal that reads back as the same float (0.22f as 0.22, not 0.2199999988079071).
Json float_json(float value) {
  char text[32];
  const auto written = std::to_chars(text, text + sizeof(text), value);
  double shortest = 0.0;
  const auto read = std::from_chars(text, written.ptr, shortest);
  const bool exact =
      written.ec == std::errc() && read.ec == std::errc() && static_cast<float>(shortest) == value;
  return Json(exact ? shortest : static_cast<double>(value));
}

Json vec3_json(const glm::vec3& v) {
  return Json::array({float_json(v.x), float_json(v.y), float_json(v.z)});
}

template <class Owner, std::size_t N>
Json floats_json(const std::array<FloatKey<Owner>, N>& keys, const Owner& in) {
  Json j = Json::object();
  for (const FloatKey<Owner>& k : keys) j[std::string(k.key)] = float_json(in.*k.member);
  return j;
}

Json leg_json(const LegLayout& leg) {
  Json j = Json::object();
  j["hip"] = vec3_json(leg.hip_local);
  j["home"] = vec3_json(leg.home_local);
  Json bones = Json::array();
  const int bone_count = std::clamp(leg.bone_count, 0, kMaxLegBones);
  for (int b = 0; b < bone_count; ++b) {
    Json bone = Json::object();
    bone["length"] = float_json(leg.bone_lengths[static_cast<std::size_t>(b)]);
    bones.push_back(std::move(bone));
  }
  j["bones"] = std::move(bones);
  j["knee"] = vec3_json(leg.knee_direction);
  j["coxa"] = leg.coxa;
  j["tip_clearance"] = float_json(leg.tip_clearance);
  return j;
}

Json rig_json(const RigBinding& rig) {
  Json j = Json::object();
  j["model"] = rig.model;
  j["body"] = rig.body_joint;
  j["legs"] = Json::array();
  for (const auto& chain : rig.leg_joints) j["legs"].push_back(chain);
  return j;
}

Json creature_document(const CreatureDefinition& creature) {
  const SpiderConfig& c = creature.config;
  Json legs = Json::array();
  for (int i = 0; i < std::clamp(c.leg_count, 0, kMaxLegs); ++i) {
    legs.push_back(leg_json(c.legs[static_cast<std::size_t>(i)]));
  }
  Json j = Json::object();
  j["format"] = std::string(kFormat);
  j["version"] = kVersion;
  j["name"] = creature.name;
  j["body"] = floats_json(kBodyKeys, c);
  j["legs"] = std::move(legs);
  j["step"] = floats_json(kStepKeys, c.step);
  j["gait"] = floats_json(kGaitKeys, c.gait);
  j["dynamics"] = {{"position", floats_json(kDynamicsKeys, c.position_dynamics)},
                   {"height", floats_json(kDynamicsKeys, c.height_dynamics)},
                   {"orientation", floats_json(kDynamicsKeys, c.orientation_dynamics)}};
  j["speeds"] = floats_json(kSpeedKeys, c);
  // Written only when set, so files of ground walkers read and write as before.
  if (c.climbing) j["climbing"] = true;
  j["rig"] = rig_json(creature.rig);
  return j;
}

// Layout: a value that nests at most two levels deep and fits the line is written on it
// ("hip": [0.1, 0.0, 0.2]); anything else one member per line, indented by two spaces.
std::string scalar_text(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

int nesting(const Json& j) {
  if (!j.is_structured()) return 0;
  int deepest = 0;
  for (const Json& child : j) deepest = std::max(deepest, nesting(child));
  return deepest + 1;
}

std::string one_line(const Json& j) {
  if (!j.is_structured()) return scalar_text(j);
  const bool object = j.is_object();
  std::string out = object ? "{" : "[";
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it != j.begin()) out += ", ";
    if (object) out += scalar_text(Json(it.key())) + ": ";
    out += one_line(*it);
  }
  return out + (object ? "}" : "]");
}

void write_value(const Json& j, std::size_t indent, std::string& out) {
  if (!j.is_structured() || j.empty()) {
    out += one_line(j);
    return;
  }
  const bool object = j.is_object();
  const std::string inner(indent + 2, ' ');
  out += object ? "{\n" : "[\n";
  for (auto it = j.begin(); it != j.end(); ++it) {
    std::string line = inner;
    if (object) line += scalar_text(Json(it.key())) + ": ";
    const std::string value = one_line(*it);
    out += line;
    if (nesting(*it) <= 2 && line.size() + value.size() + 1 <= static_cast<std::size_t>(kColumns)) {
      out += value;
    } else {
      write_value(*it, indent + 2, out);
    }
    out += std::next(it) == j.end() ? "\n" : ",\n";
  }
  out += std::string(indent, ' ') + (object ? "}" : "]");
}

}  // namespace

CreatureHandle parse_creature_json(std::string_view text, const std::string& file) {
  const Source source(file);
  try {
    return read_creature(source, parse_document(source, text));
  } catch (const Json::exception& e) {  // not expected: every check above comes first
    source.fail("", core::printable_excerpt(e.what(), 4 * kMaxQuotedChars));
  }
}

CreatureHandle load_creature_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const std::string file = path.string();
  const Source source(file);
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found) source.fail("", "no such file");
  if (error) source.fail("", "cannot be read: " + error.message());
  if (status.type() == fs::file_type::directory) source.fail("", "is a directory, not a file");
  if (status.type() != fs::file_type::regular) source.fail("", "is not a regular file");
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) source.fail("", "cannot be read: " + error.message());
  if (size > kMaxCreatureFileBytes) {
    source.fail("", "is " + std::to_string(size) + " bytes; creature files are at most " +
                        std::to_string(kMaxCreatureFileBytes) + " bytes");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) source.fail("", "cannot be opened: " + std::generic_category().message(errno));
  // One byte more than the size, to notice a file that grew since.
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) source.fail("", "cannot be read");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > size) source.fail("", "changed while it was read");
  return parse_creature_json(text, file);
}

std::string creature_to_json(const CreatureDefinition& creature) {
  std::string out;
  write_value(creature_document(creature), 0, out);
  return out + "\n";
}

}  // namespace skitter::anim
