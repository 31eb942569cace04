#pragma once
// Animation sampling: writes animated translation / rotation / scale into a Pose.

#include "skitter/assets/error.hpp"
#include "skitter/assets/model.hpp"
#include "skitter/assets/scene_pose.hpp"

namespace skitter::assets {

// Samples every channel of animation `animation_index` at `time_seconds` and overwrites the
// targeted components of pose.local (others stay as they are, so start from make_rest_pose()). Time
// is clamped to [start_time, end_time]; loop by passing fmod(t, duration) yourself.
//  - kStep: the value of the last key at or before t.
//  - kLinear: lerp for translation/scale, shortest-path slerp for rotations.
//  - kCubicSpline: glTF's cubic Hermite spline, tangents scaled by the key interval; rotations
//    normalised afterwards.
// A non-finite time samples the first key. Throws assets::Error on a bad animation index
// or a pose of the wrong size. Allocates nothing.
void sample_animation(const Model& model, int animation_index, float time_seconds, Pose& pose);

// Samples one channel's sampler: the vec4 value (xyz for translation/scale, quaternion xyzw for
// rotation, already normalised) at time t. Exposed for tests and tools.
glm::vec4 sample_channel(const AnimationSampler& sampler, AnimationPath path, float time_seconds);

}  // namespace skitter::assets
