#include "skitter/rig/rig_creature.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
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
    // Feet stand on the ground at rest, also a leaf that the bind pose holds a little above it.
    config.legs[i].home_local.y = -rig.rest_height;
    const glm::vec3 h = rig.legs[i].layout.hip_local;
    radius = std::max(radius, glm::length(glm::vec3(h.x, 0.0f, h.z)));
  }
  config.body_radius = radius;
  config.rest_height = rig.rest_height;
  anim::StepSettings& step = config.step;
  // Room to step: a planted foot ends up about 1.3 step thresholds from its home point (the
  // threshold plus the landing lead) while the leg must stay within 90% of where it overreaches.
  // Rigs stand with far straighter legs than the spider (a mammal's are nearly straight), so the
  // body crouches (at most half its bind height) until every leg has room for at least half the
  // scaled threshold, and the threshold shrinks to the room there is.
  const float scaled_threshold = step.threshold * s;
  constexpr float kTravel = 1.3f;
  const float limit = 0.9f * step.overreach_fraction;
  auto room = [&](float crouch) {
    float least = std::numeric_limits<float>::infinity();
    for (int i = 0; i < config.leg_count; ++i) {
      const anim::LegLayout& leg = config.legs[static_cast<std::size_t>(i)];
      const glm::vec3 d =
          leg.home_local + glm::vec3(0.0f, crouch + leg.tip_clearance, 0.0f) - leg.hip_local;
      const float r = limit * leg.reach();
      const float horizontal = glm::length(glm::vec2(d.x, d.z));
      const float m = d.y * d.y < r * r ? std::sqrt(r * r - d.y * d.y) - horizontal : -r;
      least = std::min(least, m);
    }
    return least / kTravel;
  };
  float crouch = 0.0f;
  const float max_crouch = 0.5f * rig.rest_height;
  while (room(crouch) < 0.5f * scaled_threshold && crouch < max_crouch) {
    crouch = std::min(max_crouch, crouch + 0.01f * rig.rest_height);
  }
  if (!(room(crouch) > 0.1f * scaled_threshold)) {
    throw RigBindError(rig.model,
                       "the legs are too straight to step (no room within their reach "
                       "even with the body lowered by half)");
  }
  for (int i = 0; i < config.leg_count; ++i)
    config.legs[static_cast<std::size_t>(i)].home_local.y += crouch;
  config.rest_height -= crouch;
  step.threshold = std::min(scaled_threshold, room(crouch));
  step.height *= s;
  step.speed_for_half_duration *= s;
  step.cast_up *= s;
  step.cast_down *= s;
  config.gait.rest_tolerance = std::min(config.gait.rest_tolerance * s, 0.5f * step.threshold);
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

// The whole file as JSON; its syntax errors are the full parser's, precise ones.
Json parse_file(const std::filesystem::path& path) {
  const std::string text = read_text(path);
  try {
    return Json::parse(text);
  } catch (const Json::exception&) {
    anim::parse_creature_json(text, path.string());  // throws the file's own, precise error
    throw;
  }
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
  if (r.contains("model")) {
    if (!r["model"].is_string()) fail("/rig/model", "must be a string");
    names.model = r["model"].get<std::string>();
  }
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

std::optional<std::filesystem::path> model_named_in(const std::filesystem::path& creature_file) {
  const anim::RigBinding names = rig_names(parse_file(creature_file), creature_file.string());
  if (names.model.empty()) return std::nullopt;
  const std::filesystem::path model(names.model);
  return model.is_absolute() ? model : creature_file.parent_path() / model;
}

RigCreature bind_creature(const assets::Model& model,
                          const std::optional<std::filesystem::path>& creature_file) {
  Json file = Json::object();
  std::string file_name;
  if (creature_file) {
    file_name = creature_file->string();
    // Duplicate keys and everything else are reported by the full parse of the merged file below.
    file = parse_file(*creature_file);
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
