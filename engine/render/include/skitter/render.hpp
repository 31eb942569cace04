#pragma once
/// @file
/// Everything in skitter::render: the Vulkan device, the frame-target seam (offscreen image or
/// window swapchain), meshes, textures and materials, scenes with the thesis's four light types and
/// fog, and the Renderer that draws them (GPU skinning, instancing, debug lines). Link
/// `skitter::render`; it needs Vulkan and GLFW.

#include "skitter/render/camera.hpp"
#include "skitter/render/device.hpp"
#include "skitter/render/error.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/handle.hpp"
#include "skitter/render/image.hpp"
#include "skitter/render/imgui_layer.hpp"
#include "skitter/render/lighting.hpp"
#include "skitter/render/mesh_data.hpp"
#include "skitter/render/png_encoder.hpp"
#include "skitter/render/renderer.hpp"
#include "skitter/render/scene.hpp"
#include "skitter/render/validation_counter.hpp"
#include "skitter/render/window.hpp"

/// Vulkan rendering: per-pixel lighting, GPU skinning, headless frames and a desktop window.
namespace skitter::render {}
