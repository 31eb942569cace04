#pragma once
/// @file
/// A camera that shows a whole model: from its bounds (assets::compute_bounds) to a render::Camera.

#include "skitter/assets/bounds.hpp"
#include "skitter/render/camera.hpp"

namespace skitter::model {

/// A perspective camera (40 degrees vertically) that sees all of `box` from the front (+z), a
/// little above and to the right, looking at its centre: the box's bounding sphere fits the
/// narrower of the two fields of view with a 5% margin, and near and far enclose the sphere. An
/// empty box frames the unit sphere at the origin. `aspect` is width / height (> 0); render::Error
/// otherwise.
render::Camera frame_camera(const assets::Aabb& box, float aspect);

}  // namespace skitter::model
