#pragma once
// The quality measures of a walk, accumulated one fixed step at a time from the spider's state:
// how far planted feet slide, how many legs swing at once, whether neighbours swing together, how
// well the body keeps its height over the feet, whether feet sink into the ground, and how far the
// body strays from the course.

#include <array>
#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "skitter/anim/spider.hpp"
#include "skitter/physics/mesh_collider.hpp"

namespace skitter::sim {

// Where the solved leg puts its foot on the ground: the chain's tip, or tip_clearance below it
// (along the body's down) for a rig whose leaf joint is held above the paw it carries.
glm::vec3 solved_contact(const anim::Spider& spider, std::size_t leg);

struct WalkMetrics {
  std::uint64_t steps = 0;
  float max_planted_slide = 0.0f;   // m, largest drift of a solved foot contact while planted
  float max_swing_fraction = 0.0f;  // largest share of legs in the air at once
  std::uint64_t adjacent_swing_overlaps = 0;  // steps in which two neighbours were both in the air
  float body_height_error_max = 0.0f;     // m, |height above planted feet's plane - rest height|
  std::uint64_t body_height_samples = 0;  // steps with >= 3 planted feet, where that is defined
  float foot_penetration_max = 0.0f;      // m inside the mesh along the hit normal, any surface
  float body_penetration_max = 0.0f;      // m the body centre is inside the mesh (0: never)
  // Degrees between the body's up and the surface normal under the body (the mean normal of the
  // footprint, see walk_metrics.cpp), over steps with >= 3 planted feet.
  float max_up_surface_angle_deg = 0.0f;
  std::uint64_t steps_on_wall = 0;     // body up within 30 degrees of horizontal
  std::uint64_t steps_on_ceiling = 0;  // body up within 45 degrees of straight down
  std::uint32_t detachments = 0;       // climbing creatures: steps counted as detached
  float path_error_max = 0.0f;         // m, body to course in the XZ plane
  bool nan = false;
};

// How far p is inside the mesh: the smallest distance, along the hit normal, to a face seen from
// behind by one of six axis rays from p (1 m long); 0 when no ray first meets a back face. For a
// heightfield that is the depth below it, for a closed solid the distance to its nearest face.
float penetration_depth(const physics::MeshCollider& ground, const glm::vec3& p);

class WalkMetricsRecorder {
 public:
  WalkMetricsRecorder(const anim::Spider& spider, const physics::MeshCollider& ground);

  // Call after every fixed step, with the body's distance to the course.
  void record(const anim::Spider& spider, float path_error);
  const WalkMetrics& metrics() const { return metrics_; }

 private:
  const physics::MeshCollider* ground_;
  WalkMetrics metrics_;
  std::array<bool, anim::kMaxLegs> was_planted_{};
  std::array<glm::vec3, anim::kMaxLegs> touchdown_tip_{};
};

}  // namespace skitter::sim
