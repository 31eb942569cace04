#include "solid_faces.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

#include <glm/geometric.hpp>

namespace skitter::game {

void add_rect(physics::TriangleMesh& mesh, const glm::vec3& corner, const glm::vec3& u,
              const glm::vec3& v, const glm::vec3& normal) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {corner, corner + u, corner + u + v, corner + v});
  const bool ccw = glm::dot(glm::cross(u, v), normal) > 0.0f;
  const std::array<std::uint32_t, 6> order = ccw ? std::array<std::uint32_t, 6>{0, 1, 2, 0, 2, 3}
                                                 : std::array<std::uint32_t, 6>{0, 2, 1, 0, 3, 2};
  for (const std::uint32_t i : order) mesh.indices.push_back(base + i);
}

void add_box_faces(physics::TriangleMesh& mesh, const glm::vec3& lo, const glm::vec3& hi,
                   bool skip_bottom, bool skip_top) {
  const glm::vec3 d = hi - lo;
  const glm::vec3 ex(d.x, 0, 0), ey(0, d.y, 0), ez(0, 0, d.z);
  if (!skip_bottom) add_rect(mesh, lo, ex, ez, {0, -1, 0});
  if (!skip_top) add_rect(mesh, lo + ey, ex, ez, {0, 1, 0});
  add_rect(mesh, lo, ex, ey, {0, 0, -1});
  add_rect(mesh, lo + ez, ex, ey, {0, 0, 1});
  add_rect(mesh, lo, ez, ey, {-1, 0, 0});
  add_rect(mesh, lo + ex, ez, ey, {1, 0, 0});
}

namespace {

void add_level_face(physics::TriangleMesh& mesh, const Rect2& area, float y,
                    const std::vector<Rect2>& holes, float facing) {
  std::vector<float> xs{area.x0, area.x1}, zs{area.z0, area.z1};
  for (const Rect2& h : holes) {
    xs.insert(xs.end(), {h.x0, h.x1});
    zs.insert(zs.end(), {h.z0, h.z1});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(zs.begin(), zs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  zs.erase(std::unique(zs.begin(), zs.end()), zs.end());
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    for (std::size_t j = 0; j + 1 < zs.size(); ++j) {
      const float cx = 0.5f * (xs[i] + xs[i + 1]), cz = 0.5f * (zs[j] + zs[j + 1]);
      const bool in_hole = std::any_of(holes.begin(), holes.end(), [&](const Rect2& h) {
        return cx > h.x0 && cx < h.x1 && cz > h.z0 && cz < h.z1;
      });
      if (in_hole) continue;
      add_rect(mesh, {xs[i], y, zs[j]}, {xs[i + 1] - xs[i], 0, 0}, {0, 0, zs[j + 1] - zs[j]},
               {0, facing, 0});
    }
  }
}

}  // namespace

void add_floor(physics::TriangleMesh& mesh, const Rect2& area, float y,
               const std::vector<Rect2>& holes) {
  add_level_face(mesh, area, y, holes, 1.0f);
}

void add_ceiling(physics::TriangleMesh& mesh, const Rect2& area, float y,
                 const std::vector<Rect2>& holes) {
  add_level_face(mesh, area, y, holes, -1.0f);
}

}  // namespace skitter::game
