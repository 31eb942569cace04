#pragma once
// One play session, independent of where its frames go: the world, the creatures (the player's and
// an optional crowd, entities of one registry stepped by the locomotion systems on a worker pool
// at the fixed-step clock), their meshes driven by the rig, the follow camera, and what a frame
// shows. The window and headless front ends both drive this.
//
// The built-in spider climbs (SpiderConfig::climbing) and starts in the world's climbing yard; a
// creature that does not climb starts where the ground course does.
//
// The player's creature is the built-in spider or a creature file (--creature), which is watched
// while the game runs: an edit is re-applied where the creature stands; a broken one keeps the old
// creature and its error is kept for the overlay until a good edit arrives.
//
// With a model (--model, a rigged glTF), the player is the creature rig::bind_creature derives
// from it (with the creature file, if any, merged over it, and re-bound on each edit). Every frame
// the rig::Retargeter turns the shown (interpolated) pose into the model's node pose and the model
// is drawn skinned through ModelView. Meshes not skinned to the rig (props such as a display
// stand) are not drawn: they would stand at the model's origin, not with the walking creature.
// The follow camera's lengths scale with the creature's size (rig::size_scale); the crowd stays
// built-in spiders.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "autopilot.hpp"
#include "follow_camera.hpp"
#include "input_state.hpp"
#include "skitter/anim/creature.hpp"
#include "skitter/anim/creature_components.hpp"
#include "skitter/anim/locomotion_systems.hpp"
#include "skitter/anim/spider_rig.hpp"
#include "skitter/assets/model.hpp"
#include "skitter/core/fixed_step_clock.hpp"
#include "skitter/core/registry.hpp"
#include "skitter/core/system_schedule.hpp"
#include "skitter/core/worker_pool.hpp"
#include "skitter/model/model_view.hpp"
#include "skitter/physics/mesh_collider.hpp"
#include "skitter/rig/retarget.hpp"
#include "skitter/rig/rig_creature.hpp"
#include "world_geometry.hpp"
#include "world_scene.hpp"

namespace skitter::game {

inline constexpr int kMaxCrowd = 4096;

struct GameConfig {
  int legs = 4;                     // 4, 6 or 8: the built-in spider (player and crowd)
  std::uint64_t seed = 1;           // the terrain's hills and the crowd's layout and wandering
  std::filesystem::path asset_dir;  // where spider_{4,6,8}legs.glb are
  bool demo = false;  // the autopilot drives the demo course (a climber's climbs the yard first)
  std::optional<std::filesystem::path> creature_file;  // the player's creature, watched
  int crowd = 0;    // built-in spiders wandering around the player, 0..kMaxCrowd
  int threads = 0;  // worker threads of the locomotion systems; 0: the hardware's
  std::optional<std::filesystem::path> model_file;  // a rigged glTF the player walks as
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

// How often the creature file's last-write time and size are looked at, in seconds of frame time.
inline constexpr double kCreaturePollSeconds = 0.25;

// True when the creature can wear the built-in spider glb of its leg count: 4, 6 or 8 legs of
// coxa, femur and tibia laid out exactly as default_spider_config's (else the bind pose misfits).
bool uses_builtin_spider_mesh(const anim::SpiderConfig& config);
// True when anim::SpiderRig (coxa, femur, tibia) can drive the creature's legs.
bool rig_supports(const anim::SpiderConfig& config);

class GameSession {
 public:
  // Throws AssetError when a spider asset cannot be loaded or generated, anim::CreatureFileError
  // when the creature file cannot be used, assets::LoadError for a model file that cannot be
  // loaded, rig::RigBindError for one that cannot be bound, std::invalid_argument for a crowd or
  // thread count out of range.
  GameSession(render::Renderer& renderer, const GameConfig& config);
  ~GameSession();

  // Advances by a frame of frame_seconds: the creature file's changes, input (the autopilot's in
  // demo mode), fixed steps, camera. Returns the number of fixed steps run.
  int update(double frame_seconds, InputState& input);
  // Everything the frame shows, for a target of the given aspect ratio.
  void fill_scene(render::Scene& scene, float aspect, bool debug_lines);

  // Live tuning from the overlay; a different leg count rebuilds the built-in spider where it
  // stands (ignored while a creature file is in use).
  Tuning tuning() const;
  void apply_tuning(const Tuning& tuning);

  // The player's creature, as the systems hold it.
  core::Entity player() const { return player_; }
  const anim::CreatureDefinition& creature() const;
  const anim::SpiderConfig& config() const { return creature().config; }
  const anim::CreaturePose& pose() const;
  const anim::CreatureControl& control() const;
  const anim::SpiderBody& body() const;
  const anim::CreatureLegs& legs() const;
  glm::vec3 target_position() const;

  // Every creature, the player's first.
  const core::Registry& registry() const { return registry_; }
  std::span<const core::Entity> crowd() const { return crowd_; }
  int creature_count() const { return 1 + static_cast<int>(crowd_.size()); }
  int thread_count() const { return pool_->thread_count(); }

  // The creature file in use, if any, and the error of its last edit ("" once a good edit came).
  const std::optional<std::filesystem::path>& creature_file() const {
    return config_.creature_file;
  }
  const std::string& creature_error() const { return creature_error_; }
  // How many edits of the creature file were applied since the start.
  int creature_reloads() const { return creature_reloads_; }

  // The bound model's rig, when the player walks as a model.
  const rig::BoundRig* bound_rig() const { return model_ ? &model_->creature->rig : nullptr; }
  // The follow camera's size factor: rig::size_scale of the model, 1 for the built-in spider.
  float camera_scale() const { return camera_scale_; }

  double simulated_seconds() const { return clock_.simulated_seconds(); }
  bool demo_finished() const { return autopilot_ && autopilot_->finished(); }

 private:
  // How a creature is drawn: a skinned mesh driven by a rig, or (legs the rig cannot drive) a
  // static body mesh and the legs as lines.
  struct Drawing {
    model::ModelView* view = nullptr;      // in spider_assets_ or generated_
    std::unique_ptr<anim::SpiderRig> rig;  // null: static body, legs as lines
  };
  struct SpiderAsset {
    std::unique_ptr<assets::Model> model;
    std::unique_ptr<model::ModelView> view;
  };
  // The player's model: bound once, drawn from a copy without its unskinned meshes.
  struct BoundModel {
    std::unique_ptr<assets::Model> model;  // as loaded: bound and retargeted
    std::unique_ptr<assets::Model> drawn;  // the same without the meshes not skinned to the rig
    std::unique_ptr<rig::RigCreature> creature;  // the retargeter points into it
    std::unique_ptr<rig::Retargeter> retargeter;
    std::unique_ptr<model::ModelView> view;
  };
  struct CreatureStamp {
    bool exists = false;
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    bool operator==(const CreatureStamp&) const = default;
  };
  struct Wander {
    float base_turn = 0.0f;
    float wobble = 0.0f;
    float wobble_hz = 0.0f;
    float phase = 0.0f;
  };

  void spawn_builtin(int legs, const glm::vec3& position, float yaw);
  SpiderAsset& builtin_asset(int legs);
  Drawing make_drawing(const anim::SpiderConfig& config);
  void spawn_crowd(int count, glm::vec3 centre);  // by value: spawning moves the poses
  void steer_crowd(double t);
  void poll_creature_file(double frame_seconds);
  CreatureStamp stamp_creature_file() const;
  void redefine_player(const anim::CreatureHandle& definition);
  void load_model();
  // Where the player starts: a climber at the climbing yard, else where the ground course starts.
  glm::vec3 start_for(const anim::SpiderConfig& config) const;
  bool player_climbs() const;
  anim::SpiderInput demo_input();  // the autopilot's, for the player's way of walking
  void rebind_model();
  void add_creature(render::Scene& scene, const Drawing& drawing, const anim::CreaturePose& pose);

  render::Renderer* renderer_;
  GameConfig config_;
  WorldGeometry world_;
  physics::MeshCollider collider_;
  WorldScene world_scene_;
  std::unique_ptr<core::WorkerPool> pool_;
  anim::LocomotionContext context_;
  core::Registry registry_;
  core::SystemSchedule schedule_;
  core::FixedStepClock clock_;
  core::Entity player_{};
  std::vector<core::Entity> crowd_;
  std::vector<Wander> wander_;
  // Each leg count's glb, loaded and uploaded the first time it is needed and kept: the renderer
  // frees nothing before it is destroyed, so switching back and forth in the overlay must not
  // upload the spider again.
  std::map<int, SpiderAsset> spider_assets_;
  // Meshes generated for creature files (kept for the same reason).
  std::vector<SpiderAsset> generated_;
  Drawing player_drawing_;  // unused when model_ is set
  std::unique_ptr<BoundModel> model_;
  float camera_scale_ = 1.0f;
  Drawing crowd_drawing_;
  std::optional<Autopilot> autopilot_;
  FollowCamera camera_;
  anim::CreaturePose previous_pose_{};
  anim::CreaturePose shown_pose_{};
  std::vector<anim::CreaturePose> crowd_previous_;
  anim::CreaturePose crowd_shown_{};
  float alpha_ = 0.0f;
  std::array<glm::mat4, anim::kMaxRigJoints> globals_{};
  std::array<glm::mat4, anim::kMaxRigJoints> skin_{};
  // The creature file's watch.
  CreatureStamp creature_stamp_{};
  double since_poll_ = 0.0;
  std::string creature_error_;
  int creature_reloads_ = 0;
};

// The heading (yaw about +Y) a body orientation faces.
float yaw_of(const glm::quat& orientation);

}  // namespace skitter::game
