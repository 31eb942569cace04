#pragma once
/// @file
/// FABRIK (Forward And Backward Reaching IK) for chains of any length, as an ozz-style job.
/// joints[0] is the root and stays fixed; the last joint is the end effector. Each iteration drags
/// the end onto the target and walks back to the root, then pins the root and walks forward again,
/// keeping every bone its length. A target out of reach gives the analytic answer: the chain
/// straight along the root->target line.
///
/// Pole: with a non-zero pole_direction, every interior joint is finally turned about the line
/// through its two neighbours until it lies on the pole's side. That rotation keeps both bone
/// lengths and moves neither neighbour, so the root and the end effector stay where the solve put
/// them; for two bones it gives the same knee as the analytic TwoBoneIkJob.
///
/// Run() allocates nothing: bone lengths come from bone_lengths, or, when that is empty, from the
/// input pose into a fixed array (so at most kMaxPoseJoints joints).

#include <cstddef>
#include <span>

#include <glm/vec3.hpp>

namespace skitter::anim {

/// FABRIK IK job for chains of any length: fill the inputs, Validate(), Run().
struct FabrikJob {
  static constexpr std::size_t kMaxPoseJoints = 16;  ///< when lengths come from the pose
  static constexpr float kMaxMagnitude = 1e6f;       ///< larger positions/lengths are rejected
  static constexpr float kMinBoneLength = 1e-6f;     ///< shorter bones are rejected

  /// ---- Inputs ----
  /// In: the current pose, root first (at least 2 joints). Out: the solved pose.
  std::span<glm::vec3> joints;
  /// Optional: joints.size() - 1 bone lengths. Empty: taken from the input pose.
  std::span<const float> bone_lengths;
  glm::vec3 target{0.0f};
  glm::vec3 pole_direction{0.0f};  ///< optional knee hint; zero means none
  int max_iterations = 32;         ///< >= 1
  float tolerance = 1e-4f;         ///< end-effector distance counted as reached, > 0

  /// ---- Outputs (written by Run() only when it succeeds) ----
  int iterations = 0;        ///< forward+backward passes done (0 when out of reach: analytic)
  float final_error = 0.0f;  ///< |end effector - target| after the solve
  bool reached = false;      ///< final_error <= tolerance

  [[nodiscard]] bool Validate() const;
  /// Solves in place; returns false (touching nothing) when Validate() fails.
  [[nodiscard]] bool Run();
};

}  // namespace skitter::anim
