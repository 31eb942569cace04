#pragma once
// One play session, independent of where its frames go: the world, the spider (an ECS entity
// stepped by the spider systems on the fixed-step clock), its skinned mesh driven by the rig, the
// follow camera, and what a frame shows. The window and headless front ends both drive this.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "autopilot.hpp"
#include "follow_camera.hpp"
#include "input_state.hpp"
#include "model_view.hpp"
#include "skitter/anim/spider_rig.hpp"
#include "skitter/anim/spider_systems.hpp"
#include "skitter/assets/model.hpp"
#include "skitter/core/fixed_step_clock.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "world_geometry.hpp"
#include "world_scene.hpp"

namespace skitter::game {

struct GameConfig {
  int legs = 4;                     // 4, 6 or 8
  std::uint64_t seed = 1;           // the terrain's hills
  std::filesystem::path asset_dir;  // where spider_{4,6,8}legs.glb are
  bool demo = false;                // the autopilot drives the built-in course
};

// The spider mesh file for a leg count, in asset_dir.
std::filesystem::path spider_asset_path(const std::filesystem::path& asset_dir, int legs);

// Tunables the overlay changes live.
struct Tuning {
  anim::DynamicsParams body{0.5f, 0.5f, 1.0f};
  anim::StepSettings step{};
  int legs = 4;
};

// The spider asset could not be loaded; the message names the file and the reason.
class AssetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GameSession {
 public:
  // Throws AssetError when the spider asset cannot be loaded.
  GameSession(render::Renderer& renderer, const GameConfig& config);
  ~GameSession();

  // Advances by a frame of frame_seconds: input (the autopilot's in demo mode), fixed steps,
  // camera. Returns the number of fixed steps run.
  int update(double frame_seconds, InputState& input);
  // Everything the frame shows, for a target of the given aspect ratio.
  void fill_scene(render::Scene& scene, float aspect, bool debug_lines);

  // Live tuning from the overlay; a different leg count rebuilds the spider where it stands.
  Tuning tuning() const;
  void apply_tuning(const Tuning& tuning);

  const anim::Spider& spider() const;
  glm::vec3 target_position() const;
  double simulated_seconds() const { return clock_.simulated_seconds(); }
  bool demo_finished() const { return autopilot_ && autopilot_->finished(); }

 private:
  void spawn(int legs, const glm::vec3& position, float yaw);
  anim::Spider& spider_mut();

  render::Renderer* renderer_;
  GameConfig config_;
  WorldGeometry world_;
  physics::MeshCollider collider_;
  WorldScene world_scene_;
  core::Registry registry_;
  core::SystemSchedule schedule_;
  core::FixedStepClock clock_;
  core::Entity spider_entity_{};
  // Each leg count's glb, loaded and uploaded the first time it is spawned and kept: the renderer
  // frees nothing before it is destroyed, so switching back and forth in the overlay must not
  // upload the spider again.
  struct SpiderAsset {
    std::unique_ptr<assets::Model> model;
    std::unique_ptr<view::ModelView> view;
  };
  std::map<int, SpiderAsset> spider_assets_;
  view::ModelView* spider_view_ = nullptr;  // the current leg count's, in spider_assets_
  std::unique_ptr<anim::SpiderRig> rig_;
  std::optional<Autopilot> autopilot_;
  FollowCamera camera_;
  anim::SpiderPose previous_pose_{};
  anim::SpiderPose shown_pose_{};
  std::array<glm::mat4, anim::kMaxRigJoints> globals_{};
  std::array<glm::mat4, anim::kMaxRigJoints> skin_{};
};

// The heading (yaw about +Y) a body orientation faces.
float yaw_of(const glm::quat& orientation);

}  // namespace skitter::game
