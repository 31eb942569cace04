#include "world_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace skitter::game {

namespace {

glm::vec3 mix(const glm::vec3& a, const glm::vec3& b, float t) {
  return a + (b - a) * t;
}

glm::vec3 ground_colour(const glm::vec3& p, const glm::vec3& normal) {
  const glm::vec3 grass_low(0.30f, 0.46f, 0.22f), grass_high(0.52f, 0.58f, 0.30f);
  const glm::vec3 rock(0.52f, 0.48f, 0.44f);
  glm::vec3 c = mix(grass_low, grass_high, std::clamp((p.y + 0.4f) / 1.6f, 0.0f, 1.0f));
  const float steep = std::clamp((0.97f - normal.y) * 6.0f, 0.0f, 1.0f);
  c = mix(c, rock, steep);
  const int cx = static_cast<int>(std::floor(p.x)), cz = static_cast<int>(std::floor(p.z));
  const float checker = ((cx + cz) & 1) ? 1.0f : 0.9f;
  return c * checker;
}

// The heightfield's grid vertices x0..x1, z0..z1 at every step-th one (the last row and column
// always, so neighbouring chunks share their edges' ends), triangulated as Heightfield::to_mesh
// splits a cell, then the skirt: each edge's segments repeated kSkirtDepth lower, a quad per
// segment facing out of the chunk. Returns the skirt's triangle count.
std::size_t add_terrain_grid(render::MeshData& mesh, const physics::Heightfield& h, int x0, int z0,
                             int x1, int z1, int step) {
  std::vector<int> xs, zs;
  for (int x = x0; x < x1; x += step) xs.push_back(x);
  xs.push_back(x1);
  for (int z = z0; z < z1; z += step) zs.push_back(z);
  zs.push_back(z1);
  const auto row = static_cast<std::uint32_t>(xs.size());
  for (const int iz : zs) {
    for (const int ix : xs) {
      const glm::vec3 p = h.vertex_position(ix, iz);
      const glm::vec3 n = h.normal_at(p.x, p.z);
      mesh.positions.push_back(p);
      mesh.normals.push_back(n);
      mesh.colors.push_back(glm::vec4(ground_colour(p, n), 1.0f));
    }
  }
  // Both halves of a cell counter-clockwise seen from above.
  for (std::uint32_t iz = 0; iz + 1 < zs.size(); ++iz) {
    for (std::uint32_t ix = 0; ix + 1 < row; ++ix) {
      const std::uint32_t a = iz * row + ix, b = a + 1, c = (iz + 1) * row + ix, d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, c, d, a, d, b});
    }
  }
  const auto rows = static_cast<std::uint32_t>(zs.size());
  const auto at = [row](std::uint32_t ix, std::uint32_t iz) { return iz * row + ix; };
  const std::size_t before = mesh.indices.size();
  // Each edge walked with the chunk on its left seen from above, so that (top p, top q, p lowered)
  // is counter-clockwise seen from outside.
  const auto skirt = [&](std::uint32_t p, std::uint32_t q) {
    const auto low = static_cast<std::uint32_t>(mesh.positions.size());
    for (const std::uint32_t v : {p, q}) {
      mesh.positions.push_back(mesh.positions[v] - glm::vec3(0.0f, kSkirtDepth, 0.0f));
      mesh.normals.push_back(mesh.normals[v]);
      mesh.colors.push_back(mesh.colors[v]);
    }
    mesh.indices.insert(mesh.indices.end(), {p, low, q, q, low, low + 1});
  };
  for (std::uint32_t ix = 0; ix + 1 < row; ++ix) {
    skirt(at(ix + 1, 0), at(ix, 0));                // the z0 edge, facing -z
    skirt(at(ix, rows - 1), at(ix + 1, rows - 1));  // the z1 edge, facing +z
  }
  for (std::uint32_t iz = 0; iz + 1 < rows; ++iz) {
    skirt(at(0, iz), at(0, iz + 1));              // the x0 edge, facing -x
    skirt(at(row - 1, iz + 1), at(row - 1, iz));  // the x1 edge, facing +x
  }
  return (mesh.indices.size() - before) / 3;
}

}  // namespace

std::vector<WorldChunk> world_chunks(const WorldGeometry& world, int chunk_cells) {
  const physics::Heightfield& h = world.heightfield;
  const int cells = h.cells_per_side();
  const int per_side = std::max(1, (cells + chunk_cells - 1) / chunk_cells);
  std::vector<WorldChunk> chunks(static_cast<std::size_t>(per_side) * per_side);
  auto chunk_of = [&](float x, float z) -> WorldChunk& {
    const float half = 0.5f * h.size();
    const int cx =
        std::clamp(static_cast<int>((x + half) / h.cell_size()) / chunk_cells, 0, per_side - 1);
    const int cz =
        std::clamp(static_cast<int>((z + half) / h.cell_size()) / chunk_cells, 0, per_side - 1);
    return chunks[static_cast<std::size_t>(cz) * per_side + cx];
  };
  // Terrain: each chunk gets its own copy of its grid vertices (a 1-vertex overlap at the seams).
  for (int cz = 0; cz < per_side; ++cz) {
    for (int cx = 0; cx < per_side; ++cx) {
      WorldChunk& chunk = chunks[static_cast<std::size_t>(cz) * per_side + cx];
      const int x0 = cx * chunk_cells, z0 = cz * chunk_cells;
      const int x1 = std::min(cells, x0 + chunk_cells), z1 = std::min(cells, z0 + chunk_cells);
      chunk.bounds_min = glm::vec3(std::numeric_limits<float>::max());
      chunk.bounds_max = glm::vec3(-std::numeric_limits<float>::max());
      chunk.skirt_triangles = add_terrain_grid(chunk.mesh, h, x0, z0, x1, z1, 1);
      add_terrain_grid(chunk.distant, h, x0, z0, x1, z1, kDistantStep);
      for (const glm::vec3& p : chunk.mesh.positions) {
        chunk.bounds_min = glm::min(chunk.bounds_min, p);
        chunk.bounds_max = glm::max(chunk.bounds_max, p);
      }
    }
  }
  // Boxes and the yard's blocks: three vertices per triangle with the face normal, so edges stay
  // crisp.
  const physics::TriangleMesh& src = world.mesh;
  const glm::vec3 crate(0.78f, 0.46f, 0.20f);
  // The climbing yard's structures in pale stone, apart from the crates and from the bare rock,
  // on a plinth of darker stone (its faces lie all at or below its top, the yard's floor).
  const glm::vec3 stone(0.74f, 0.70f, 0.62f), plinth(0.50f, 0.48f, 0.45f);
  const std::size_t first_block = world.terrain_triangle_count + world.box_triangle_count;
  const float plinth_top = world.yard.floor + 1e-4f;
  for (std::size_t t = world.terrain_triangle_count; t < src.triangle_count(); ++t) {
    const glm::vec3 a = src.positions[src.indices[3 * t]],
                    b = src.positions[src.indices[3 * t + 1]],
                    c = src.positions[src.indices[3 * t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const float shade = n.y > 0.5f ? 1.0f : 0.85f;
    const glm::vec3 centre = (a + b + c) / 3.0f;
    WorldChunk& chunk = chunk_of(centre.x, centre.z);
    for (const glm::vec3& p : {a, b, c}) {
      chunk.props.indices.push_back(static_cast<std::uint32_t>(chunk.props.positions.size()));
      chunk.props.positions.push_back(p);
      chunk.props.normals.push_back(n);
      const bool on_plinth = std::max({a.y, b.y, c.y}) <= plinth_top;
      const glm::vec3 colour = t < first_block ? crate : on_plinth ? plinth : stone;
      chunk.props.colors.push_back(glm::vec4(colour * shade, 1.0f));
      chunk.bounds_min = glm::min(chunk.bounds_min, p);
      chunk.bounds_max = glm::max(chunk.bounds_max, p);
    }
  }
  return chunks;
}

bool box_in_frustum(const glm::mat4& m, const glm::vec3& lo, const glm::vec3& hi) {
  // Rows of the matrix combine into the six planes (Gribb and Hartmann), for Vulkan's 0..w depth:
  // left w+x, right w-x, bottom w+y, top w-y, near z, far w-z; a box is out when all eight of its
  // corners are behind one plane.
  const glm::vec4 row0(m[0][0], m[1][0], m[2][0], m[3][0]);
  const glm::vec4 row1(m[0][1], m[1][1], m[2][1], m[3][1]);
  const glm::vec4 row2(m[0][2], m[1][2], m[2][2], m[3][2]);
  const glm::vec4 row3(m[0][3], m[1][3], m[2][3], m[3][3]);
  const glm::vec4 planes[6] = {row3 + row0, row3 - row0, row3 + row1,
                               row3 - row1, row2,        row3 - row2};
  for (const glm::vec4& p : planes) {
    // The corner farthest along the plane normal: if even it is behind, the whole box is.
    const glm::vec3 far(p.x >= 0 ? hi.x : lo.x, p.y >= 0 ? hi.y : lo.y, p.z >= 0 ? hi.z : lo.z);
    if (glm::dot(glm::vec3(p), far) + p.w < 0.0f) return false;
  }
  return true;
}

WorldScene::WorldScene(render::Renderer& renderer, const WorldGeometry& world) {
  for (const WorldChunk& chunk : world_chunks(world, 32)) {
    if (chunk.mesh.positions.empty()) continue;
    chunks_.push_back(Chunk{
        renderer.create_mesh(chunk.mesh), renderer.create_mesh(chunk.distant),
        chunk.props.positions.empty() ? render::MeshHandle{} : renderer.create_mesh(chunk.props),
        chunk.bounds_min, chunk.bounds_max});
  }
  render::MaterialDesc material;
  // Matte: no specular term at all, which the renderer compiles out (a 5% highlight was
  // invisible on grass and cost a tenth of the frame on a CPU device).
  material.specular_color = glm::vec3(0.0f);
  prop_material_ = renderer.create_material(material);
  // The ground receives shadows but casts none: nothing lies under it, and the shadow map then
  // covers only what stands on it.
  material.casts_shadows = false;
  // Per-vertex light on the ground: its 0.25 m cells are small beside the lamps' falloff, so it
  // looks the same as per pixel and costs less (README, "Shading").
  material.shading = render::Shading::kGouraud;
  // After the props and creatures that stand on it, so that the ground they hide is rejected by
  // the depth test instead of being shaded and then covered (about a seventh of the climbing
  // yard's frame on lavapipe).
  material.draw_order = 1;
  ground_material_ = renderer.create_material(material);
  const physics::Heightfield& h = world.heightfield;
  // A warm lamp at the top of the ramp, a cool one by the staircase, one among the boxes; a spot
  // over the top of the stairs.
  const glm::vec2 points[3] = {{4.0f, -11.0f}, {-2.5f, 8.0f}, {5.5f, -6.5f}};
  for (int i = 0; i < 3; ++i) {
    point_positions_[i] =
        glm::vec3(points[i].x, h.height_at(points[i].x, points[i].y) + 1.6f, points[i].y);
  }
  spot_position_ = glm::vec3(2.5f, h.height_at(2.5f, 13.0f) + 4.0f, 13.0f);
  // The climbing yard's faces that the camera sees during a climb look west or down, away from the
  // sun: a lamp before the wall lights its face and the overhang's underside, one inside the arch
  // its legs' inner faces and the lintel's underside.
  const ClimbingYard& yard = world.yard;
  yard_lamps_[0] = glm::vec3(kWallFaceX - 2.5f, yard.floor + 1.2f, kYardZ);
  yard_lamps_[1] = glm::vec3(kArchX, yard.floor + 0.8f, kYardZ);
}

void WorldScene::add_to_scene(render::Scene& scene) const {
  const glm::vec3 sky(0.62f, 0.72f, 0.84f);
  scene.clear_color = glm::vec4(sky, 1.0f);
  scene.ambient = glm::vec3(0.26f, 0.28f, 0.32f);
  scene.fog = render::Fog{true, sky, 16.0f, 48.0f};
  // Shadows on the ground near the camera only: boxes farther off would stretch the shadow map
  // from the spider to them and coarsen the spider's shadow.
  scene.shadows.distance = 10.0f;
  scene.add_light(
      render::DirectionalLight{glm::vec3(-0.35f, -1.0f, -0.25f), glm::vec3(0.9f, 0.86f, 0.78f)});
  // Each lamp's range ends where its light has faded to a few 1/255 steps, so the ground course's
  // lamps leave the climbing yard out and the yard's leave most of the course out: the renderer
  // then evaluates only the lamps that reach each chunk (README, "Rendering").
  const glm::vec3 colours[3] = {{1.0f, 0.55f, 0.2f}, {0.25f, 0.8f, 1.0f}, {1.0f, 0.3f, 0.8f}};
  for (int i = 0; i < 3; ++i) {
    scene.add_light(render::PointLight{point_positions_[i], colours[i],
                                       render::Attenuation{1.0f, 0.35f, 0.25f}, 14.0f});
  }
  for (const glm::vec3& lamp : yard_lamps_) {
    scene.add_light(render::PointLight{lamp, glm::vec3(1.0f, 0.93f, 0.82f),
                                       render::Attenuation{1.0f, 0.1f, 0.05f}, 16.0f});
  }
  scene.add_light(render::SpotLight{spot_position_, glm::vec3(0.0f, -1.0f, 0.0f),
                                    glm::vec3(1.0f, 0.95f, 0.7f), 10.0f,
                                    render::Attenuation{1.0f, 0.05f, 0.02f}, 16.0f});
  const glm::mat4 view_projection = scene.camera.projection * scene.camera.view;
  const glm::vec3 eye = scene.camera.position;
  chunks_drawn_ = 0;
  for (const Chunk& chunk : chunks_) {
    if (!box_in_frustum(view_projection, chunk.bounds_min, chunk.bounds_max)) continue;
    const glm::vec3 nearest = glm::clamp(eye, chunk.bounds_min, chunk.bounds_max);
    const bool distant = glm::length(nearest - eye) > kDistantLodDistance;
    scene.add_instance(distant ? chunk.distant : chunk.mesh, ground_material_, glm::mat4(1.0f));
    if (chunk.props.valid()) scene.add_instance(chunk.props, prop_material_, glm::mat4(1.0f));
    ++chunks_drawn_;
  }
}

}  // namespace skitter::game
