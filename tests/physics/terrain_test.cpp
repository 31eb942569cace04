// Heightfield terrain: analytic heights of the features, height_at == ray cast, determinism,
// presets and every invalid TerrainDesc field.

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "reference_raycast.hpp"
#include "skitter/physics/bvh.hpp"
#include "skitter/physics/terrain.hpp"

namespace skitter::physics {
namespace {

using ::testing::HasSubstr;
using testing::TestRandom;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(Heightfield, FlatTerrainIsExactlyThePlaneYZero) {
  const Heightfield field(TerrainDesc::flat());
  EXPECT_TRUE(TerrainDesc::flat().is_flat());
  for (float h : field.heights()) EXPECT_EQ(h, 0.0f);
  TestRandom random(1);
  for (int i = 0; i < 200; ++i) {
    const float x = random.uniform(-40.0f, 40.0f);  // also outside the 64 m square
    const float z = random.uniform(-40.0f, 40.0f);
    EXPECT_EQ(field.height_at(x, z), 0.0f);
    EXPECT_EQ(field.normal_at(x, z), glm::vec3(0.0f, 1.0f, 0.0f));
  }
}

TEST(Heightfield, GridLayoutAndMesh) {
  TerrainDesc desc = TerrainDesc::hills(2);
  desc.size = 10.0f;
  desc.cells_per_side = 5;
  const Heightfield field(desc);
  EXPECT_EQ(field.cell_size(), 2.0f);
  EXPECT_EQ(field.vertices_per_side(), 6);
  EXPECT_EQ(field.vertex_position(0, 0), glm::vec3(-5.0f, field.vertex_height(0, 0), -5.0f));
  EXPECT_EQ(field.vertex_position(5, 5), glm::vec3(5.0f, field.vertex_height(5, 5), 5.0f));
  const TriangleMesh mesh = field.to_mesh();
  EXPECT_NO_THROW(mesh.validate());
  EXPECT_EQ(mesh.positions.size(), 36u);
  EXPECT_EQ(mesh.triangle_count(), 50u);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::vec3 a = mesh.positions[mesh.indices[3 * t]];
    const glm::vec3 b = mesh.positions[mesh.indices[3 * t + 1]];
    const glm::vec3 c = mesh.positions[mesh.indices[3 * t + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).y, 0.0f) << "triangle " << t << " faces down";
  }
  // At a vertex, height_at is the vertex's height.
  EXPECT_FLOAT_EQ(field.height_at(-1.0f, 3.0f), field.vertex_height(2, 4));
}

TEST(Heightfield, RampHeightIsTheAnalyticLinearFunction) {
  // Ramp from x = -4 to x = 4 (rise 2 m), 6 m wide across z in [-3, 3], on 0.5 m cells.
  TerrainDesc desc;
  desc.size = 32.0f;
  desc.cells_per_side = 64;
  desc.ramps.push_back(RampDesc{{-4.0f, 0.0f}, {1.0f, 0.0f}, 8.0f, 6.0f, 2.0f});
  const Heightfield field(desc);
  TestRandom random(3);
  for (int i = 0; i < 300; ++i) {
    // Keep one cell away from the ramp's sharp ends and sides.
    const float x = random.uniform(-3.5f, 3.5f);
    const float z = random.uniform(-2.5f, 2.5f);
    EXPECT_NEAR(field.height_at(x, z), 2.0f * (x + 4.0f) / 8.0f, 1e-5f) << x << " " << z;
    const glm::vec3 n = field.normal_at(x, z);
    // The slope 2/8 in x: normal (-0.25, 1, 0) normalised.
    EXPECT_NEAR(n.x, -0.25f / std::sqrt(1.0625f), 1e-5f);
    EXPECT_NEAR(n.z, 0.0f, 1e-6f);
  }
  EXPECT_EQ(field.height_at(-10.0f, 0.0f), 0.0f);  // before the ramp
  EXPECT_EQ(field.height_at(10.0f, 0.0f), 0.0f);   // past its top end
  EXPECT_EQ(field.height_at(0.0f, 8.0f), 0.0f);    // beside it
}

TEST(Heightfield, DiagonalRampIsLinearAlongItsDirection) {
  TerrainDesc desc;
  desc.size = 32.0f;
  desc.cells_per_side = 64;
  const glm::vec2 dir = glm::normalize(glm::vec2(1.0f, 1.0f));
  desc.ramps.push_back(RampDesc{{-3.0f, -3.0f}, {1.0f, 1.0f}, 10.0f, 8.0f, -1.5f});
  const Heightfield field(desc);
  TestRandom random(4);
  for (int i = 0; i < 200; ++i) {
    const float s = random.uniform(1.0f, 9.0f);
    const float l = random.uniform(-3.0f, 3.0f);
    const glm::vec2 p = glm::vec2(-3.0f) + s * dir + l * glm::vec2(-dir.y, dir.x);
    EXPECT_NEAR(field.height_at(p.x, p.y), -1.5f * s / 10.0f, 1e-5f);
  }
}

TEST(Heightfield, StepTreadsAreAtStepHeightTimesIndex) {
  // The steps preset: risers every 1.5 m from x = 2, 0.15 m each, 6 steps, 0.5 m cells.
  const TerrainDesc desc = TerrainDesc::steps(0);
  ASSERT_EQ(desc.staircases.size(), 1u);
  const StepsDesc& stairs = desc.staircases[0];
  const Heightfield field(desc);
  for (int k = 1; k <= stairs.count; ++k) {
    // The first metre of each tread is flat (the last half metre is the riser's slope).
    for (float into : {0.0f, 0.3f, 0.5f, 0.9f, 1.0f}) {
      const float x = stairs.position.x + static_cast<float>(k - 1) * stairs.step_depth + into;
      for (float z : {-20.0f, 0.0f, 13.3f}) {
        EXPECT_NEAR(field.height_at(x, z), stairs.step_height * static_cast<float>(k), 1e-6f)
            << "tread " << k << " x " << x;
      }
    }
  }
  EXPECT_EQ(field.height_at(-10.0f, 0.0f), 0.0f);  // before the first riser
  EXPECT_NEAR(field.height_at(30.0f, 0.0f), stairs.step_height * stairs.count, 1e-6f);  // top
  // A riser is steep: 0.15 m over one 0.5 m cell.
  EXPECT_NEAR(field.normal_at(1.75f, 0.0f).y, 1.0f / std::sqrt(1.0f + 0.3f * 0.3f), 1e-5f);
}

TEST(Heightfield, HeightAtEqualsADownwardRayCast) {
  for (const char* name : {"hills", "steps", "mixed"}) {
    TerrainDesc desc = terrain_desc_from_name(name, 17);
    desc.cells_per_side = 40;  // 1.6 m cells
    const Heightfield field(desc);
    const Bvh bvh = Bvh::build(field.to_mesh());
    TestRandom random(8);
    for (int i = 0; i < 500; ++i) {
      const float x = random.uniform(-32.0f, 32.0f);
      const float z = random.uniform(-32.0f, 32.0f);
      const auto hit = bvh.closest_hit({{x, field.max_height() + 1.0f, z}, {0.0f, -1.0f, 0.0f}});
      ASSERT_TRUE(hit) << name << " " << x << " " << z;
      EXPECT_NEAR(field.height_at(x, z), hit->point.y, 2e-5f) << name << " " << x << " " << z;
      const glm::vec3 n = field.normal_at(x, z);
      EXPECT_NEAR(glm::length(n - hit->normal), 0.0f, 1e-4f) << name << " " << x << " " << z;
    }
  }
}

TEST(Heightfield, HillsStayWithinTheirAmplitude) {
  const TerrainDesc desc = TerrainDesc::hills(9);
  const Heightfield field(desc);
  EXPECT_LE(field.max_height(), desc.noise.amplitude);
  EXPECT_GE(field.min_height(), -desc.noise.amplitude);
  // ...and are actually hills, not a plane.
  EXPECT_GT(field.max_height() - field.min_height(), 0.5f * desc.noise.amplitude);
}

TEST(Heightfield, SameSeedSameMeshOtherSeedOtherMesh) {
  const TriangleMesh a = Heightfield(TerrainDesc::mixed(1)).to_mesh();
  const TriangleMesh b = Heightfield(TerrainDesc::mixed(1)).to_mesh();
  const TriangleMesh c = Heightfield(TerrainDesc::mixed(2)).to_mesh();
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.indices, b.indices);
  ASSERT_EQ(a.positions.size(), c.positions.size());
  float largest_difference = 0.0f;
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    largest_difference =
        std::max(largest_difference, std::fabs(a.positions[i].y - c.positions[i].y));
  }
  EXPECT_GT(largest_difference, 0.05f);
}

TEST(Heightfield, OutsideTheSquareAndNaNCoordinatesAreDefined) {
  const Heightfield field(TerrainDesc::hills(4));
  EXPECT_EQ(field.height_at(1000.0f, 5.0f), field.height_at(32.0f, 5.0f));
  EXPECT_EQ(field.height_at(-5.0f, -1e30f), field.height_at(-5.0f, -32.0f));
  EXPECT_EQ(field.height_at(kNaN, kNaN), field.height_at(0.0f, 0.0f));
  EXPECT_TRUE(std::isfinite(field.height_at(std::numeric_limits<float>::infinity(), 0.0f)));
  const glm::vec3 n = field.normal_at(kNaN, 3.0f);
  EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
}

TEST(TerrainDesc, GrownToCoverAddsWholeCellsAndKeepsEveryVertex) {
  const TerrainDesc hills = TerrainDesc::hills(7);          // 64 m, 0.5 m cells
  EXPECT_EQ(hills.grown_to_cover(31.0f).size, hills.size);  // already covered: unchanged
  // 40 m from the centre needs 8 m more on each side: 16 cells of 0.5 m per edge.
  const TerrainDesc grown = hills.grown_to_cover(40.0f);
  EXPECT_EQ(grown.cells_per_side, 128 + 2 * 16);
  EXPECT_FLOAT_EQ(grown.size, 80.0f);
  const Heightfield before(hills);
  const Heightfield after(grown);
  for (int iz = 0; iz <= 128; iz += 9) {
    for (int ix = 0; ix <= 128; ix += 7) {
      EXPECT_EQ(after.vertex_position(ix + 16, iz + 16), before.vertex_position(ix, iz));
      EXPECT_EQ(after.vertex_height(ix + 16, iz + 16), before.vertex_height(ix, iz));
    }
  }
  // 40.1 m rounds up to whole cells.
  EXPECT_EQ(hills.grown_to_cover(40.1f).cells_per_side, 128 + 2 * 17);
  EXPECT_THROW((void)hills.grown_to_cover(std::nanf("")), physics::Error);
  EXPECT_THROW((void)hills.grown_to_cover(1.0e6f), physics::Error);
}

TEST(TerrainDesc, PresetsByName) {
  EXPECT_TRUE(terrain_desc_from_name("flat", 3).is_flat());
  EXPECT_GT(terrain_desc_from_name("hills", 3).noise.amplitude, 0.0f);
  EXPECT_EQ(terrain_desc_from_name("hills", 3).seed, 3u);
  EXPECT_FALSE(terrain_desc_from_name("steps", 3).staircases.empty());
  const TerrainDesc mixed = terrain_desc_from_name("mixed", 3);
  EXPECT_GT(mixed.noise.amplitude, 0.0f);
  EXPECT_FALSE(mixed.staircases.empty());
  EXPECT_FALSE(mixed.ramps.empty());
  for (const char* name : {"flat", "hills", "steps", "mixed"}) {
    EXPECT_NO_THROW(terrain_desc_from_name(name, 0).validate()) << name;
  }
  try {
    terrain_desc_from_name("moon", 0);
    ADD_FAILURE() << "expected physics::Error";
  } catch (const physics::Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("moon"));
  }
  EXPECT_THROW(terrain_desc_from_name("", 0), physics::Error);
  EXPECT_THROW(terrain_desc_from_name("Flat", 0), physics::Error);
}

// Each invalid field, the text its message must contain.
struct InvalidCase {
  const char* message_part;
  std::function<void(TerrainDesc&)> break_it;
};

TEST(TerrainDesc, EveryInvalidFieldIsRejectedWithAClearMessage) {
  const std::vector<InvalidCase> cases = {
      {"size", [](TerrainDesc& d) { d.size = 0.0f; }},
      {"size", [](TerrainDesc& d) { d.size = -5.0f; }},
      {"size", [](TerrainDesc& d) { d.size = kNaN; }},
      {"size", [](TerrainDesc& d) { d.size = std::numeric_limits<float>::infinity(); }},
      {"size", [](TerrainDesc& d) { d.size = 1e9f; }},
      {"cells_per_side", [](TerrainDesc& d) { d.cells_per_side = 0; }},
      {"cells_per_side", [](TerrainDesc& d) { d.cells_per_side = -3; }},
      {"cells_per_side", [](TerrainDesc& d) { d.cells_per_side = 1000000; }},
      {"noise.amplitude", [](TerrainDesc& d) { d.noise.amplitude = kNaN; }},
      {"noise.amplitude", [](TerrainDesc& d) { d.noise.amplitude = -1.0f; }},
      {"noise.wavelength", [](TerrainDesc& d) { d.noise.wavelength = 0.0f; }},
      {"noise.wavelength", [](TerrainDesc& d) { d.noise.wavelength = kNaN; }},
      {"noise.octaves", [](TerrainDesc& d) { d.noise.octaves = 0; }},
      {"noise.octaves", [](TerrainDesc& d) { d.noise.octaves = 9; }},
      {"staircases[0].position", [](TerrainDesc& d) { d.staircases[0].position.x = kNaN; }},
      {"staircases[0].direction",
       [](TerrainDesc& d) {
         d.staircases[0].direction = {0.0f, 0.0f};
       }},
      {"staircases[0].direction", [](TerrainDesc& d) { d.staircases[0].direction.y = kNaN; }},
      {"staircases[0].step_height", [](TerrainDesc& d) { d.staircases[0].step_height = kNaN; }},
      {"staircases[0].step_depth", [](TerrainDesc& d) { d.staircases[0].step_depth = 0.0f; }},
      {"staircases[0].count", [](TerrainDesc& d) { d.staircases[0].count = 0; }},
      {"staircases[0].count", [](TerrainDesc& d) { d.staircases[0].count = 20000; }},
      {"ramps[0].position", [](TerrainDesc& d) { d.ramps[0].position.y = kNaN; }},
      {"ramps[0].direction",
       [](TerrainDesc& d) {
         d.ramps[0].direction = {0.0f, 0.0f};
       }},
      {"ramps[0].length", [](TerrainDesc& d) { d.ramps[0].length = 0.0f; }},
      {"ramps[0].width", [](TerrainDesc& d) { d.ramps[0].width = -1.0f; }},
      {"ramps[0].rise", [](TerrainDesc& d) { d.ramps[0].rise = kNaN; }},
  };
  for (const InvalidCase& c : cases) {
    TerrainDesc desc = TerrainDesc::mixed(0);
    c.break_it(desc);
    try {
      desc.validate();
      ADD_FAILURE() << "not rejected: " << c.message_part;
    } catch (const physics::Error& e) {
      EXPECT_THAT(e.what(), HasSubstr(c.message_part));
    }
    EXPECT_THROW(Heightfield{desc}, physics::Error) << c.message_part;
  }
}

}  // namespace
}  // namespace skitter::physics
