#pragma once
/// @file
/// Heightfield terrain: a description (seeded noise hills, staircases, ramps), the height grid it
/// produces, and the triangle mesh of that grid.
///
/// The terrain is a square of side `size` metres centred at the origin on the XZ plane, split into
/// cells_per_side x cells_per_side square cells; heights are sampled at the (cells_per_side + 1)^2
/// grid vertices and each cell is split into two triangles along its (x0, z0)-(x1, z1) diagonal.
/// Features add up: height = hills noise + every staircase + every ramp. A feature's sharp edges
/// (a stair riser, a ramp's sides) become one-cell-wide slopes in the grid.

#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "skitter/physics/error.hpp"
#include "skitter/physics/triangle_mesh.hpp"

namespace skitter::physics {

/// Fractal value noise: `octaves` layers, each with half the wavelength and half the amplitude of
/// the one before, scaled so the height stays within [-amplitude, amplitude].
struct HillsDesc {
  float amplitude = 0.0f;    ///< metres; 0 turns hills off
  float wavelength = 16.0f;  ///< metres, of the first octave
  int octaves = 4;           ///< 1..8
};

/// A staircase climbing along `direction` (XZ, normalised by the generator), running across the
/// whole terrain. With s = dot(p - position, direction): height 0 for s < 0; tread k (k = 1..count)
/// covers s in [(k-1) * step_depth, k * step_depth) at height k * step_height; the top tread
/// (k = count) continues for all larger s.
struct StepsDesc {
  glm::vec2 position{0.0f};         ///< XZ point where the first riser stands
  glm::vec2 direction{1.0f, 0.0f};  ///< XZ climbing direction, non-zero
  float step_height = 0.2f;         ///< metres, may be negative (a staircase down)
  float step_depth = 1.0f;          ///< metres, > 0
  int count = 5;                    ///< 1..10000
};

/// A wedge ramp: with s = dot(p - position, direction) and lateral offset l, it adds
/// rise * s / length where 0 <= s <= length and |l| <= width / 2, and nothing elsewhere (its sides
/// and its top end drop back to the ground).
struct RampDesc {
  glm::vec2 position{0.0f};         ///< XZ centre of the ramp's bottom edge
  glm::vec2 direction{1.0f, 0.0f};  ///< XZ uphill direction, non-zero
  float length = 8.0f;              ///< metres along direction, > 0
  float width = 4.0f;               ///< metres across, > 0
  float rise = 1.0f;                ///< metres gained over the length, may be negative
};

/// What a Heightfield is made of: size, resolution, seed, hills, staircases and ramps.
struct TerrainDesc {
  static constexpr int kMaxCellsPerSide = 4096;
  static constexpr float kMaxSize = 100000.0f;

  float size = 64.0f;        ///< metres, side of the square, in (0, kMaxSize]
  int cells_per_side = 128;  ///< 1..kMaxCellsPerSide
  std::uint64_t seed = 0;    ///< drives the hills noise
  HillsDesc noise;           ///< seeded noise hills
  std::vector<StepsDesc> staircases;
  std::vector<RampDesc> ramps;

  /// No features: the plane y = 0.
  bool is_flat() const { return noise.amplitude == 0.0f && staircases.empty() && ramps.empty(); }

  /// Throws physics::Error naming the first bad field (non-finite values, size <= 0 or too
  /// large, cells_per_side out of range, a zero direction, octaves/count out of range, ...).
  void validate() const;

  /// The same terrain over a square whose half side is at least `half_extent` metres: whole cells
  /// are added on every side, so every vertex already there keeps its position and height (exactly
  /// when the cell size is a binary fraction, as in the presets). A square that already covers it
  /// is returned unchanged. Throws physics::Error if the grown square would pass kMaxSize or
  /// kMaxCellsPerSide, or half_extent is not finite.
  TerrainDesc grown_to_cover(float half_extent) const;

  /// Presets, 64 m squares of 0.5 m cells (flat: 1 m cells).
  static TerrainDesc flat();
  static TerrainDesc hills(std::uint64_t seed);  ///< rolling hills, up to 1.5 m
  static TerrainDesc steps(std::uint64_t seed);  ///< a 6-step staircase along +X, no noise
  /// Low hills, a staircase along +Z and a ramp along +X: the game's walking course.
  static TerrainDesc mixed(std::uint64_t seed);
};

/// The preset called "flat", "hills", "steps" or "mixed"; throws physics::Error otherwise.
TerrainDesc terrain_desc_from_name(std::string_view name, std::uint64_t seed);

/// The height grid of a TerrainDesc, its exact surface height and normal, and its mesh.
class Heightfield {
 public:
  /// Validates desc (throws physics::Error) and samples its heights.
  explicit Heightfield(const TerrainDesc& desc);

  float size() const { return size_; }
  int cells_per_side() const { return cells_; }
  float cell_size() const { return cell_size_; }
  int vertices_per_side() const { return cells_ + 1; }
  /// Height of grid vertex (ix, iz), 0 <= ix, iz <= cells_per_side; its world position.
  float vertex_height(int ix, int iz) const;
  glm::vec3 vertex_position(int ix, int iz) const;
  /// Row-major heights, index iz * vertices_per_side() + ix.
  const std::vector<float>& heights() const { return heights_; }
  float min_height() const { return min_height_; }
  float max_height() const { return max_height_; }

  /// The height of the mesh surface above (x, z): barycentric within the triangle of to_mesh() that
  /// contains the point, so it equals a downward ray cast (to rounding). Points outside the square
  /// are clamped onto it; a NaN coordinate is treated as 0.
  float height_at(float x, float z) const;
  /// The unit (upward) normal of that triangle.
  glm::vec3 normal_at(float x, float z) const;

  /// Vertex (ix, iz) is positions[iz * vertices_per_side() + ix]; triangle 2 * (iz * cells + ix)
  /// is cell (ix, iz)'s half with z - z0 >= x - x0 and 2 * (...) + 1 the other half.
  TriangleMesh to_mesh() const;

 private:
  struct CellPoint {
    int ix, iz;
    float fx, fz;  ///< position inside the cell, each in [0, 1]
  };
  CellPoint locate(float x, float z) const;

  float size_ = 0.0f;
  int cells_ = 0;
  float cell_size_ = 0.0f;
  std::vector<float> heights_;
  float min_height_ = 0.0f;
  float max_height_ = 0.0f;
};

}  // namespace skitter::physics
