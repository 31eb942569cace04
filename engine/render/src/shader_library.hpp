#pragma once
// The SPIR-V of shaders/, compiled at build time by glslangValidator and embedded in the library.

#include <cstdint>
#include <span>

namespace skitter::render::detail {

enum class ShaderId {
  kMeshStaticVert,
  kMeshSkinnedVert,
  kMeshFrag,
  kLineVert,
  kLineFrag,
  kSkinCaptureComp
};

std::span<const std::uint32_t> shader_code(ShaderId id);

}  // namespace skitter::render::detail
