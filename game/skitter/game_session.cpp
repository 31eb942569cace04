#include "game_session.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "skitter/anim/creature_file.hpp"
#include "skitter/anim/spider_pose_blend.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/core/split_mix64.hpp"
#include "spider_gltf.hpp"
#include "spider_mesh.hpp"

namespace skitter::game {

namespace {

constexpr float kTwoPi = 6.28318530717958647692f;
constexpr float kCrowdSpacing = 2.5f;  // metres between neighbours in a ring
constexpr float kCrowdMargin = 3.0f;   // metres kept free at the terrain's edge

float wrap_angle(float a) {
  a = std::fmod(a + 0.5f * kTwoPi, kTwoPi);
  if (a < 0.0f) a += kTwoPi;
  return a - 0.5f * kTwoPi;
}

// The skinned spider mesh of a rig-driven config as a loaded model (glb bytes in memory).
assets::Model generate_model(const anim::SpiderConfig& config, const anim::SpiderRig& rig,
                             const std::string& name) {
  const spider_asset::SpiderMesh mesh = spider_asset::build_spider_mesh(config, rig);
  const std::vector<std::uint8_t> glb = spider_asset::write_spider_glb(rig, mesh);
  return assets::load_gltf_from_memory(
      std::as_bytes(std::span<const std::uint8_t>(glb.data(), glb.size())), name, {});
}

// Keeps only the triangles skinned to the body and head (rig joints 0 and 1) and drops the skin,
// leaving a static body mesh in the body frame.
void keep_body_only(assets::Model& model) {
  for (assets::Mesh& mesh : model.meshes) {
    for (assets::Primitive& p : mesh.primitives) {
      if (!p.is_skinned()) continue;
      auto body_vertex = [&](std::uint32_t v) {
        for (int k = 0; k < 4; ++k) {
          if (p.weights[v][k] > 0.0f && p.joints[v][k] > anim::kRigHeadJoint) return false;
        }
        return true;
      };
      std::vector<std::uint32_t> kept;
      for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        if (body_vertex(p.indices[t]) && body_vertex(p.indices[t + 1]) &&
            body_vertex(p.indices[t + 2])) {
          kept.insert(kept.end(), p.indices.begin() + static_cast<std::ptrdiff_t>(t),
                      p.indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
        }
      }
      p.indices = std::move(kept);
      p.joints.clear();
      p.weights.clear();
    }
  }
  for (assets::Node& node : model.nodes) node.skin = -1;
}

}  // namespace

std::filesystem::path spider_asset_path(const std::filesystem::path& asset_dir, int legs) {
  return asset_dir / ("spider_" + std::to_string(legs) + "legs.glb");
}

float yaw_of(const glm::quat& orientation) {
  const glm::vec3 forward = orientation * glm::vec3(0, 0, 1);
  return std::atan2(forward.x, forward.z);
}

bool rig_supports(const anim::SpiderConfig& config) {
  for (int i = 0; i < config.leg_count; ++i) {
    const anim::LegLayout& leg = config.legs[static_cast<std::size_t>(i)];
    if (leg.bone_count != 3 || !leg.has_coxa()) return false;
  }
  return true;
}

namespace {

// Equal body size and legs: the same mesh and rig fit both.
bool same_layout(const anim::SpiderConfig& a, const anim::SpiderConfig& b) {
  if (a.leg_count != b.leg_count || a.body_radius != b.body_radius) return false;
  for (int i = 0; i < a.leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (a.legs[k] != b.legs[k]) return false;
  }
  return true;
}

}  // namespace

bool uses_builtin_spider_mesh(const anim::SpiderConfig& config) {
  if (config.leg_count != 4 && config.leg_count != 6 && config.leg_count != 8) return false;
  const anim::SpiderConfig builtin = anim::default_spider_config(config.leg_count);
  return same_layout(config, builtin);
}

GameSession::GameSession(render::Renderer& renderer, const GameConfig& config)
    : renderer_(&renderer),
      config_(config),
      world_(build_world_geometry(config.seed)),
      collider_(world_collider(world_)),
      world_scene_(renderer, world_),
      camera_(FollowCameraSettings{}, glm::vec3(demo_start().x, 0.5f, demo_start().y),
              demo_start_yaw()) {
  if (config.crowd < 0 || config.crowd > kMaxCrowd) {
    throw std::invalid_argument("crowd must be in 0.." + std::to_string(kMaxCrowd));
  }
  if (config.threads < 0 || config.threads > core::WorkerPool::kMaxThreads) {
    throw std::invalid_argument("threads must be in 0.." +
                                std::to_string(core::WorkerPool::kMaxThreads));
  }
  pool_ = std::make_unique<core::WorkerPool>(config.threads);
  context_.ground = &collider_;
  context_.pool = pool_.get();
  anim::add_locomotion_systems(schedule_, context_);
  if (config_.creature_file) {
    creature_stamp_ = stamp_creature_file();
    if (!config_.model_file) config_.model_file = rig::model_named_in(*config_.creature_file);
  }
  if (config_.model_file) {
    load_model();
  } else if (config_.creature_file) {
    const anim::CreatureHandle definition = anim::load_creature_file(*config_.creature_file);
    player_drawing_ = make_drawing(definition->config);
    player_ = anim::spawn_creature(registry_, definition, collider_, start_for(definition->config),
                                   demo_start_yaw());
    previous_pose_ = shown_pose_ = pose();
  } else {
    anim::SpiderConfig config = anim::default_spider_config(config_.legs);
    config.climbing = true;
    spawn_builtin(config_.legs, start_for(config), demo_start_yaw());
  }
  // A climber walks the climbing yard first, then the ground course.
  if (config.demo) {
    if (player_climbs()) {
      autopilot_.emplace(climbing_demo_course(world_));
    } else {
      autopilot_.emplace(demo_course());
    }
  }
  // The crowd walks the ground (it does not climb): round the ground course's start, away from
  // the climbing yard where a climbing player starts.
  const glm::vec2 ground_start = demo_start();
  spawn_crowd(config.crowd, glm::vec3(ground_start.x, 0.0f, ground_start.y));
  camera_ = FollowCamera(scaled_for_size(FollowCameraSettings{}, camera_scale_),
                         pose().body_position, demo_start_yaw());
}

GameSession::~GameSession() = default;

GameSession::SpiderAsset& GameSession::builtin_asset(int legs) {
  SpiderAsset& asset = spider_assets_[legs];
  if (!asset.view) {
    try {
      asset.model = std::make_unique<assets::Model>(
          assets::load_gltf(spider_asset_path(config_.asset_dir, legs)));
    } catch (const assets::LoadError& e) {
      spider_assets_.erase(legs);
      throw AssetError(std::string("spider asset: ") + e.what());
    }
    asset.view = std::make_unique<model::ModelView>(*renderer_, *asset.model);
  }
  return asset;
}

GameSession::Drawing GameSession::make_drawing(const anim::SpiderConfig& config) {
  Drawing drawing;
  if (rig_supports(config)) drawing.rig = std::make_unique<anim::SpiderRig>(config);
  if (drawing.rig && uses_builtin_spider_mesh(config)) {
    drawing.view = builtin_asset(config.leg_count).view.get();
    return drawing;
  }
  SpiderAsset generated;
  try {
    if (drawing.rig) {
      generated.model = std::make_unique<assets::Model>(
          generate_model(config, *drawing.rig, "generated creature mesh"));
    } else {
      // The rig drives coxa, femur and tibia only: generate a body of the creature's size on a
      // stand-in spider, keep the body, and draw the legs as lines.
      anim::SpiderConfig stand_in = anim::default_spider_config(4);
      stand_in.body_radius = config.body_radius;
      std::unique_ptr<anim::SpiderRig> rig;
      try {
        rig = std::make_unique<anim::SpiderRig>(stand_in);
      } catch (const anim::Error&) {
        stand_in = anim::default_spider_config(4);
        rig = std::make_unique<anim::SpiderRig>(stand_in);
      }
      generated.model =
          std::make_unique<assets::Model>(generate_model(stand_in, *rig, "generated body mesh"));
      keep_body_only(*generated.model);
    }
  } catch (const core::Error& e) {  // anim's or assets' error: the config or the mesh
    throw AssetError(std::string("generated creature mesh: ") + e.what());
  }
  generated.view = std::make_unique<model::ModelView>(*renderer_, *generated.model);
  drawing.view = generated.view.get();
  generated_.push_back(std::move(generated));
  return drawing;
}

glm::vec3 GameSession::start_for(const anim::SpiderConfig& config) const {
  if (config.climbing) return climbing_demo_start(world_);
  return glm::vec3(demo_start().x, 0.0f, demo_start().y);
}

bool GameSession::player_climbs() const {
  return registry_.get<anim::CreatureRef>(player_).definition->config.climbing;
}

anim::SpiderInput GameSession::demo_input() {
  if (!player_climbs()) return autopilot_->steer(control().controller);
  const anim::SpiderBody& b = body();
  return autopilot_->steer_climber(b.position(), b.orientation() * glm::vec3(0, 0, 1), b.up());
}

void GameSession::load_model() {
  auto bound = std::make_unique<BoundModel>();
  bound->model = std::make_unique<assets::Model>(assets::load_gltf(*config_.model_file));
  bound->creature =
      std::make_unique<rig::RigCreature>(rig::bind_creature(*bound->model, config_.creature_file));
  bound->retargeter = std::make_unique<rig::Retargeter>(*bound->model, bound->creature->rig);
  // Props not skinned to the rig would stand at the model's origin, away from the creature.
  bound->drawn = std::make_unique<assets::Model>(*bound->model);
  for (assets::Node& node : bound->drawn->nodes) {
    if (node.skin < 0) node.mesh = -1;
  }
  try {
    bound->view = std::make_unique<model::ModelView>(*renderer_, *bound->drawn);
  } catch (const model::ModelUploadError& e) {
    throw AssetError(bound->model->source_name + ": " + e.what());
  }
  player_ = anim::spawn_creature(registry_, bound->creature->creature, collider_,
                                 start_for(bound->creature->creature->config), demo_start_yaw());
  camera_scale_ = rig::size_scale(bound->creature->rig);
  model_ = std::move(bound);
  previous_pose_ = shown_pose_ = pose();
}

void GameSession::rebind_model() {
  // Everything that can throw comes before the player changes.
  auto next =
      std::make_unique<rig::RigCreature>(rig::bind_creature(*model_->model, config_.creature_file));
  auto retargeter = std::make_unique<rig::Retargeter>(*model_->model, next->rig);
  const int old_legs = pose().leg_count;
  anim::redefine_creature(registry_, player_, next->creature, collider_);
  model_->retargeter = std::move(retargeter);
  model_->creature = std::move(next);
  if (pose().leg_count != old_legs) previous_pose_ = shown_pose_ = pose();
}

void GameSession::spawn_builtin(int legs, const glm::vec3& position, float yaw) {
  // Everything that can throw comes before the old spider is replaced.
  // The game's built-in spider climbs: the world has walls, an overhang, an arch and a pillar.
  anim::SpiderConfig config = anim::default_spider_config(legs);
  config.climbing = true;
  Drawing drawing = make_drawing(config);
  const anim::CreatureHandle definition =
      anim::make_creature(config, "spider" + std::to_string(legs));
  if (!player_.is_null()) registry_.destroy(player_);
  player_ = anim::spawn_creature(registry_, definition, collider_, position, yaw);
  player_drawing_ = std::move(drawing);
  config_.legs = legs;
  previous_pose_ = shown_pose_ = pose();
}

void GameSession::spawn_crowd(int count, glm::vec3 centre) {
  if (count <= 0) return;
  const anim::SpiderConfig config = anim::default_spider_config(config_.legs);
  const anim::CreatureHandle definition =
      anim::make_creature(config, "spider" + std::to_string(config_.legs));
  crowd_drawing_ = make_drawing(config);
  // Rings around the player: ring r holds floor(2 pi r) spiders at radius r * spacing; the
  // spacing shrinks where the rings would leave the terrain.
  int rings = 0;
  for (int placed = 0; placed < count; ++rings) {
    placed += static_cast<int>(std::floor(kTwoPi * static_cast<float>(rings + 1)));
  }
  const float half = 0.5f * world_.terrain.size - kCrowdMargin;
  const float spacing = std::min(kCrowdSpacing, half / static_cast<float>(rings));
  core::SplitMix64 random{config_.seed * 0x2545F4914F6CDD1Dull + 7};
  crowd_.reserve(static_cast<std::size_t>(count));
  wander_.reserve(static_cast<std::size_t>(count));
  int ring = 1, slot = 0;
  for (int k = 0; k < count; ++k) {
    const int in_ring = static_cast<int>(std::floor(kTwoPi * static_cast<float>(ring)));
    const float angle =
        kTwoPi * (static_cast<float>(slot) + 0.5f * random.uniform()) / static_cast<float>(in_ring);
    const float radius = spacing * (static_cast<float>(ring) + 0.3f * (random.uniform() - 0.5f));
    const float x = std::clamp(centre.x + radius * std::sin(angle), -half, half);
    const float z = std::clamp(centre.z + radius * std::cos(angle), -half, half);
    const float yaw = kTwoPi * random.uniform();
    crowd_.push_back(
        anim::spawn_creature(registry_, definition, collider_, glm::vec3(x, 0.0f, z), yaw));
    const float turn = 0.1f + 0.3f * random.uniform();
    wander_.push_back(Wander{random.uniform() < 0.5f ? -turn : turn, 0.5f * random.uniform(),
                             0.05f + 0.2f * random.uniform(), kTwoPi * random.uniform()});
    if (++slot == in_ring) {
      slot = 0;
      ++ring;
    }
  }
  crowd_previous_.resize(crowd_.size());
  for (std::size_t k = 0; k < crowd_.size(); ++k) {
    crowd_previous_[k] = registry_.get<anim::CreaturePose>(crowd_[k]);
  }
}

void GameSession::steer_crowd(double t) {
  // Forward with a slowly varying turn; near the terrain's edge, back towards its middle.
  const float limit = 0.5f * world_.terrain.size - 2.0f * kCrowdMargin;
  for (std::size_t k = 0; k < crowd_.size(); ++k) {
    const Wander& w = wander_[k];
    auto& control = registry_.get<anim::CreatureControl>(crowd_[k]);
    const glm::vec3 p = control.controller.target_position();
    control.input.forward = 1.0f;
    if (std::max(std::abs(p.x), std::abs(p.z)) > limit) {
      const float home = std::atan2(-p.x, -p.z);
      const float off = wrap_angle(home - control.controller.target_yaw());
      control.input.turn = off > 0.0f ? -1.0f : 1.0f;  // positive turn lowers the yaw
    } else {
      control.input.turn =
          w.base_turn + w.wobble * std::sin(kTwoPi * w.wobble_hz * static_cast<float>(t) + w.phase);
    }
  }
}

const anim::CreatureDefinition& GameSession::creature() const {
  return *registry_.get<anim::CreatureRef>(player_).definition;
}
const anim::CreaturePose& GameSession::pose() const {
  return registry_.get<anim::CreaturePose>(player_);
}
const anim::CreatureControl& GameSession::control() const {
  return registry_.get<anim::CreatureControl>(player_);
}
const anim::SpiderBody& GameSession::body() const {
  return registry_.get<anim::SpiderBody>(player_);
}
const anim::CreatureLegs& GameSession::legs() const {
  return registry_.get<anim::CreatureLegs>(player_);
}

glm::vec3 GameSession::target_position() const {
  return control().controller.target_position();
}

GameSession::CreatureStamp GameSession::stamp_creature_file() const {
  CreatureStamp stamp;
  std::error_code ec;
  const std::filesystem::path& path = *config_.creature_file;
  stamp.time = std::filesystem::last_write_time(path, ec);
  if (ec) return CreatureStamp{};
  stamp.size = std::filesystem::file_size(path, ec);
  if (ec) return CreatureStamp{};
  stamp.exists = true;
  return stamp;
}

void GameSession::redefine_player(const anim::CreatureHandle& definition) {
  // A new mesh only when the body or the legs changed (the renderer frees nothing before it is
  // destroyed, so an edit of, say, the walk speed must not upload the creature again).
  const bool new_mesh = !same_layout(definition->config, config());
  Drawing drawing;
  if (new_mesh) drawing = make_drawing(definition->config);  // may throw: before anything changes
  const int old_legs = pose().leg_count;
  anim::redefine_creature(registry_, player_, definition, collider_);
  if (new_mesh) player_drawing_ = std::move(drawing);
  if (pose().leg_count != old_legs) previous_pose_ = shown_pose_ = pose();
}

void GameSession::poll_creature_file(double frame_seconds) {
  if (!config_.creature_file) return;
  since_poll_ += frame_seconds;
  if (since_poll_ < kCreaturePollSeconds) return;
  since_poll_ = 0.0;
  const CreatureStamp stamp = stamp_creature_file();
  if (stamp == creature_stamp_) return;
  creature_stamp_ = stamp;
  try {
    if (model_) {
      rebind_model();  // the file is merged over the model's derived creature again
    } else {
      redefine_player(anim::load_creature_file(*config_.creature_file));
    }
    creature_error_.clear();
    ++creature_reloads_;
  } catch (const std::exception& e) {
    // CreatureFileError, RigBindError, or an AssetError from the mesh: the old creature stays.
    creature_error_ = e.what();
    std::cerr << "skitter: " << creature_error_ << "\n";
  }
}

int GameSession::update(double frame_seconds, InputState& input) {
  poll_creature_file(frame_seconds);
  auto& player = registry_.get<anim::CreatureControl>(player_);
  player.input = autopilot_ ? demo_input() : input.spider_input();
  const int steps = clock_.advance(frame_seconds);
  for (int i = 0; i < steps; ++i) {
    previous_pose_ = pose();
    for (std::size_t k = 0; k < crowd_.size(); ++k) {
      crowd_previous_[k] = registry_.get<anim::CreaturePose>(crowd_[k]);
    }
    auto& control = registry_.get<anim::CreatureControl>(player_);
    if (autopilot_) control.input = demo_input();
    steer_crowd(clock_.simulated_seconds() + clock_.step_seconds());
    schedule_.run(registry_, clock_.step_seconds());
  }
  // Render between the last two steps.
  alpha_ = static_cast<float>(clock_.interpolation_alpha());
  anim::blend_poses(previous_pose_, pose(), alpha_, shown_pose_);
  const InputState::CameraDelta d = input.take_camera_delta();
  camera_.orbit(d.orbit_x, d.orbit_y);
  camera_.zoom(d.zoom);
  if (player_climbs()) {
    // On a wall or a ceiling "behind and above" is the body's, not the world's.
    camera_.update_on_surface(static_cast<float>(frame_seconds), shown_pose_.body_position,
                              shown_pose_.body_orientation * glm::vec3(0, 0, 1),
                              shown_pose_.body_orientation * glm::vec3(0, 1, 0));
  } else {
    camera_.update(static_cast<float>(frame_seconds), shown_pose_.body_position,
                   yaw_of(shown_pose_.body_orientation));
  }
  return steps;
}

void GameSession::add_creature(render::Scene& scene, const Drawing& drawing,
                               const anim::CreaturePose& pose) {
  if (drawing.rig) {
    // A pose that cannot be drawn (non-finite) keeps the last frame's matrices.
    if (anim::compute_joint_globals(*drawing.rig, pose, globals_)) {
      [[maybe_unused]] const bool skinned =
          anim::compute_skin_matrices(*drawing.rig, globals_, skin_);
      assert(skinned);  // both arrays hold kMaxRigJoints
    }
    drawing.view->add_to_scene_with_joints(
        scene, std::span<const glm::mat4>(skin_.data(),
                                          static_cast<std::size_t>(drawing.rig->joint_count)));
    return;
  }
  // A static body in the body frame and the legs as lines.
  const glm::mat4 placement =
      glm::translate(glm::mat4(1.0f), pose.body_position) * glm::mat4_cast(pose.body_orientation);
  drawing.view->add_to_scene_with_joints(scene, {}, placement);
  for (int i = 0; i < pose.leg_count; ++i) {
    const anim::LegChainPose& chain = pose.legs[static_cast<std::size_t>(i)];
    for (int j = 0; j + 1 < chain.joint_count; ++j) {
      const auto a = static_cast<std::size_t>(j);
      scene.add_line(chain.joints[a], chain.joints[a + 1], glm::vec3(0.15f, 0.15f, 0.17f));
    }
  }
}

void GameSession::fill_scene(render::Scene& scene, float aspect, bool debug_lines) {
  // Never inside geometry, never behind it: the eye stays on the creature's side of any surface.
  const CameraView v = camera_.clear_view(collider_, shown_pose_.body_position);
  // A small creature's camera comes closer than the spider's near plane allows.
  const float near = 0.05f * std::min(1.0f, camera_scale_);
  scene.camera = render::Camera::perspective(v.eye, v.target, v.up, 0.9f, aspect, near, 120.0f);
  world_scene_.add_to_scene(scene);
  if (model_) {
    // The shown (interpolated) pose drives the model's joints; apply() allocates nothing.
    model_->retargeter->apply(shown_pose_);
    model_->view->add_to_scene(scene, model_->retargeter->globals());
  } else {
    add_creature(scene, player_drawing_, shown_pose_);
  }
  // The crowd: the one uploaded spider, once per member with that member's joints.
  for (std::size_t k = 0; k < crowd_.size(); ++k) {
    anim::blend_poses(crowd_previous_[k], registry_.get<anim::CreaturePose>(crowd_[k]), alpha_,
                      crowd_shown_);
    add_creature(scene, crowd_drawing_, crowd_shown_);
  }
  if (!debug_lines) return;
  const anim::SpiderConfig& config = this->config();
  const anim::SpiderBody& body = this->body();
  const anim::CreatureLegs& legs = this->legs();
  auto cross = [&](const glm::vec3& p, float r, const glm::vec3& colour) {
    scene.add_line(p - glm::vec3(r, 0, 0), p + glm::vec3(r, 0, 0), colour);
    scene.add_line(p - glm::vec3(0, 0, r), p + glm::vec3(0, 0, r), colour);
    scene.add_line(p - glm::vec3(0, r, 0), p + glm::vec3(0, r, 0), colour);
  };
  const float cast_up = config.step.cast_up;
  for (int i = 0; i < config.leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const anim::LegFix& leg = legs.legs[k];
    const anim::LegChainPose& chain = shown_pose_.legs[k];
    const glm::vec3 home = body.to_world(config.legs[k].home_local);
    cross(home, 0.04f, glm::vec3(1, 1, 0));  // home point (yellow)
    scene.add_line(home + glm::vec3(0, cast_up, 0), leg.ground_target,
                   glm::vec3(0.3f, 0.6f, 1));  // ray
    cross(leg.support_point(), 0.05f,
          leg.airborne() ? glm::vec3(1, 0.2f, 0.2f) : glm::vec3(0.2f, 1, 0.2f));
    for (int j = 0; j + 1 < chain.joint_count; ++j) {  // IK chain (white)
      const auto a = static_cast<std::size_t>(j);
      scene.add_line(chain.joints[a], chain.joints[a + 1], glm::vec3(1));
    }
  }
  cross(target_position() + glm::vec3(0, config.rest_height, 0), 0.08f,
        glm::vec3(1, 0.5f, 0));  // the target
}

Tuning GameSession::tuning() const {
  const anim::SpiderConfig& c = config();
  return Tuning{c.position_dynamics, c.step, c.leg_count};
}

void GameSession::apply_tuning(const Tuning& t) {
  if (!config_.creature_file && !model_ && t.legs != config_.legs) {
    const glm::vec3 target = target_position();
    const float yaw = control().controller.target_yaw();
    spawn_builtin(t.legs, glm::vec3(target.x, 0.0f, target.z), yaw);
  }
  const anim::CreatureDefinition& current = creature();
  anim::SpiderConfig next = current.config;
  next.position_dynamics = t.body;
  next.step = t.step;
  // The rest tolerance (a gait setting the overlay does not show) must stay below the threshold.
  next.gait.rest_tolerance = std::min(next.gait.rest_tolerance, 0.5f * next.step.threshold);
  anim::redefine_creature(registry_, player_, anim::make_creature(next, current.name, current.rig),
                          collider_);
}

}  // namespace skitter::game
