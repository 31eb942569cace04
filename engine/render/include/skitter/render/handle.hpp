#pragma once
// Typed handles for renderer resources: the public API never hands out Vulkan objects.

#include <cstdint>
#include <limits>

namespace skitter::render {

template <class Tag>
struct Handle {
  static constexpr std::uint32_t kInvalidIndex = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t index = kInvalidIndex;

  bool valid() const { return index != kInvalidIndex; }
  friend bool operator==(Handle, Handle) = default;
};

using MeshHandle = Handle<struct MeshTag>;
using TextureHandle = Handle<struct TextureTag>;
using MaterialHandle = Handle<struct MaterialTag>;

}  // namespace skitter::render
