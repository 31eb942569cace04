#include "skitter/physics/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "skitter/core/math.hpp"
#include "skitter/core/quote.hpp"
#include "skitter/physics/error.hpp"

namespace skitter::physics {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error("TerrainDesc: " + what);
}

bool is_finite2(const glm::vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

// splitmix64 finaliser: integer hashing, so the noise is the same on every platform and library.
std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// A value in [-1, 1] for lattice point (ix, iz) of one octave.
float lattice_value(std::int64_t ix, std::int64_t iz, std::uint64_t seed, int octave) {
  const std::uint64_t h = mix64(
      seed ^ mix64(static_cast<std::uint64_t>(octave) ^
                   mix64(static_cast<std::uint64_t>(ix) ^ mix64(static_cast<std::uint64_t>(iz)))));
  return static_cast<float>(h >> 40) * (2.0f / 16777216.0f) - 1.0f;
}

float fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

float value_noise(float x, float z, std::uint64_t seed, int octave) {
  const float fx = std::floor(x);
  const float fz = std::floor(z);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iz = static_cast<std::int64_t>(fz);
  const float tx = fade(x - fx);
  const float tz = fade(z - fz);
  const float v00 = lattice_value(ix, iz, seed, octave);
  const float v10 = lattice_value(ix + 1, iz, seed, octave);
  const float v01 = lattice_value(ix, iz + 1, seed, octave);
  const float v11 = lattice_value(ix + 1, iz + 1, seed, octave);
  const float a = v00 + (v10 - v00) * tx;
  const float b = v01 + (v11 - v01) * tx;
  return a + (b - a) * tz;
}

float hills_height(const HillsDesc& hills, std::uint64_t seed, float x, float z) {
  if (hills.amplitude == 0.0f) return 0.0f;
  float sum = 0.0f;
  float norm = 0.0f;
  float amplitude = 1.0f;
  float frequency = 1.0f / hills.wavelength;
  for (int octave = 0; octave < hills.octaves; ++octave) {
    sum += amplitude * value_noise(x * frequency, z * frequency, seed, octave);
    norm += amplitude;
    amplitude *= 0.5f;
    frequency *= 2.0f;
  }
  return hills.amplitude * sum / norm;
}

float steps_height(const StepsDesc& steps, const glm::vec2& p) {
  const glm::vec2 dir = glm::normalize(steps.direction);
  const float s = glm::dot(p - steps.position, dir);
  if (s < 0.0f) return 0.0f;
  const float treads = s / steps.step_depth;
  const int tread = treads >= static_cast<float>(steps.count - 1)
                        ? steps.count
                        : static_cast<int>(std::floor(treads)) + 1;
  return steps.step_height * static_cast<float>(tread);
}

float ramp_height(const RampDesc& ramp, const glm::vec2& p) {
  const glm::vec2 dir = glm::normalize(ramp.direction);
  const glm::vec2 across(-dir.y, dir.x);
  const glm::vec2 d = p - ramp.position;
  const float s = glm::dot(d, dir);
  const float lateral = glm::dot(d, across);
  if (s < 0.0f || s > ramp.length || std::fabs(lateral) > 0.5f * ramp.width) return 0.0f;
  return ramp.rise * (s / ramp.length);
}

void check_direction(const glm::vec2& direction, const std::string& what) {
  if (!is_finite2(direction)) fail(what + ".direction is not finite");
  if (!(glm::length(direction) > 1e-6f)) fail(what + ".direction is zero");
}

}  // namespace

void TerrainDesc::validate() const {
  if (!std::isfinite(size) || !(size > 0.0f)) fail("size must be finite and > 0");
  if (size > kMaxSize) fail("size must be <= " + std::to_string(kMaxSize) + " m");
  if (cells_per_side < 1 || cells_per_side > kMaxCellsPerSide) {
    fail("cells_per_side is " + std::to_string(cells_per_side) + ", must be in 1.." +
         std::to_string(kMaxCellsPerSide));
  }
  if (!std::isfinite(noise.amplitude) || noise.amplitude < 0.0f) {
    fail("noise.amplitude must be finite and >= 0");
  }
  if (!std::isfinite(noise.wavelength) || !(noise.wavelength > 0.0f)) {
    fail("noise.wavelength must be finite and > 0");
  }
  if (noise.octaves < 1 || noise.octaves > 8) fail("noise.octaves must be in 1..8");
  for (std::size_t i = 0; i < staircases.size(); ++i) {
    const StepsDesc& s = staircases[i];
    const std::string what = "staircases[" + std::to_string(i) + "]";
    if (!is_finite2(s.position)) fail(what + ".position is not finite");
    check_direction(s.direction, what);
    if (!std::isfinite(s.step_height)) fail(what + ".step_height is not finite");
    if (!std::isfinite(s.step_depth) || !(s.step_depth > 0.0f)) {
      fail(what + ".step_depth must be finite and > 0");
    }
    if (s.count < 1 || s.count > 10000) fail(what + ".count must be in 1..10000");
  }
  for (std::size_t i = 0; i < ramps.size(); ++i) {
    const RampDesc& r = ramps[i];
    const std::string what = "ramps[" + std::to_string(i) + "]";
    if (!is_finite2(r.position)) fail(what + ".position is not finite");
    check_direction(r.direction, what);
    if (!std::isfinite(r.length) || !(r.length > 0.0f))
      fail(what + ".length must be finite and > 0");
    if (!std::isfinite(r.width) || !(r.width > 0.0f)) fail(what + ".width must be finite and > 0");
    if (!std::isfinite(r.rise)) fail(what + ".rise is not finite");
  }
}

TerrainDesc TerrainDesc::grown_to_cover(float half_extent) const {
  validate();
  if (!std::isfinite(half_extent)) fail("the extent to cover is not finite");
  const double cell = static_cast<double>(size) / cells_per_side;
  const double missing = static_cast<double>(half_extent) - 0.5 * static_cast<double>(size);
  if (!(missing > 0.0)) return *this;
  const double cells_per_edge = std::ceil(missing / cell);
  const double cells = cells_per_side + 2.0 * cells_per_edge;
  if (cells > kMaxCellsPerSide || cells * cell > kMaxSize) {
    fail("cannot grow the terrain to cover " + std::to_string(half_extent) +
         " m from its centre: it would need " + std::to_string(cells * cell) + " m in " +
         std::to_string(static_cast<long long>(cells)) + " cells (limits " +
         std::to_string(kMaxSize) + " m, " + std::to_string(kMaxCellsPerSide) + " cells)");
  }
  TerrainDesc grown = *this;
  grown.cells_per_side = static_cast<int>(cells);
  grown.size = static_cast<float>(cells * cell);
  return grown;
}

TerrainDesc TerrainDesc::flat() {
  TerrainDesc desc;
  desc.size = 64.0f;
  desc.cells_per_side = 64;
  return desc;
}

TerrainDesc TerrainDesc::hills(std::uint64_t seed) {
  TerrainDesc desc;
  desc.seed = seed;
  desc.noise = HillsDesc{1.5f, 16.0f, 4};
  return desc;
}

TerrainDesc TerrainDesc::steps(std::uint64_t seed) {
  TerrainDesc desc;
  desc.seed = seed;
  // Risers every 1.5 m (3 cells): each tread is 1 m flat plus a one-cell (0.5 m) slope up.
  desc.staircases.push_back(StepsDesc{{2.0f, 0.0f}, {1.0f, 0.0f}, 0.15f, 1.5f, 6});
  return desc;
}

TerrainDesc TerrainDesc::mixed(std::uint64_t seed) {
  TerrainDesc desc;
  desc.seed = seed;
  desc.noise = HillsDesc{0.4f, 12.0f, 3};
  desc.staircases.push_back(StepsDesc{{0.0f, 6.0f}, {0.0f, 1.0f}, 0.12f, 1.5f, 5});
  desc.ramps.push_back(RampDesc{{-4.0f, -14.0f}, {1.0f, 0.0f}, 10.0f, 5.0f, 1.2f});
  return desc;
}

TerrainDesc terrain_desc_from_name(std::string_view name, std::uint64_t seed) {
  if (name == "flat") return TerrainDesc::flat();
  if (name == "hills") return TerrainDesc::hills(seed);
  if (name == "steps") return TerrainDesc::steps(seed);
  if (name == "mixed") return TerrainDesc::mixed(seed);
  throw Error("unknown terrain " + core::quoted_excerpt(name) +
              " (expected flat, hills, steps or mixed)");
}

Heightfield::Heightfield(const TerrainDesc& desc) {
  desc.validate();
  size_ = desc.size;
  cells_ = desc.cells_per_side;
  cell_size_ = size_ / static_cast<float>(cells_);
  const int side = cells_ + 1;
  heights_.resize(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  min_height_ = std::numeric_limits<float>::infinity();
  max_height_ = -std::numeric_limits<float>::infinity();
  for (int iz = 0; iz < side; ++iz) {
    for (int ix = 0; ix < side; ++ix) {
      const glm::vec3 p = vertex_position(ix, iz);
      const glm::vec2 xz(p.x, p.z);
      float h = hills_height(desc.noise, desc.seed, p.x, p.z);
      for (const StepsDesc& s : desc.staircases) h += steps_height(s, xz);
      for (const RampDesc& r : desc.ramps) h += ramp_height(r, xz);
      heights_[static_cast<std::size_t>(iz) * side + ix] = h;
      min_height_ = std::min(min_height_, h);
      max_height_ = std::max(max_height_, h);
    }
  }
}

float Heightfield::vertex_height(int ix, int iz) const {
  ix = std::clamp(ix, 0, cells_);
  iz = std::clamp(iz, 0, cells_);
  return heights_[static_cast<std::size_t>(iz) * (cells_ + 1) + ix];
}

glm::vec3 Heightfield::vertex_position(int ix, int iz) const {
  const float half = 0.5f * size_;
  return glm::vec3(-half + static_cast<float>(ix) * cell_size_,
                   heights_.empty() ? 0.0f : vertex_height(ix, iz),
                   -half + static_cast<float>(iz) * cell_size_);
}

Heightfield::CellPoint Heightfield::locate(float x, float z) const {
  const float half = 0.5f * size_;
  auto axis = [&](float v, int* cell, float* frac) {
    if (std::isnan(v)) v = 0.0f;
    const float u = (std::clamp(v, -half, half) + half) / cell_size_;
    *cell = std::clamp(static_cast<int>(std::floor(u)), 0, cells_ - 1);
    *frac = std::clamp(u - static_cast<float>(*cell), 0.0f, 1.0f);
  };
  CellPoint p{};
  axis(x, &p.ix, &p.fx);
  axis(z, &p.iz, &p.fz);
  return p;
}

float Heightfield::height_at(float x, float z) const {
  const CellPoint p = locate(x, z);
  const float h00 = vertex_height(p.ix, p.iz);
  const float h10 = vertex_height(p.ix + 1, p.iz);
  const float h01 = vertex_height(p.ix, p.iz + 1);
  const float h11 = vertex_height(p.ix + 1, p.iz + 1);
  // The two triangles of a cell share the (0,0)-(1,1) diagonal.
  if (p.fz >= p.fx) return h00 + p.fz * (h01 - h00) + p.fx * (h11 - h01);
  return h00 + p.fx * (h10 - h00) + p.fz * (h11 - h10);
}

glm::vec3 Heightfield::normal_at(float x, float z) const {
  const CellPoint p = locate(x, z);
  const float h00 = vertex_height(p.ix, p.iz);
  const float h10 = vertex_height(p.ix + 1, p.iz);
  const float h01 = vertex_height(p.ix, p.iz + 1);
  const float h11 = vertex_height(p.ix + 1, p.iz + 1);
  // The gradient of the plane through the triangle, then n = (-dh/dx, 1, -dh/dz) normalised.
  float dhdx, dhdz;
  if (p.fz >= p.fx) {
    dhdx = (h11 - h01) / cell_size_;
    dhdz = (h01 - h00) / cell_size_;
  } else {
    dhdx = (h10 - h00) / cell_size_;
    dhdz = (h11 - h10) / cell_size_;
  }
  return glm::normalize(glm::vec3(-dhdx, 1.0f, -dhdz));
}

TriangleMesh Heightfield::to_mesh() const {
  TriangleMesh mesh;
  const int side = cells_ + 1;
  mesh.positions.reserve(static_cast<std::size_t>(side) * side);
  for (int iz = 0; iz < side; ++iz) {
    for (int ix = 0; ix < side; ++ix) mesh.positions.push_back(vertex_position(ix, iz));
  }
  mesh.indices.reserve(static_cast<std::size_t>(cells_) * cells_ * 6);
  for (int iz = 0; iz < cells_; ++iz) {
    for (int ix = 0; ix < cells_; ++ix) {
      const auto v00 = static_cast<std::uint32_t>(iz * side + ix);
      const std::uint32_t v10 = v00 + 1;
      const auto v01 = static_cast<std::uint32_t>(v00 + side);
      const std::uint32_t v11 = v01 + 1;
      // Counter-clockwise seen from above (+Y), both halves.
      mesh.indices.insert(mesh.indices.end(), {v00, v01, v11, v00, v11, v10});
    }
  }
  return mesh;
}

}  // namespace skitter::physics
