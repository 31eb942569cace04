#include "spider_mesh.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "skitter/core/math.hpp"

namespace skitter::spider_asset {
namespace {

using anim::LegJoint;
using anim::rig_leg_joint;

constexpr float kTwoPi = 2.0f * core::kPi;

glm::vec2 atlas_uv(const AtlasRegion& region, float u, float v) {
  // A 4-texel margin on a 256 texture keeps linear filtering inside the region.
  constexpr float kMargin = 4.0f / 256.0f;
  const float w = region.u1 - region.u0 - 2.0f * kMargin;
  const float h = region.v1 - region.v0 - 2.0f * kMargin;
  return {region.u0 + kMargin + u * w, region.v0 + kMargin + v * h};
}

// A pole vertex serves the one triangle of its column: on the first row the triangle to its left,
// on the last row the one to its right; its u is the middle of that column.
float pole_u(int column, int columns, bool first_row) {
  const float c = static_cast<float>(column) + (first_row ? -0.5f : 0.5f);
  return std::clamp(c / static_cast<float>(columns), 0.0f, 1.0f);
}

SkinnedVertex rigid_vertex(int joint) {
  SkinnedVertex v;
  v.joints = {static_cast<std::uint8_t>(joint), 0, 0, 0};
  v.weights = {1.0f, 0.0f, 0.0f, 0.0f};
  return v;
}

// A rows x (columns + 1) grid of vertices (the last column repeats the first with u = 1), closed
// around and open along; adds the triangles, skipping those collapsed at a pole row.
void add_grid_triangles(SpiderMesh& mesh, std::uint32_t first, int rows, int columns,
                        bool flip = false) {
  const auto stride = static_cast<std::uint32_t>(columns + 1);
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const std::uint32_t a =
          first + static_cast<std::uint32_t>(r) * stride + static_cast<std::uint32_t>(c);
      const std::uint32_t b = a + 1;
      const std::uint32_t d = a + stride;
      const std::uint32_t e = d + 1;
      const auto& va = mesh.vertices[a].position;
      const auto& vb = mesh.vertices[b].position;
      const auto& vd = mesh.vertices[d].position;
      const auto& ve = mesh.vertices[e].position;
      const auto push = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
        if (flip) std::swap(j, k);
        mesh.indices.insert(mesh.indices.end(), {i, j, k});
      };
      if (va != vb) push(a, d, b);  // not collapsed at this row
      if (vd != ve) push(b, d, e);
    }
  }
}

// A latitude/longitude ellipsoid, rows from +Y down to -Y, weighted wholly to one joint.
void add_ellipsoid(SpiderMesh& mesh, const glm::vec3& centre, const glm::vec3& semi_axes, int rows,
                   int columns, const AtlasRegion& region, int joint) {
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int r = 0; r <= rows; ++r) {
    const float v = static_cast<float>(r) / static_cast<float>(rows);
    for (int c = 0; c <= columns; ++c) {
      float u = static_cast<float>(c) / static_cast<float>(columns);
      // Pole vertices take the middle of their segment so the texture does not shear there.
      if (r == 0 || r == rows) u = pole_u(c, columns, r == 0);
      const glm::vec3 d = sphere_direction(u, v);
      SkinnedVertex vertex = rigid_vertex(joint);
      vertex.position = centre + d * semi_axes;
      vertex.normal = glm::normalize(d / semi_axes);
      vertex.uv = atlas_uv(region, u, v);
      if (r == 0 || r == rows) vertex.position = centre + glm::vec3(0, d.y, 0) * semi_axes;
      mesh.vertices.push_back(vertex);
    }
  }
  add_grid_triangles(mesh, first, rows + 1, columns);
}

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// One ring of a leg tube: centre, direction along the leg, radius, and its two joints' weights.
struct Ring {
  glm::vec3 centre{0.0f};
  glm::vec3 tangent{0.0f};
  float radius = 0.0f;
  float along = 0.0f;  // texture v in [0, 1]
  int joint_a = 0;
  int joint_b = 0;
  float weight_b = 0.0f;
};

// The rings of leg `leg` along its polyline hip -> coxa end -> knee -> foot, the bends at the coxa
// end and knee rounded by quadratic Bezier arcs, with a rounded cap behind the hip and a tip that
// closes exactly on the foot point.
std::vector<Ring> leg_rings(const anim::LegLayout& layout, const anim::SpiderRig& rig, int leg) {
  const int coxa = rig_leg_joint(leg, LegJoint::coxa);
  const std::array<glm::vec3, 4> p = {rig.bind_positions[static_cast<std::size_t>(coxa)],
                                      rig.bind_positions[static_cast<std::size_t>(coxa + 1)],
                                      rig.bind_positions[static_cast<std::size_t>(coxa + 2)],
                                      rig.bind_positions[static_cast<std::size_t>(coxa + 3)]};
  const std::array<float, 3> length = {glm::length(p[1] - p[0]), glm::length(p[2] - p[1]),
                                       glm::length(p[3] - p[2])};
  const std::array<glm::vec3, 3> dir = {(p[1] - p[0]) / length[0], (p[2] - p[1]) / length[1],
                                        (p[3] - p[2]) / length[2]};
  // Arc length (along the unrounded polyline) of each joint.
  const std::array<float, 4> at = {0.0f, length[0], length[0] + length[1],
                                   length[0] + length[1] + length[2]};
  const float scale = layout.reach() / 0.76f;  // sizes below are for the default 0.76 m leg
  const float coxa_radius = 0.034f * scale;
  const float cap = coxa_radius;
  const float tip = 0.03f * scale;
  // Half-widths of the rounded bends (also the skin blend regions).
  const std::array<float, 2> bend = {
      std::min(0.03f * scale, 0.4f * length[0]),
      std::min(0.07f * scale, 0.3f * std::min(length[1], length[2]))};
  const float total = at[3];

  const auto radius_at = [&](float s) {
    float r;
    if (s < at[1]) {
      r = coxa_radius;
    } else if (s < at[2]) {
      const float t = (s - at[1]) / length[1];
      r = (0.031f - 0.007f * t) * scale;
    } else {
      const float t = (s - at[2]) / length[2];
      r = (0.025f - 0.016f * t) * scale;
    }
    // Bulges: a collar at the coxa end, the knee.
    const float collar = (s - at[1]) / (0.5f * bend[0]);
    const float knee = (s - at[2]) / (0.6f * bend[1]);
    r += 0.006f * scale * std::exp(-collar * collar) + 0.015f * scale * std::exp(-knee * knee);
    // Rounded ends: a half-ellipse behind the hip and at the foot tip.
    if (s < 0.0f) r *= std::sqrt(std::max(0.0f, 1.0f - (s / cap) * (s / cap)));
    if (s > total - tip) {
      const float t = (s - (total - tip)) / tip;
      r *= std::sqrt(std::max(0.0f, 1.0f - t * t));
    }
    return r;
  };

  // Arc-length samples: coarse along straight parts, fine through the bends and the ends.
  std::vector<float> samples;
  const auto add_range = [&](float from, float to, int count) {
    for (int i = 0; i < count; ++i) {
      samples.push_back(from + (to - from) * static_cast<float>(i) / static_cast<float>(count));
    }
  };
  const std::array<float, 4> cap_steps = {-1.0f, -0.8f, -0.5f, 0.0f};
  for (float f : cap_steps) samples.push_back(f * cap);
  samples.pop_back();
  add_range(0.0f, at[1] - bend[0], 2);
  add_range(at[1] - bend[0], at[1] + bend[0], 6);
  add_range(at[1] + bend[0], at[2] - bend[1], 8);
  add_range(at[2] - bend[1], at[2] + bend[1], 10);
  add_range(at[2] + bend[1], total - tip, 10);
  const std::array<float, 5> tip_steps = {0.0f, 0.5f, 0.8f, 0.95f, 1.0f};
  for (float f : tip_steps) samples.push_back(total - tip + f * tip);

  std::vector<Ring> rings;
  rings.reserve(samples.size());
  for (float s : samples) {
    Ring ring;
    ring.radius = radius_at(s);
    ring.along = (s + cap) / (total + cap);
    // Position on the polyline, then rounded through a bend.
    const int bone = s < at[1] ? 0 : (s < at[2] ? 1 : 2);
    ring.centre = p[static_cast<std::size_t>(bone)] +
                  dir[static_cast<std::size_t>(bone)] * (s - at[static_cast<std::size_t>(bone)]);
    ring.tangent = dir[static_cast<std::size_t>(bone)];
    ring.joint_a = coxa + bone;
    ring.joint_b = ring.joint_a;
    for (int corner = 0; corner < 2; ++corner) {
      const float w = bend[static_cast<std::size_t>(corner)];
      const float offset = s - at[static_cast<std::size_t>(corner + 1)];
      if (std::abs(offset) >= w) continue;
      const float u = (offset + w) / (2.0f * w);
      const glm::vec3& k = p[static_cast<std::size_t>(corner + 1)];
      const glm::vec3& d_in = dir[static_cast<std::size_t>(corner)];
      const glm::vec3& d_out = dir[static_cast<std::size_t>(corner + 1)];
      const glm::vec3 a = k - w * d_in;
      const glm::vec3 c = k + w * d_out;
      ring.centre = (1 - u) * (1 - u) * a + 2 * u * (1 - u) * k + u * u * c;
      ring.tangent = glm::normalize((1 - u) * d_in + u * d_out);
      // Skin: parent bone to child bone across the bend.
      ring.joint_a = coxa + corner;
      ring.joint_b = coxa + corner + 1;
      ring.weight_b = smoothstep(-w, w, offset);
    }
    if (s > total - tip) {
      // The tip belongs to the foot joint (it turns with the tibia, so the blend is seamless).
      ring.joint_a = coxa + 2;
      ring.joint_b = coxa + 3;
      ring.weight_b = smoothstep(total - tip, total, s);
    }
    rings.push_back(ring);
  }
  return rings;
}

void add_leg(SpiderMesh& mesh, const anim::SpiderConfig& config, const anim::SpiderRig& rig,
             int leg, int columns) {
  const std::vector<Ring> rings = leg_rings(config.legs[static_cast<std::size_t>(leg)], rig, leg);
  const auto frame = rig.bind_bone_frames[static_cast<std::size_t>(3 * leg)];
  const glm::vec3 plane_normal = frame[1];  // perpendicular to every tangent of this leg
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  const int rows = static_cast<int>(rings.size());
  for (int r = 0; r < rows; ++r) {
    const Ring& ring = rings[static_cast<std::size_t>(r)];
    const glm::vec3 side = plane_normal;
    const glm::vec3 other = glm::cross(ring.tangent, side);
    for (int c = 0; c <= columns; ++c) {
      float u = static_cast<float>(c) / static_cast<float>(columns);
      const bool pole = r == 0 || r == rows - 1;
      if (pole) u = pole_u(c, columns, r == 0);
      const float angle = kTwoPi * u;
      const glm::vec3 radial = std::cos(angle) * side + std::sin(angle) * other;
      SkinnedVertex v;
      v.position = pole ? ring.centre : ring.centre + ring.radius * radial;
      v.uv = atlas_uv(kLegRegion, u, ring.along);
      v.normal = radial;  // refined below from the neighbouring rings
      if (ring.weight_b <= 0.0f || ring.joint_a == ring.joint_b) {
        v.joints = {static_cast<std::uint8_t>(ring.joint_a), 0, 0, 0};
        v.weights = {1.0f, 0.0f, 0.0f, 0.0f};
      } else if (ring.weight_b >= 1.0f) {
        v.joints = {static_cast<std::uint8_t>(ring.joint_b), 0, 0, 0};
        v.weights = {1.0f, 0.0f, 0.0f, 0.0f};
      } else {
        v.joints = {static_cast<std::uint8_t>(ring.joint_a),
                    static_cast<std::uint8_t>(ring.joint_b), 0, 0};
        v.weights = {1.0f - ring.weight_b, ring.weight_b, 0.0f, 0.0f};
      }
      mesh.vertices.push_back(v);
    }
  }
  // Smooth normals from the surface's slope between neighbouring rings: the radial direction
  // tilted by how fast the radius changes along the tube (dr/ds), and the end points along the
  // axis.
  for (int r = 0; r < rows; ++r) {
    const Ring& ring = rings[static_cast<std::size_t>(r)];
    const Ring& prev = rings[static_cast<std::size_t>(std::max(r - 1, 0))];
    const Ring& next = rings[static_cast<std::size_t>(std::min(r + 1, rows - 1))];
    const float ds = glm::length(next.centre - prev.centre);
    const float slope = ds > 0.0f ? (next.radius - prev.radius) / ds : 0.0f;
    for (int c = 0; c <= columns; ++c) {
      SkinnedVertex& v = mesh.vertices[first + static_cast<std::uint32_t>(r * (columns + 1) + c)];
      if (r == 0) {
        v.normal = -ring.tangent;
      } else if (r == rows - 1) {
        v.normal = ring.tangent;
      } else {
        v.normal = glm::normalize(v.normal - slope * ring.tangent);
      }
    }
  }
  add_grid_triangles(mesh, first, rows, columns, /*flip=*/true);
}

}  // namespace

glm::vec3 sphere_direction(float u, float v) {
  const float theta = core::kPi * v;
  const float phi = kTwoPi * (u - 0.5f);
  return {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
}

SpiderMesh build_spider_mesh(const anim::SpiderConfig& config, const anim::SpiderRig& rig) {
  config.validate();
  SpiderMesh mesh;
  const float r = config.body_radius;
  add_ellipsoid(mesh, glm::vec3(0.0f), kBodySemiAxes * r, 24, 32, kBodyRegion, anim::kRigBodyJoint);
  add_ellipsoid(mesh, rig.head_local + kHeadCentreOffset * r, kHeadSemiAxes * r, 16, 24,
                kHeadRegion, anim::kRigHeadJoint);
  for (int leg = 0; leg < config.leg_count; ++leg) add_leg(mesh, config, rig, leg, 12);
  return mesh;
}

}  // namespace skitter::spider_asset
