#pragma once
/// @file
/// Analytic two-bone inverse kinematics (hip -> knee -> foot), as a small job in the ozz style:
/// fill the inputs, Validate(), Run(). The knee bends in the plane that holds the root, the target
/// and the pole (knee hint) direction, on the pole's side; for the spider the pole comes from the
/// body frame (up plus outward), so knees point up and away from the body.
///
/// Soft reach: a leg driven to full extension snaps straight and its knee angle changes violently
/// for a tiny target motion. Past `soften * (l1 + l2)` the distance used for the solve is eased
/// exponentially towards full reach, which it only reaches at infinity:
///   soft = soften * L,  s = L - soft,  d > soft:  d_eff = soft + s * (1 - exp(-(d - soft) / s))
/// So the foot lands exactly on the target when d <= soft, and falls short by at most
/// s / e ~= 0.368 * (1 - soften) * L for a target at exactly full reach (d = L).

#include <glm/vec3.hpp>

namespace skitter::anim {

/// Analytic two-bone IK job: fill the inputs, Validate(), Run().
struct TwoBoneIkJob {
  /// Positions and lengths beyond this are rejected: a float has no centimetres left out there.
  static constexpr float kMaxMagnitude = 1e6f;

  /// ---- Inputs ----
  glm::vec3 root_position{0.0f};    ///< the hip joint (fixed)
  glm::vec3 target_position{0.0f};  ///< where the foot should go
  /// Knee hint: the knee bends towards this direction (only its part perpendicular to the
  /// root->target line matters). Non-zero. When it is parallel to that line the knee bends towards
  /// the world axis least aligned with the line (X, then Y, then Z on ties), projected off it.
  glm::vec3 pole_direction{0.0f, 1.0f, 0.0f};
  float upper_length = 0.0f;  ///< hip -> knee, > 0
  float lower_length = 0.0f;  ///< knee -> foot, > 0
  /// Fraction of full reach where soft reach starts, in (0, 1]; 1 turns softening off.
  float soften = 0.98f;

  /// ---- Outputs (written by Run() only when it succeeds) ----
  glm::vec3 mid_position{0.0f};     ///< knee
  glm::vec3 end_position{0.0f};     ///< foot
  glm::vec3 upper_direction{0.0f};  ///< unit, hip -> knee
  glm::vec3 lower_direction{0.0f};  ///< unit, knee -> foot
  /// True when |target - root| lies in [|l1 - l2|, l1 + l2]. Out of range the foot stops on the
  /// root->target line at full (softened) extension, or at the closest the folded leg can get.
  bool reachable = false;

  /// Sets upper_length and lower_length from a current pose (root_position must be set first).
  void set_lengths_from_pose(const glm::vec3& mid, const glm::vec3& end);

  /// Finite inputs within kMaxMagnitude, positive lengths, a non-zero pole, soften in (0, 1].
  [[nodiscard]] bool Validate() const;
  /// Solves; returns false (writing nothing) when Validate() fails.
  [[nodiscard]] bool Run();

  /// The interior angle at the knee of the last solve, in radians (pi = straight), from the two
  /// directions: asked for, not computed in Run(), since the legs never need it.
  float knee_angle() const;
};

}  // namespace skitter::anim
