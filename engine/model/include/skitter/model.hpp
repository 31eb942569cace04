#pragma once
/// @file
/// Everything in skitter::model: drawing a loaded glTF model (skitter::assets) with the renderer
/// (skitter::render). convert_model turns it into renderer inputs without a device, pose_instances
/// places its draws for a pose, ModelView uploads it once and adds its instances to a Scene, and
/// frame_camera points a camera at its bounds.
/// Link `skitter::model` (it brings skitter::assets and skitter::render).

#include "skitter/model/error.hpp"
#include "skitter/model/framing.hpp"
#include "skitter/model/model_upload.hpp"
#include "skitter/model/model_view.hpp"
#include "skitter/model/pose_instances.hpp"

/// The glTF-to-renderer bridge.
namespace skitter::model {}
