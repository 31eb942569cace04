#pragma once
// Test-only switches and probes, kept out of the public headers (tests add engine/render/src to
// their include path). None of them is needed to use the renderer.

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "skitter/render/handle.hpp"

namespace skitter::render {

class Device;
class Renderer;

namespace detail {

// Paths a discrete GPU or an unusual format takes, forced on lavapipe so that tests cover them.
// Set them on a new Device, before the uploads they change.
struct DeviceTestOptions {
  // Upload meshes through a staging buffer even when device memory is host visible (lavapipe's
  // only memory type is).
  bool force_staging_uploads = false;
  // Build texture mip chains on the CPU (box filter) instead of with linear blits, as is done
  // anyway where the format cannot be blitted linearly.
  bool force_cpu_mip_generation = false;
};

DeviceTestOptions& test_options(Device& device);

// The skinning function of the vertex shader applied to a mesh: model-space positions (w = 1) and
// normals (not normalised, w = 0), one each per vertex.
struct SkinningCapture {
  std::vector<glm::vec4> positions;
  std::vector<glm::vec4> normals;
};

// Runs the vertex shader's skinning function (shaders/include/skinning.glsl) on the uploaded mesh
// in a compute pass and reads the result back. Throws render::Error for an unknown or static
// mesh, too few joint matrices or a joint matrix that is not affine. Allocates.
SkinningCapture capture_skinning(Renderer& renderer, MeshHandle mesh,
                                 std::span<const glm::mat4> joint_matrices);

}  // namespace detail
}  // namespace skitter::render
