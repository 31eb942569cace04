#include "shader_library.hpp"

#include "shaders/line_frag.h"
#include "shaders/line_vert.h"
#include "shaders/mesh_frag.h"
#include "shaders/mesh_skinned_vert.h"
#include "shaders/mesh_static_vert.h"
#include "shaders/skin_capture_comp.h"

namespace skitter::render::detail {

std::span<const std::uint32_t> shader_code(ShaderId id) {
  switch (id) {
    case ShaderId::kMeshStaticVert:
      return mesh_static_vert;
    case ShaderId::kMeshSkinnedVert:
      return mesh_skinned_vert;
    case ShaderId::kMeshFrag:
      return mesh_frag;
    case ShaderId::kLineVert:
      return line_vert;
    case ShaderId::kLineFrag:
      return line_frag;
    case ShaderId::kSkinCaptureComp:
      return skin_capture_comp;
  }
  return {};
}

}  // namespace skitter::render::detail
