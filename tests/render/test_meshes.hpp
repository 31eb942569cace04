#pragma once
// Small generated meshes and textures for the render tests.

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "skitter/core/math.hpp"
#include "skitter/render/mesh_data.hpp"

namespace skitter::render::testing {

using skitter::core::kPi;

// A square of side `size` on the XZ plane centred at the origin, facing +Y, uv 0..uv_scale.
inline MeshData make_quad(float size, float uv_scale = 1.0f) {
  MeshData m;
  const float h = size / 2;
  m.positions = {{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}};
  m.normals.assign(4, {0, 1, 0});
  m.uvs = {{0, 0}, {uv_scale, 0}, {uv_scale, uv_scale}, {0, uv_scale}};
  // Counter-clockwise seen from +Y: (-h,-h) -> (-h,+h) -> (+h,+h).
  m.indices = {0, 3, 2, 0, 2, 1};
  return m;
}

// A UV sphere of `radius` around the origin.
inline MeshData make_sphere(float radius, int rings = 16, int segments = 32) {
  MeshData m;
  for (int r = 0; r <= rings; ++r) {
    const float theta = kPi * float(r) / float(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2 * kPi * float(s) / float(segments);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      m.positions.push_back(n * radius);
      m.normals.push_back(n);
      m.uvs.push_back({float(s) / float(segments), float(r) / float(rings)});
    }
  }
  const int row = segments + 1;
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = r * row + s, b = a + row, c = b + 1, d = a + 1;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  }
  return m;
}

// A flat grid on y = 0 facing +Y: (n + 1) x (n + 1) vertices from (x0, z0) in steps of `step`;
// each cell is split along its diagonal from (x, z) to (x + step, z + step), wound as make_quad.
inline MeshData make_grid(float x0, float z0, float step, int n) {
  MeshData m;
  for (int iz = 0; iz <= n; ++iz) {
    for (int ix = 0; ix <= n; ++ix) {
      m.positions.push_back({x0 + float(ix) * step, 0.0f, z0 + float(iz) * step});
      m.normals.push_back({0, 1, 0});
    }
  }
  for (int iz = 0; iz < n; ++iz) {
    for (int ix = 0; ix < n; ++ix) {
      const auto a = std::uint32_t(iz * (n + 1) + ix), b = a + 1, c = a + std::uint32_t(n + 1),
                 d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
    }
  }
  return m;
}

// An axis-aligned box with the given half extents around the origin: 6 faces of 4 vertices with
// the face normal, counter-clockwise seen from outside.
inline MeshData make_box(glm::vec3 half) {
  MeshData m;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      glm::vec3 n(0.0f);
      n[axis] = sign;
      // u, v span the face so that u x v = n.
      glm::vec3 u(0.0f), v(0.0f);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = sign;
      const auto base = std::uint32_t(m.positions.size());
      for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        m.positions.push_back(half * (n + c.x * u + c.y * v));
        m.normals.push_back(n);
      }
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  return m;
}

// A beam from x = 0 to x = 2 with a square cross-section of side 0.4, in `segments` slices, skinned
// to joint 0 (bone from 0 to 1) and joint `second_joint` (from 1 to 2): weight of the second joint
// ramps linearly from 0 at x = 0.75 to 1 at x = 1.25.
inline MeshData make_two_bone_beam(int segments = 16, std::uint16_t second_joint = 1) {
  MeshData m;
  const float h = 0.2f;
  const glm::vec2 corners[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};  // (y, z)
  const glm::vec3 side_normals[4] = {{0, 0, -1}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}};
  for (int i = 0; i <= segments; ++i) {
    const float x = 2.0f * float(i) / float(segments);
    const float w1 = glm::clamp((x - 0.75f) / 0.5f, 0.0f, 1.0f);
    for (int side = 0; side < 4; ++side) {
      const glm::vec2 a = corners[side], b = corners[(side + 1) % 4];
      for (const glm::vec2& c : {a, b}) {
        m.positions.push_back({x, c.x, c.y});
        // Sides: (y,z) corners go a->b; outward normal of the edge a->b.
        const glm::vec2 edge = b - a;
        m.normals.push_back(glm::normalize(glm::vec3(0, edge.y, -edge.x)));
        m.joints.push_back({0, second_joint, 0, 0});
        m.weights.push_back({1 - w1, w1, 0, 0});
        m.colors.push_back({1, 1, 1, 1});
      }
    }
  }
  (void)side_normals;
  for (int i = 0; i < segments; ++i) {
    for (std::uint32_t side = 0; side < 4; ++side) {
      const std::uint32_t a = i * 8 + side * 2, b = a + 1, c = a + 8, d = b + 8;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  }
  return m;
}

// width x height texels, squares of `check` texels, black and white.
inline TextureData make_checkerboard(std::uint32_t width, std::uint32_t height,
                                     std::uint32_t check) {
  TextureData t;
  t.width = width;
  t.height = height;
  t.rgba.resize(std::size_t(width) * height * 4);
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      const std::uint8_t v = ((x / check + y / check) % 2) ? 255 : 0;
      std::uint8_t* p = &t.rgba[(std::size_t(y) * width + x) * 4];
      p[0] = p[1] = p[2] = v;
      p[3] = 255;
    }
  }
  return t;
}

}  // namespace skitter::render::testing
