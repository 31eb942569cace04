// skitter-sim walk: runs one spider along a scripted course over generated terrain in fixed steps
// and reports the walk's quality metrics.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "autopilot.hpp"
#include "climb_room.hpp"
#include "commands.hpp"
#include "creature_args.hpp"
#include "json_number.hpp"
#include "skinned_feet.hpp"
#include "skitter/anim/spider.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/cli/args.hpp"
#include "skitter/cli/limits.hpp"
#include "skitter/core/atomic_file.hpp"
#include "skitter/core/quote.hpp"
#include "skitter/core/state_hash.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/physics/terrain.hpp"
#include "skitter/rig/retarget.hpp"
#include "skitter/rig/rig_creature.hpp"
#include "skitter/rig/walk_bake.hpp"
#include "walk_metrics.hpp"
#include "walk_path.hpp"
#include "world_geometry.hpp"

namespace skitter::sim {

namespace {

constexpr float kPi = 3.14159265358979323846f;

// How far the creature reaches beyond its course: the body lags and cuts corners, and its feet
// stand up to a leg's reach beyond its body's edge. Two such reaches keep every foothold probe on
// the terrain (the built-in creatures' courses fit the 64 m presets with room to spare).
float course_margin(const anim::SpiderConfig& config) {
  float reach = 0.0f;
  for (int i = 0; i < config.leg_count; ++i)
    reach = std::max(reach, config.legs[static_cast<std::size_t>(i)].reach());
  return 2.0f * (config.body_radius + reach);
}

// The heading change from `from` to `to`, wrapped into [-pi, pi), so an unwrapped yaw can follow
// a heading that jumps across +-pi.
// A string for a JSON report: quotes, backslashes and control bytes escaped.
std::string json_escape(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

float heading_delta(float from, float to) {
  float d = std::fmod(to - from + kPi, 2.0f * kPi);
  if (d < 0.0f) d += 2.0f * kPi;
  return d - kPi;
}

void write_trace_header(std::ostream& trace, int legs) {
  trace << "t,target_x,target_z,body_x,body_y,body_z,airborne";
  for (int i = 0; i < legs; ++i) {
    trace << ",foot" << i << "_x,foot" << i << "_y,foot" << i << "_z,foot" << i << "_planted";
  }
  trace << "\n";
}

void write_trace_row(std::ostream& trace, double t, const anim::Spider& spider) {
  const glm::vec3 target = spider.controller().target_position();
  const glm::vec3 body = spider.pose().body_position;
  trace << t << "," << target.x << "," << target.z << "," << body.x << "," << body.y << ","
        << body.z << "," << spider.airborne_count();
  for (int i = 0; i < spider.config().leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const glm::vec3 f = solved_contact(spider, k);
    trace << "," << f.x << "," << f.y << "," << f.z << "," << (spider.legs()[k].airborne() ? 0 : 1);
  }
  trace << "\n";
}

}  // namespace

int run_walk(const std::vector<std::string>& args, std::ostream& out) {
  const cli::Args cli(args,
                      {"legs", "creature", "model", "terrain", "path", "seconds", "hz", "seed",
                       "trace", "export-gltf"},
                      {"json", "explain", "climbing"});
  if (cli.help()) {
    out << kUsage;
    return 0;
  }
  // --model: the bound rig's procedural legs walk, and the course scales with its size.
  std::optional<assets::Model> model;
  std::optional<rig::RigCreature> rigged;
  // The model is --model, or the one the --creature file's rig.model names.
  std::optional<std::filesystem::path> model_file;
  if (cli.has("model")) {
    model_file = cli.required_text("model");
  } else if (cli.has("creature") &&
             !cli.has("legs")) {  // (--legs with --creature is refused below)
    model_file = rig::model_named_in(cli.required_text("creature"));
  }
  if (model_file) {
    if (cli.has("legs")) throw cli::UsageError("give --legs or --model, not both");
    if (cli.text("path", "line") == "demo") {
      throw cli::UsageError(
          "--path demo is the game's course in metres; use line, square or "
          "circle with --model (they scale with the creature)");
    }
    std::optional<std::filesystem::path> creature_file;
    if (cli.has("creature")) creature_file = cli.required_text("creature");
    model = assets::load_gltf(*model_file);
    rigged = rig::bind_creature(*model, creature_file);
    if (cli.has("explain")) (cli.has("json") ? std::cerr : out) << rig::explain(rigged->rig);
  } else if (cli.has("explain")) {
    throw cli::UsageError("--explain explains a --model's binding");
  } else if (cli.has("export-gltf")) {
    throw cli::UsageError("--export-gltf bakes a --model's walk");
  }
  anim::CreatureHandle creature = rigged ? rigged->creature : creature_from_args(cli);
  // --climbing: the same creature walking relative to the surface (SpiderConfig::climbing).
  if (cli.has("climbing") && !creature->config.climbing) {
    anim::CreatureDefinition climber = *creature;
    climber.config.climbing = true;
    creature = std::make_shared<const anim::CreatureDefinition>(std::move(climber));
  }
  const float course_scale = rigged ? rig::size_scale(rigged->rig) : 1.0f;
  const int legs = creature->config.leg_count;
  const std::string terrain_name = cli.text("terrain", "flat");
  if (terrain_name != "flat" && terrain_name != "hills" && terrain_name != "steps" &&
      terrain_name != "world" && terrain_name != "climb") {
    throw cli::UsageError("--terrain must be flat, hills, steps, world or climb (got " +
                          core::quoted_excerpt(terrain_name) + ")");
  }
  const std::string path_name = cli.text("path", "line");
  // The climbing room's courses, steered in the body's surface frame (climb_room.hpp).
  std::optional<ClimbCourse> climb_course;
  if (path_name == "climb" || path_name == "pillar") {
    if (terrain_name != "climb") {
      throw cli::UsageError("--path " + path_name + " is a course of --terrain climb");
    }
    if (rigged) throw cli::UsageError("--path " + path_name + " walks --legs or --creature");
    climb_course.emplace(path_name == "climb" ? ClimbCourseKind::kClimb : ClimbCourseKind::kPillar);
  } else if (terrain_name == "climb") {
    throw cli::UsageError("--terrain climb walks --path climb or pillar");
  }
  const PathShape shape = climb_course ? PathShape::kLine : path_shape_from_name(path_name);
  const double seconds = cli.number("seconds", 20.0);
  if (!(seconds > 0.0 && seconds <= 3600.0))
    throw cli::UsageError("--seconds must be in (0, 3600]");
  const double hz = cli.number("hz", 50.0);
  if (!(hz >= 10.0 && hz <= 2000.0)) throw cli::UsageError("--hz must be in [10, 2000]");
  const long long seed = cli.integer("seed", 1, 0, cli::kMaxSeed);
  const auto total_steps = static_cast<std::uint64_t>(std::llround(seconds * hz));
  if (total_steps < 1) throw cli::UsageError("--seconds * --hz must give at least one step");

  // Created before the walk, so an unwritable folder fails at once, before any output.
  std::optional<core::AtomicFile> trace_file;
  if (cli.has("trace")) {
    trace_file.emplace(cli.required_text("trace"));
    trace_file->stream() << std::setprecision(9);
  }
  std::optional<core::AtomicFile> bake_file;
  if (cli.has("export-gltf")) bake_file.emplace(cli.required_text("export-gltf"));

  const auto useed = static_cast<std::uint64_t>(seed);
  const anim::SpiderConfig& config = creature->config;
  // The demo course is steered by the game's autopilot, through the same input a player gives.
  // A climber walks the climbing demo course (the climbing yard, then the ground course), steered
  // in its surface frame.
  std::optional<game::Autopilot> autopilot;
  std::optional<game::WorldGeometry> world;
  const bool climbing_demo = shape == PathShape::kDemo && config.climbing;
  if (terrain_name == "world") world.emplace(game::build_world_geometry(useed));
  if (climbing_demo && !world) {
    throw cli::UsageError("--path demo with --climbing walks --terrain world");
  }
  const glm::vec3 climb_start = climbing_demo ? game::climbing_demo_start(*world) : glm::vec3(0.0f);
  std::vector<glm::vec2> demo_points{climbing_demo ? glm::vec2(climb_start.x, climb_start.z)
                                                   : game::demo_start()};
  if (shape == PathShape::kDemo) {
    if (climbing_demo) {
      autopilot.emplace(game::climbing_demo_course(*world));
    } else {
      autopilot.emplace(game::demo_course());
    }
    for (const game::CourseStep& s : autopilot->course()) {
      if (!s.on_surface) demo_points.push_back(s.waypoint.position);
    }
  }
  const WalkPath path = shape == PathShape::kDemo
                            ? WalkPath(demo_points)
                            : WalkPath(shape, config.walk_speed, course_scale);
  // Heightfields grow to hold a large creature's course; the game's world and the climbing room
  // are what they are.
  const float course_half_extent = path.half_extent() + course_margin(config);
  if (terrain_name == "world" && course_half_extent > 0.5f * physics::TerrainDesc::mixed(0).size) {
    throw cli::UsageError("this creature's course needs " + std::to_string(course_half_extent) +
                          " m from the centre, more than the world terrain's " +
                          std::to_string(0.5f * physics::TerrainDesc::mixed(0).size) +
                          " m; use --terrain flat, hills or steps, which grow to fit");
  }
  const physics::MeshCollider ground =
      terrain_name == "world"   ? game::world_collider(*world)
      : terrain_name == "climb" ? physics::MeshCollider(build_climb_room())
                                : physics::MeshCollider(physics::Heightfield(
                                      physics::terrain_desc_from_name(terrain_name, useed)
                                          .grown_to_cover(course_half_extent)));
  const PathSample start =
      climb_course ? PathSample{glm::vec2(climb_course->start().x, climb_course->start().z),
                                climb_course->start_yaw()}
      : shape == PathShape::kDemo ? PathSample{demo_points.front(), game::demo_start_yaw()}
                                  : path.sample(0.0f);
  // The climbing demo starts on the yard's floor, which a climber's short cast must reach.
  anim::Spider spider(creature, ground,
                      glm::vec3(start.position.x, climb_start.y, start.position.y), start.heading);
  WalkMetricsRecorder recorder(spider, ground);
  // --model: the solved pose drives the rig's joints every step (rig/retarget.hpp); the skinned
  // foot tips are measured, and with --export-gltf every step becomes a key of the bake.
  std::optional<rig::Retargeter> retargeter;
  std::optional<SkinnedFeetRecorder> skinned_feet;
  std::optional<rig::WalkClip> clip;
  if (rigged) {
    retargeter.emplace(*model, rigged->rig);
    retargeter->apply(spider.pose());
    skinned_feet.emplace(*model, rigged->rig, spider, *retargeter, ground);
    if (bake_file) {
      clip.emplace(*retargeter, static_cast<std::size_t>(total_steps) + 1);
      clip->record(*retargeter, 0.0f);
    }
  }

  const double step_seconds = 1.0 / hz;
  const float dt = static_cast<float>(step_seconds);
  float yaw = start.heading;
  float last_heading = start.heading;
  if (trace_file) {
    write_trace_header(trace_file->stream(), legs);
    write_trace_row(trace_file->stream(), 0.0, spider);
  }
  for (std::uint64_t i = 1; i <= total_steps; ++i) {
    const double t = static_cast<double>(i) * step_seconds;
    if (climb_course) {
      spider.set_input(climb_course->steer(spider));
    } else if (climbing_demo) {
      const anim::SpiderBody& b = spider.body();
      spider.set_input(
          autopilot->steer_climber(b.position(), b.orientation() * glm::vec3(0, 0, 1), b.up()));
    } else if (autopilot) {
      spider.set_input(autopilot->steer(spider.controller()));
    } else {
      const PathSample target = path.sample(static_cast<float>(t));
      yaw += heading_delta(last_heading, target.heading);
      last_heading = target.heading;
      spider.controller().set_target(glm::vec3(target.position.x, 0.0f, target.position.y), yaw);
    }
    spider.step(dt);
    const glm::vec3 body = spider.pose().body_position;
    recorder.record(spider, climb_course ? climb_course->path_error(body)
                                         : path.distance_to(glm::vec2(body.x, body.z)));
    if (retargeter) {
      retargeter->apply(spider.pose());
      skinned_feet->record(spider, *retargeter);
      if (clip) clip->record(*retargeter, static_cast<float>(t));
    }
    if (trace_file) write_trace_row(trace_file->stream(), t, spider);
  }
  if (trace_file) trace_file->commit();
  if (bake_file) {
    const std::vector<std::uint8_t> glb = rig::bake_walk_glb(cli.required_text("model"), *clip);
    bake_file->stream().write(reinterpret_cast<const char*>(glb.data()),
                              static_cast<std::streamsize>(glb.size()));
    bake_file->commit();
  }

  core::StateHash hash;
  spider.hash_state(hash);
  const WalkMetrics& m = recorder.metrics();
  const glm::vec3 body = spider.pose().body_position;
  std::uint64_t total_leg_steps = 0;
  for (const anim::LegFix& leg : spider.legs()) total_leg_steps += leg.step_count;

  // For --model walks: the target covered the whole course (one lap of a loop) and the body kept
  // to it within a leg length, and on the line ended within two step thresholds of its end.
  std::optional<bool> course_finished;
  if (autopilot) course_finished = autopilot->finished();
  if (climb_course) course_finished = climb_course->finished();
  if (rigged) {
    const float leg = rigged->rig.leg_length_mean;
    const bool covered = static_cast<float>(seconds) * config.walk_speed >= path.course_length();
    bool finished = covered && m.path_error_max < leg;
    if (shape == PathShape::kLine) {
      finished = finished &&
                 glm::length(glm::vec2(body.x, body.z) - path.end()) < 2.0f * config.step.threshold;
    }
    course_finished = finished;
  }
  std::string rig_json;
  if (rigged) {
    std::ostringstream r;
    r << ", \"rig\": {\"legs\": " << rigged->rig.legs.size() << ", \"joints_per_leg\": [";
    for (std::size_t i = 0; i < rigged->rig.legs.size(); ++i)
      r << (i ? ", " : "") << rigged->rig.legs[i].joints.size();
    r << "], \"leg_length_mean\": " << json_number(rigged->rig.leg_length_mean)
      << ", \"body_joint\": \"" << json_escape(rigged->rig.body_joint) << "\""
      << ", \"max_skinned_planted_slide\": " << json_number(skinned_feet->max_planted_slide())
      << ", \"max_skinned_foot_penetration\": "
      << json_number(skinned_feet->max_planted_penetration()) << "}";
    rig_json = r.str();
  }

  if (cli.has("json")) {
    out << "{\"steps\": " << m.steps << ", \"legs\": " << legs << ", \"terrain\": \""
        << terrain_name << "\", \"path\": \"" << path_name << "\", \"hz\": " << json_number(hz)
        << ", \"seconds\": " << json_number(seconds) << ", \"seed\": " << seed
        << ", \"leg_steps\": " << total_leg_steps
        << ", \"max_planted_slide\": " << json_number(m.max_planted_slide)
        << ", \"max_swing_fraction\": " << json_number(m.max_swing_fraction)
        << ", \"adjacent_swing_overlaps\": " << m.adjacent_swing_overlaps
        << ", \"body_height_error_max\": " << json_number(m.body_height_error_max)
        << ", \"body_height_samples\": " << m.body_height_samples
        << ", \"foot_penetration_max\": " << json_number(m.foot_penetration_max)
        << ", \"body_penetration_max\": " << json_number(m.body_penetration_max)
        << ", \"climbing\": " << (config.climbing ? "true" : "false")
        << ", \"max_up_surface_angle_deg\": " << json_number(m.max_up_surface_angle_deg)
        << ", \"seconds_on_wall\": " << json_number(static_cast<double>(m.steps_on_wall) / hz)
        << ", \"seconds_on_ceiling\": " << json_number(static_cast<double>(m.steps_on_ceiling) / hz)
        << ", \"detachments\": " << m.detachments
        << ", \"path_error_max\": " << json_number(m.path_error_max) << ", \"course_finished\": "
        << (course_finished ? (*course_finished ? "true" : "false") : "null")
        << ", \"final_body\": [" << json_number(body.x) << ", " << json_number(body.y) << ", "
        << json_number(body.z) << "]"
        << ", \"state_hash\": \"" << hash.hex() << "\", \"nan\": " << (m.nan ? "true" : "false")
        << rig_json << "}\n";
  } else {
    out << "steps " << m.steps << "\nleg_steps " << total_leg_steps << "\nmax_planted_slide "
        << m.max_planted_slide << "\nmax_swing_fraction " << m.max_swing_fraction
        << "\nadjacent_swing_overlaps " << m.adjacent_swing_overlaps << "\nbody_height_error_max "
        << m.body_height_error_max << "\nfoot_penetration_max " << m.foot_penetration_max
        << "\npath_error_max " << m.path_error_max << "\nstate_hash " << hash.hex() << "\nnan "
        << (m.nan ? "true" : "false") << "\n";
  }
  return m.nan ? 1 : 0;
}

}  // namespace skitter::sim
