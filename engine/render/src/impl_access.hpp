#pragma once
// How the renderer's own sources (and tests) reach the implementation behind the public classes:
// the public headers declare only an opaque Impl and make detail::Access a friend, so users see
// no impl() accessor.

#include "skitter/render/device.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/imgui_layer.hpp"
#include "skitter/render/renderer.hpp"

namespace skitter::render::detail {

struct Access {
  static Device::Impl& impl(Device& device) { return *device.impl_; }
  static Renderer::Impl& impl(Renderer& renderer) { return *renderer.impl_; }
  static TargetImpl& impl(FrameTarget& target) { return *target.impl_; }
  static ImGuiLayer::Impl& impl(ImGuiLayer& layer) { return *layer.impl_; }
};

inline Device::Impl& impl(Device& device) {
  return Access::impl(device);
}
inline Renderer::Impl& impl(Renderer& renderer) {
  return Access::impl(renderer);
}
inline TargetImpl& impl(FrameTarget& target) {
  return Access::impl(target);
}
inline ImGuiLayer::Impl& impl(ImGuiLayer& layer) {
  return Access::impl(layer);
}

}  // namespace skitter::render::detail
