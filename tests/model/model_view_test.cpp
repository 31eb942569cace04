// The glTF bridge against real models made by other tools (../shared/testdata/models): GPU
// skinning equals the CPU reference skinning vertex for vertex, and CesiumMan and Fox render as
// their goldens at fixed animation times. Files with features the renderer lacks (issue 9) render
// with their documented fallback and no validation message.

#include "skitter/model/model_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "image_compare.hpp"
#include "render_fixture.hpp"
#include "skitter/assets/animation_sampling.hpp"
#include "skitter/assets/bounds.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/assets/scene_pose.hpp"
#include "skitter/assets/skinning.hpp"
#include "test_hooks.hpp"  // engine/render/src

namespace skitter::model {
namespace {

using render::testing::matches_golden;

std::string model_path(const char* name) {
  return std::string(SKITTER_SHARED_DIR) + "/testdata/models/" + name;
}

// The globals of the model's default scene at time t of its first animation.
std::vector<glm::mat4> globals_at(const assets::Model& model, float t) {
  assets::Pose pose = assets::make_rest_pose(model);
  assets::sample_animation(model, 0, t, pose);
  return assets::compute_global_transforms(model, model.default_scene, pose);
}

struct SkinnedPrimitive {
  int node = -1;
  const assets::Primitive* primitive = nullptr;
};

SkinnedPrimitive first_skinned(const assets::Model& model) {
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const assets::Node& node = model.nodes[n];
    if (node.mesh < 0 || node.skin < 0) continue;
    for (const assets::Primitive& p :
         model.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
      if (p.is_skinned()) return {static_cast<int>(n), &p};
    }
  }
  return {};
}

class ModelViewTest : public render::testing::RenderTest {
 protected:
  // Renders a model framed like skitter-view does, under a fixed light rig.
  render::RgbaImage render_model(const assets::Model& model, float time) {
    ModelView view(*renderer, model);
    const auto globals = globals_at(model, time);
    const assets::Aabb box = assets::compute_bounds(model, model.default_scene, globals);
    const glm::vec3 center = box.center();
    const float radius = 0.5f * glm::length(box.extent());
    render::Scene scene;
    const glm::vec3 eye = center + glm::normalize(glm::vec3(0.35f, 0.3f, 1.0f)) * radius * 3.0f;
    scene.camera = render::Camera::perspective(eye, center, glm::vec3(0, 1, 0), 0.7f, 1.0f,
                                               radius * 0.5f, radius * 6.0f);
    scene.ambient = glm::vec3(0.3f);
    scene.clear_color = glm::vec4(0.55f, 0.62f, 0.7f, 1.0f);
    scene.add_light(render::DirectionalLight{glm::vec3(-0.4f, -1.0f, -0.5f), glm::vec3(0.85f)});
    view.add_to_scene(scene, globals);
    return render(scene);
  }
};

// The vertex shader's skinning (run through the renderer's capture pass) against
// assets::skin_vertices_cpu, on CesiumMan mid-stride and Fox mid-run.
TEST_F(ModelViewTest, GpuSkinningEqualsCpuReferenceOnRealModels) {
  for (const auto& [file, time] : {std::pair{"CesiumMan.gltf", 1.1f}, std::pair{"Fox.glb", 2.3f}}) {
    SCOPED_TRACE(file);
    const assets::Model model = assets::load_gltf(model_path(file));
    const SkinnedPrimitive sp = first_skinned(model);
    ASSERT_NE(sp.primitive, nullptr);
    const int skin = model.nodes[static_cast<std::size_t>(sp.node)].skin;
    const auto joints = assets::compute_joint_matrices(model, skin, globals_at(model, time));
    std::vector<glm::vec3> cpu_positions(sp.primitive->positions.size());
    std::vector<glm::vec3> cpu_normals(sp.primitive->positions.size());
    assets::skin_vertices_cpu(*sp.primitive, joints, cpu_positions, cpu_normals);

    const render::MeshHandle mesh = renderer->create_mesh(to_mesh_data(*sp.primitive));
    const render::detail::SkinningCapture gpu =
        render::detail::capture_skinning(*renderer, mesh, joints);
    ASSERT_EQ(gpu.positions.size(), cpu_positions.size());
    float scale = 0.0f;  // the model's size, for a relative tolerance
    for (const glm::vec3& p : cpu_positions) scale = std::max(scale, glm::length(p));
    float worst_position = 0.0f, worst_normal = 0.0f;
    for (std::size_t i = 0; i < cpu_positions.size(); ++i) {
      worst_position =
          std::max(worst_position, glm::length(glm::vec3(gpu.positions[i]) - cpu_positions[i]));
      const glm::vec3 n = glm::normalize(glm::vec3(gpu.normals[i]));
      worst_normal = std::max(worst_normal, glm::length(n - cpu_normals[i]));
    }
    // float32 on both sides, summed in different orders: within 1e-5 of the model's size.
    EXPECT_LT(worst_position, 1e-5f * scale) << "model size " << scale;
    EXPECT_LT(worst_normal, 1e-4f);
  }
}

TEST_F(ModelViewTest, CesiumManMidStrideMatchesGolden) {
  make(256, 256);
  const assets::Model model = assets::load_gltf(model_path("CesiumMan.gltf"));
  EXPECT_TRUE(matches_golden(render_model(model, 0.5f), driver(), "cesium_man_t0.5"));
}

TEST_F(ModelViewTest, FoxMatchesGolden) {
  make(256, 256);
  const assets::Model model = assets::load_gltf(model_path("Fox.glb"));
  EXPECT_TRUE(matches_golden(render_model(model, 1.0f), driver(), "fox_t1.0"));
}

// The regression seeds (tests/assets/fuzz/make_seeds.py): a quad facing +z with base colour
// factor (0.2, 0.8, 0.2) and a pure red texture, so a textured centre is red and an untextured
// one green.
assets::Model load_seed(const char* name) {
  return assets::load_gltf(std::string(SKITTER_FUZZ_SEEDS_DIR) + "/" + name);
}

class ModelViewFallbackTest : public render::testing::RenderTest {
 protected:
  // The quad head-on under a light from the camera; returns the centre pixel.
  glm::u8vec4 centre_of(const assets::Model& model, std::size_t expect_skipped) {
    ModelView view(*renderer, model);
    EXPECT_EQ(view.skipped().size(), expect_skipped);
    render::Scene scene;
    scene.camera = render::Camera::perspective(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0),
                                               0.7f, 1.0f, 0.5f, 10.0f);
    scene.ambient = glm::vec3(0.3f);
    scene.clear_color = glm::vec4(0, 0, 0, 1);
    scene.add_light(render::DirectionalLight{glm::vec3(0, 0, -1), glm::vec3(0.7f)});
    view.add_to_scene(scene, globals_at_rest(model));
    const render::RgbaImage image = render(scene);
    return image.at(image.width / 2, image.height / 2);
  }

  static std::vector<glm::mat4> globals_at_rest(const assets::Model& model) {
    return assets::compute_global_transforms(model, model.default_scene,
                                             assets::make_rest_pose(model));
  }
};

// texCoord 1 with only TEXCOORD_0 loaded: drawn without the texture, in its base colour.
TEST_F(ModelViewFallbackTest, TexCoord1TextureIsDroppedAndTheFactorShows) {
  const auto c = centre_of(load_seed("texcoord1.gltf"), 1);
  EXPECT_GT(c[1], 100) << int(c[0]) << "," << int(c[1]) << "," << int(c[2]);
  EXPECT_LT(c[0], c[1] / 2);
}

// Used to index images[-1] (SIGSEGV or bad_alloc): now no texture, the factor alone.
TEST_F(ModelViewFallbackTest, TextureWithoutSourceIsNoTexture) {
  const auto c = centre_of(load_seed("texture_no_source.gltf"), 1);
  EXPECT_GT(c[1], 100) << int(c[0]) << "," << int(c[1]) << "," << int(c[2]);
  EXPECT_LT(c[0], c[1] / 2);
}

TEST(ModelViewMeshData, ComputesSmoothNormalsWhenTheFileHasNone) {
  // Two triangles folded 90 degrees along the z axis (x-z floor and y-z wall): the shared edge's
  // normals average the two faces, (0,1,0) and (1,0,0), to (1,1,0)/sqrt(2).
  assets::Primitive p;
  p.positions = {glm::vec3(0, 0, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
  p.indices = {0, 1, 2, 0, 3, 1};
  const render::MeshData mesh = to_mesh_data(p);
  ASSERT_EQ(mesh.normals.size(), 4u);
  const float h = std::sqrt(0.5f);
  EXPECT_NEAR(mesh.normals[0].x, h, 1e-6f);
  EXPECT_NEAR(mesh.normals[0].y, h, 1e-6f);
  EXPECT_NEAR(mesh.normals[2].y, 1.0f, 1e-6f);  // only on the floor
  EXPECT_NEAR(mesh.normals[3].x, 1.0f, 1e-6f);  // only on the wall
}

TEST(ModelViewMeshData, RejectsNonTriangleModes) {
  assets::Primitive p;
  p.positions = {glm::vec3(0), glm::vec3(1)};
  p.indices = {0, 1};
  p.mode = assets::PrimitiveMode::kLines;
  EXPECT_THROW(to_mesh_data(p), ModelUploadError);
}

}  // namespace
}  // namespace skitter::model
