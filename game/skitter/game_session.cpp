#include "game_session.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "skitter/anim/spider_pose_blend.hpp"
#include "skitter/assets/gltf_loader.hpp"

namespace skitter::game {

std::filesystem::path spider_asset_path(const std::filesystem::path& asset_dir, int legs) {
  return asset_dir / ("spider_" + std::to_string(legs) + "legs.glb");
}

float yaw_of(const glm::quat& orientation) {
  const glm::vec3 forward = orientation * glm::vec3(0, 0, 1);
  return std::atan2(forward.x, forward.z);
}

GameSession::GameSession(render::Renderer& renderer, const GameConfig& config)
    : renderer_(&renderer),
      config_(config),
      world_(build_world_geometry(config.seed)),
      collider_(world_.mesh),
      world_scene_(renderer, world_),
      camera_(FollowCameraSettings{}, glm::vec3(demo_start().x, 0.5f, demo_start().y),
              demo_start_yaw()) {
  anim::add_spider_systems(schedule_);
  if (config.demo) autopilot_.emplace(demo_course());
  spawn(config.legs, glm::vec3(demo_start().x, 0.0f, demo_start().y), demo_start_yaw());
  const anim::Spider& s = spider();
  camera_ = FollowCamera(FollowCameraSettings{}, s.pose().body_position, demo_start_yaw());
}

GameSession::~GameSession() = default;

void GameSession::spawn(int legs, const glm::vec3& position, float yaw) {
  // Everything that can throw comes before the old spider is replaced.
  const anim::SpiderConfig config = anim::default_spider_config(legs);
  SpiderAsset& asset = spider_assets_[legs];
  if (!asset.view) {
    try {
      asset.model = std::make_unique<assets::Model>(
          assets::load_gltf(spider_asset_path(config_.asset_dir, legs)));
    } catch (const assets::LoadError& e) {
      spider_assets_.erase(legs);
      throw AssetError(std::string("spider asset: ") + e.what());
    }
    asset.view = std::make_unique<view::ModelView>(*renderer_, *asset.model);
  }
  auto rig = std::make_unique<anim::SpiderRig>(config);
  if (!spider_entity_.is_null()) registry_.destroy(spider_entity_);
  spider_entity_ = anim::spawn_spider(registry_, config, collider_, position, yaw);
  spider_view_ = asset.view.get();
  rig_ = std::move(rig);
  config_.legs = legs;
  previous_pose_ = shown_pose_ = spider().pose();
}

anim::Spider& GameSession::spider_mut() {
  return registry_.get<anim::Spider>(spider_entity_);
}
const anim::Spider& GameSession::spider() const {
  return registry_.get<anim::Spider>(spider_entity_);
}

glm::vec3 GameSession::target_position() const {
  return spider().controller().target_position();
}

int GameSession::update(double frame_seconds, InputState& input) {
  anim::Spider& s = spider_mut();
  s.set_input(autopilot_ ? autopilot_->steer(s.controller()) : input.spider_input());
  const int steps = clock_.advance(frame_seconds);
  for (int i = 0; i < steps; ++i) {
    previous_pose_ = spider().pose();
    if (autopilot_) spider_mut().set_input(autopilot_->steer(spider().controller()));
    schedule_.run(registry_, clock_.step_seconds());
  }
  // Render between the last two steps.
  anim::blend_poses(previous_pose_, spider().pose(),
                    static_cast<float>(clock_.interpolation_alpha()), shown_pose_);
  const InputState::CameraDelta d = input.take_camera_delta();
  camera_.orbit(d.orbit_x, d.orbit_y);
  camera_.zoom(d.zoom);
  camera_.update(static_cast<float>(frame_seconds), shown_pose_.body_position,
                 yaw_of(shown_pose_.body_orientation));
  return steps;
}

void GameSession::fill_scene(render::Scene& scene, float aspect, bool debug_lines) {
  const CameraView v = camera_.view();
  scene.camera = render::Camera::perspective(v.eye, v.target, v.up, 0.9f, aspect, 0.05f, 120.0f);
  world_scene_.add_to_scene(scene);
  if (anim::compute_joint_globals(*rig_, shown_pose_, globals_)) {
    anim::compute_skin_matrices(*rig_, globals_, skin_);
  }
  spider_view_->add_to_scene_with_joints(
      scene, std::span<const glm::mat4>(skin_.data(), static_cast<std::size_t>(rig_->joint_count)));
  if (!debug_lines) return;
  const anim::Spider& s = spider();
  auto cross = [&](const glm::vec3& p, float r, const glm::vec3& colour) {
    scene.add_line(p - glm::vec3(r, 0, 0), p + glm::vec3(r, 0, 0), colour);
    scene.add_line(p - glm::vec3(0, 0, r), p + glm::vec3(0, 0, r), colour);
    scene.add_line(p - glm::vec3(0, r, 0), p + glm::vec3(0, r, 0), colour);
  };
  const float cast_up = s.config().step.cast_up;
  for (int i = 0; i < s.config().leg_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const anim::LegFix& leg = s.legs()[k];
    const anim::LegChainPose& chain = shown_pose_.legs[k];
    const glm::vec3 home = s.home_point(i);
    cross(home, 0.04f, glm::vec3(1, 1, 0));  // home point (yellow)
    scene.add_line(home + glm::vec3(0, cast_up, 0), leg.ground_target,
                   glm::vec3(0.3f, 0.6f, 1));  // ray
    cross(leg.support_point(), 0.05f,
          leg.airborne() ? glm::vec3(1, 0.2f, 0.2f) : glm::vec3(0.2f, 1, 0.2f));
    scene.add_line(chain.hip, chain.coxa_end, glm::vec3(1));  // IK chain (white)
    scene.add_line(chain.coxa_end, chain.knee, glm::vec3(1));
    scene.add_line(chain.knee, chain.foot, glm::vec3(1));
  }
  cross(target_position() + glm::vec3(0, s.config().rest_height, 0), 0.08f,
        glm::vec3(1, 0.5f, 0));  // the target
}

Tuning GameSession::tuning() const {
  const anim::Spider& s = spider();
  return Tuning{s.config().position_dynamics, s.config().step, s.config().leg_count};
}

void GameSession::apply_tuning(const Tuning& t) {
  if (t.legs != config_.legs) {
    const anim::Spider& s = spider();
    const glm::vec3 target = s.controller().target_position();
    const float yaw = s.controller().target_yaw();
    spawn(t.legs, glm::vec3(target.x, 0.0f, target.z), yaw);
  }
  anim::Spider& s = spider_mut();
  s.set_dynamics(t.body, s.config().height_dynamics, s.config().orientation_dynamics);
  s.set_step_settings(t.step);
}

}  // namespace skitter::game
