// Offscreen 1280x720 frame times on the machine's Vulkan device (lavapipe in CI): render (record,
// submit, wait for the GPU) and readback (copy to a host buffer and into an RgbaImage) reported
// apart, for a clear-only frame, the terrain alone, one skinned spider-sized mesh, and 32 and 64
// instanced skinned meshes on the terrain. All cases run in one process so their ratios to the
// clear-only frame hold.
//
// Reported per case: real_time = render ms (manual time), counters render_ms, readback_ms,
// triangles, draw_calls. SKITTER_RENDER_BENCH_PNG=DIR also writes each case's last frame.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "skitter/core/math.hpp"
#include "skitter/physics/terrain.hpp"
#include "skitter/render/device.hpp"
#include "skitter/render/frame_target.hpp"
#include "skitter/render/renderer.hpp"

namespace {

using namespace skitter;
using skitter::core::kPi;

// A procedural robot spider about 1 m across: an ellipsoid body (joint 0) and 8 legs of 3 bones
// each (joints 1 + 3 * leg + bone), every leg a 16-sided tube of 24 rings whose vertices blend
// between neighbouring bones. About 8.4k triangles, 25 joints.
struct SpiderRig {
  render::MeshData mesh;
  std::vector<glm::vec3> leg_roots;  // body space, one per leg
  static constexpr int kLegs = 8, kBones = 3, kJoints = 1 + kLegs * kBones;
  static constexpr float kBoneLength = 0.22f;
};

SpiderRig make_spider() {
  SpiderRig rig;
  render::MeshData& m = rig.mesh;
  const int rings = 24, segments = 48;
  for (int r = 0; r <= rings; ++r) {
    const float theta = kPi * float(r) / rings;
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2 * kPi * float(s) / segments;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        std::sin(theta) * std::sin(phi));
      const glm::vec3 radii(0.22f, 0.12f, 0.16f);
      m.positions.push_back(n * radii + glm::vec3(0, 0.25f, 0));
      m.normals.push_back(glm::normalize(n / radii));
      m.uvs.push_back({float(s) / segments, float(r) / rings});
      m.joints.push_back({0, 0, 0, 0});
      m.weights.push_back({1, 0, 0, 0});
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
      m.indices.insert(m.indices.end(), {a, a + 1, b + 1, a, b + 1, b});
    }
  }
  const int sides = 16, leg_rings = 24;
  for (int leg = 0; leg < SpiderRig::kLegs; ++leg) {
    const float yaw = 2 * kPi * (float(leg) + 0.5f) / SpiderRig::kLegs;
    const glm::vec3 out(std::cos(yaw), 0, std::sin(yaw));
    const glm::vec3 side = glm::cross(glm::vec3(0, 1, 0), out);
    const glm::vec3 root = glm::vec3(0, 0.25f, 0) + out * 0.18f;
    rig.leg_roots.push_back(root);
    const auto base = std::uint32_t(m.positions.size());
    const float length = SpiderRig::kBones * SpiderRig::kBoneLength;
    for (int r = 0; r <= leg_rings; ++r) {
      const float t = float(r) / leg_rings;
      const float along = t * length;
      const float bone_f =
          std::min(along / SpiderRig::kBoneLength, float(SpiderRig::kBones) - 1e-3f);
      const int bone = int(bone_f);
      const float frac = bone_f - float(bone);
      // Blend into the next bone over the last 30% of each bone.
      const float w_next =
          bone + 1 < SpiderRig::kBones ? glm::clamp((frac - 0.7f) / 0.3f, 0.0f, 1.0f) * 0.5f : 0.0f;
      const std::uint16_t j0 = std::uint16_t(1 + leg * SpiderRig::kBones + bone);
      const std::uint16_t j1 = std::uint16_t(bone + 1 < SpiderRig::kBones ? j0 + 1 : j0);
      const float radius = 0.03f * (1.0f - 0.6f * t);
      for (int s = 0; s <= sides; ++s) {
        const float a = 2 * kPi * float(s) / sides;
        const glm::vec3 n = std::cos(a) * glm::vec3(0, 1, 0) + std::sin(a) * side;
        m.positions.push_back(root + out * along + n * radius);
        m.normals.push_back(n);
        m.uvs.push_back({float(s) / sides, t});
        m.joints.push_back({j0, j1, 0, 0});
        m.weights.push_back({1 - w_next, w_next, 0, 0});
      }
    }
    for (int r = 0; r < leg_rings; ++r) {
      for (int s = 0; s < sides; ++s) {
        const std::uint32_t a = base + r * (sides + 1) + s, b = a + sides + 1;
        m.indices.insert(m.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
      }
    }
  }
  return rig;
}

// Joint matrices of a walking pose at time t: the legs bend at each joint, phase-shifted per leg.
void pose_spider(const SpiderRig& rig, float t, std::vector<glm::mat4>& joints) {
  joints.assign(SpiderRig::kJoints, glm::mat4(1.0f));
  joints[0] = glm::translate(glm::mat4(1.0f), {0, 0.02f * std::sin(4 * t), 0});
  for (int leg = 0; leg < SpiderRig::kLegs; ++leg) {
    const float yaw = 2 * kPi * (float(leg) + 0.5f) / SpiderRig::kLegs;
    const glm::vec3 out(std::cos(yaw), 0, std::sin(yaw));
    const glm::vec3 axis = glm::cross(out, glm::vec3(0, 1, 0));  // bending axis
    glm::mat4 global = joints[0];
    glm::vec3 bind_point = rig.leg_roots[leg];
    const float phase = t * 5 + float(leg) * kPi / 2;
    const float bends[3] = {-0.6f + 0.2f * std::sin(phase), 1.2f, 0.6f + 0.1f * std::cos(phase)};
    for (int bone = 0; bone < SpiderRig::kBones; ++bone) {
      // global(bone) = parent * translate(bind point) * rotate * translate(-bind point); the
      // inverse bind matrix is folded in: joint matrix = rotation about the bind-pose joint.
      global = global * glm::translate(glm::mat4(1.0f), bind_point) *
               glm::rotate(glm::mat4(1.0f), bends[bone], axis) *
               glm::translate(glm::mat4(1.0f), -bind_point);
      joints[1 + leg * SpiderRig::kBones + bone] = global;
      bind_point += out * SpiderRig::kBoneLength;
    }
  }
}

render::MeshData make_terrain_mesh() {
  const physics::Heightfield field(physics::TerrainDesc::hills(7));
  const physics::TriangleMesh tri = field.to_mesh();
  render::MeshData m;
  m.positions = tri.positions;
  m.normals.assign(m.positions.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i < tri.indices.size(); i += 3) {
    const glm::vec3 a = m.positions[tri.indices[i]], b = m.positions[tri.indices[i + 1]],
                    c = m.positions[tri.indices[i + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) m.normals[tri.indices[i + k]] += n;
  }
  for (glm::vec3& n : m.normals) n = glm::normalize(n);
  for (const glm::vec3& p : m.positions) m.uvs.push_back({p.x / 4, p.z / 4});
  m.indices = tri.indices;
  return m;
}

// Case flags: the sun's shadow off; the ground shaded per vertex.
constexpr int kNoShadows = 1;
constexpr int kGouraudGround = 2;

struct Bench {
  // As the game does: the numbers in BENCHMARKS.md are with malloc tuned for CPU devices.
  render::Device device{render::DeviceDesc{.tune_malloc_for_cpu_device = true}};
  render::Renderer renderer{device};
  render::OffscreenTarget target{device, 1280, 720};
  SpiderRig spider = make_spider();
  physics::Heightfield field{physics::TerrainDesc::hills(7)};
  render::MeshHandle spider_mesh, terrain_mesh;
  render::MaterialHandle spider_material, terrain_material, terrain_gouraud_material;
  std::vector<glm::mat4> joints;
  render::RgbaImage pixels;

  Bench() {
    spider_mesh = renderer.create_mesh(spider.mesh);
    terrain_mesh = renderer.create_mesh(make_terrain_mesh());
    spider_material = renderer.create_material(
        {.base_color_factor = {0.25f, 0.27f, 0.3f, 1}, .specular_color = glm::vec3(0.5f)});
    std::vector<std::uint8_t> grass(64 * 64 * 4);
    for (std::size_t i = 0; i < grass.size(); i += 4) {
      const std::uint8_t v = std::uint8_t(90 + (i * 2654435761u >> 27));
      grass[i] = v / 2;
      grass[i + 1] = v;
      grass[i + 2] = v / 3;
      grass[i + 3] = 255;
    }
    // The ground receives the sun's shadow but casts none, as in the game.
    render::MaterialDesc ground{.base_color_texture = renderer.create_texture({64, 64, grass}),
                                .specular_color = glm::vec3(0.0f),
                                .casts_shadows = false};
    terrain_material = renderer.create_material(ground);
    ground.shading = render::Shading::kGouraud;
    terrain_gouraud_material = renderer.create_material(ground);
    std::printf("render bench device: %s\n", device.info().name.c_str());
  }

  void fill(render::Scene& scene, int spiders, bool terrain, float t, int flags) {
    scene.clear();
    scene.shadows.enabled = (flags & kNoShadows) == 0;
    scene.camera = render::Camera::perspective({0, 6, 12}, {0, 0, 0}, {0, 1, 0}, 0.9f,
                                               1280.0f / 720.0f, 0.1f, 200.0f);
    scene.ambient = glm::vec3(0.15f);
    scene.clear_color = {0.55f, 0.65f, 0.8f, 1};
    scene.fog = {true, {0.55f, 0.65f, 0.8f}, 20.0f, 60.0f};
    scene.add_light(render::DirectionalLight{{-0.4f, -1.0f, -0.3f}, glm::vec3(0.9f)});
    scene.add_light(render::PointLight{{0, 3, 2}, {1, 0.8f, 0.6f}, {1, 0.2f, 0.05f}});
    if (terrain) {
      scene.add_instance(terrain_mesh,
                         (flags & kGouraudGround) ? terrain_gouraud_material : terrain_material,
                         glm::mat4(1.0f));
    }
    const int per_row = 8;
    for (int k = 0; k < spiders; ++k) {
      const float x = (float(k % per_row) - 3.5f) * 1.4f, z = (float(k / per_row) - 3.5f) * 1.4f;
      pose_spider(spider, t + 0.37f * float(k), joints);
      const glm::mat4 model = glm::translate(glm::mat4(1.0f), {x, field.height_at(x, z), z}) *
                              glm::rotate(glm::mat4(1.0f), 0.7f * float(k), {0, 1, 0});
      scene.add_skinned_instance(spider_mesh, spider_material, model, joints);
    }
  }
};

Bench& bench() {
  static Bench instance;
  return instance;
}

void BM_OffscreenFrame(benchmark::State& state, const char* name, int spiders, bool terrain,
                       int flags = 0) {
  Bench& b = bench();
  render::Scene scene;
  using clock = std::chrono::steady_clock;
  double render_s = 0, readback_s = 0;
  float t = 0;
  for (int warm = 0; warm < 3; ++warm) {
    b.fill(scene, spiders, terrain, t, flags);
    b.renderer.draw(b.target, scene);
    b.target.read_pixels(b.pixels);
  }
  for (auto _ : state) {
    b.fill(scene, spiders, terrain, t += 1.0f / 60, flags);
    const auto start = clock::now();
    b.renderer.draw(b.target, scene);
    b.renderer.wait_idle();
    const auto rendered = clock::now();
    b.target.read_pixels(b.pixels);
    const auto read = clock::now();
    const double r = std::chrono::duration<double>(rendered - start).count();
    render_s += r;
    readback_s += std::chrono::duration<double>(read - rendered).count();
    state.SetIterationTime(r);
  }
  const double n = double(state.iterations());
  state.counters["render_ms"] = 1e3 * render_s / n;
  state.counters["readback_ms"] = 1e3 * readback_s / n;
  state.counters["triangles"] = double(b.renderer.last_frame_stats().triangles);
  state.counters["draw_calls"] = double(b.renderer.last_frame_stats().draw_calls);
  state.counters["shadow_casters"] = double(b.renderer.last_frame_stats().shadow_casters);
  // SKITTER_RENDER_BENCH_PNG=DIR writes each case's last frame, to see what was measured.
  if (const char* dir = std::getenv("SKITTER_RENDER_BENCH_PNG")) {
    render::write_png(std::string(dir) + "/" + name + ".png", b.pixels);
  }
}

BENCHMARK_CAPTURE(BM_OffscreenFrame, clear_only, "clear_only", 0, false)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_OffscreenFrame, terrain_only, "terrain_only", 0, true)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_OffscreenFrame, skinned_1, "skinned_1", 1, false)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_OffscreenFrame, skinned_32, "skinned_32", 32, false)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_OffscreenFrame, skinned_32_on_terrain, "skinned_32_on_terrain", 32, true)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_OffscreenFrame, skinned_64_on_terrain, "skinned_64_on_terrain", 64, true)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
// The cost of the sun's shadow, and of Phong against Gouraud on the ground.
BENCHMARK_CAPTURE(BM_OffscreenFrame, skinned_32_on_terrain_no_shadows,
                  "skinned_32_on_terrain_no_shadows", 32, true, kNoShadows)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_OffscreenFrame, skinned_1_on_terrain, "skinned_1_on_terrain", 1, true)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_OffscreenFrame, skinned_1_on_terrain_no_shadows,
                  "skinned_1_on_terrain_no_shadows", 1, true, kNoShadows)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_OffscreenFrame, skinned_1_on_gouraud_terrain, "skinned_1_on_gouraud_terrain",
                  1, true, kGouraudGround)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_OffscreenFrame, skinned_32_on_gouraud_terrain, "skinned_32_on_gouraud_terrain",
                  32, true, kGouraudGround)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace
