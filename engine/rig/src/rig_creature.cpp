#include "skitter/rig/rig_creature.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "skitter/anim/creature_file.hpp"
#include "skitter/rig/rig_bind_error.hpp"

namespace skitter::rig {

float size_scale(const BoundRig& rig) {
  return rig.leg_length_mean / kBuiltInLegLength;
}

anim::SpiderConfig derive_config(const BoundRig& rig) {
  anim::SpiderConfig config = anim::default_spider_config(4);
  const float s = size_scale(rig);
  config.leg_count = static_cast<int>(rig.legs.size());
  config.legs = {};
  float radius = 0.25f * rig.leg_length_mean;
  for (std::size_t i = 0; i < rig.legs.size(); ++i) {
    config.legs[i] = rig.legs[i].layout;
    const glm::vec3 h = rig.legs[i].layout.hip_local;
    radius = std::max(radius, glm::length(glm::vec3(h.x, 0.0f, h.z)));
  }
  config.body_radius = radius;
  config.rest_height = rig.rest_height;
  anim::StepSettings& step = config.step;
  step.threshold *= s;
  step.height *= s;
  step.speed_for_half_duration *= s;
  step.cast_up *= s;
  step.cast_down *= s;
  config.gait.rest_tolerance *= s;
  config.gait.rest_speed *= s;
  config.walk_speed *= s;
  config.run_speed *= s;
  try {
    config.validate();
  } catch (const anim::ConfigError& e) {
    throw RigBindError(rig.model, std::string("the derived creature is invalid: ") + e.what());
  }
  return config;
}

namespace {

using Json = nlohmann::json;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw anim::CreatureFileError(path.string(), "", "no such file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The `rig` section's names, checked only as far as binding needs; the full creature-file checks
// run on the merged file.
anim::RigBinding rig_names(const Json& file, const std::string& name) {
  anim::RigBinding names;
  if (!file.is_object() || !file.contains("rig")) return names;
  const Json& r = file["rig"];
  auto fail = [&](const std::string& key, const std::string& why) {
    throw anim::CreatureFileError(name, key, why);
  };
  if (!r.is_object()) fail("/rig", "must be an object");
  if (r.contains("body")) {
    if (!r["body"].is_string()) fail("/rig/body", "must be a string");
    names.body_joint = r["body"].get<std::string>();
  }
  if (r.contains("legs")) {
    if (!r["legs"].is_array()) fail("/rig/legs", "must be an array of arrays of strings");
    for (std::size_t i = 0; i < r["legs"].size(); ++i) {
      const Json& leg = r["legs"][i];
      std::vector<std::string> patterns;
      if (!leg.is_array()) fail("/rig/legs/" + std::to_string(i), "must be an array of strings");
      for (const Json& p : leg) {
        if (!p.is_string()) fail("/rig/legs/" + std::to_string(i), "must be an array of strings");
        patterns.push_back(p.get<std::string>());
      }
      names.leg_joints.push_back(std::move(patterns));
    }
  }
  return names;
}

}  // namespace

RigCreature bind_creature(const assets::Model& model,
                          const std::optional<std::filesystem::path>& creature_file) {
  Json file = Json::object();
  std::string file_name;
  if (creature_file) {
    file_name = creature_file->string();
    const std::string text = read_text(*creature_file);
    try {
      // Duplicate keys, syntax and everything else are reported by the full parse below.
      file = Json::parse(text);
    } catch (const Json::exception&) {
      anim::parse_creature_json(text, file_name);  // throws the file's own, precise error
      throw;
    }
  }
  RigCreature out;
  const anim::RigBinding names = rig_names(file, file_name);
  out.rig = bind_rig(model, names);
  anim::SpiderConfig config = derive_config(out.rig);

  anim::RigBinding bound;
  bound.model = model.source_name;
  bound.body_joint = out.rig.body_joint;
  for (const BoundLeg& leg : out.rig.legs) bound.leg_joints.push_back(leg.joints);
  std::string name = std::filesystem::path(model.source_name).stem().string();
  const anim::CreatureHandle derived = anim::make_creature(config, name, bound);
  if (!creature_file) {
    out.creature = derived;
    return out;
  }
  Json merged = Json::parse(anim::creature_to_json(*derived));
  merged.merge_patch(file);
  const anim::CreatureHandle parsed = anim::parse_creature_json(merged.dump(), file_name);
  // The definition keeps the joints actually bound (exact names), whatever patterns named them.
  out.creature = anim::make_creature(parsed->config, parsed->name, bound);
  return out;
}

}  // namespace skitter::rig
