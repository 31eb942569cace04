#pragma once
/// @file
/// Rendering between fixed steps: the pose shown in a frame blends the last two simulated poses by
/// the clock's interpolation factor, so motion is smooth at any frame rate while the simulation
/// stays on its fixed step.

#include "skitter/anim/spider.hpp"

namespace skitter::anim {

/// out = from + (to - from) * alpha for every point, and the shortest-path slerp of the body
/// orientation; alpha is clamped to [0, 1] (NaN counts as 1). Poses of different leg counts give
/// `to`. `out` may alias either input. Allocates nothing.
void blend_poses(const SpiderPose& from, const SpiderPose& to, float alpha, SpiderPose& out);

}  // namespace skitter::anim
