// The generated spider mesh and .glb: skin weights, normals, geometry that matches the rig, and a
// round trip of the written file through tinygltf's loader.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "process_runner.hpp"
#include "skitter/anim/leg_chain.hpp"
#include "skitter/anim/spider_rig.hpp"
#include "spider_gltf.hpp"
#include "spider_mesh.hpp"
#include "spider_texture.hpp"

namespace skitter::spider_asset {
namespace {

struct Built {
  anim::SpiderConfig config;
  anim::SpiderRig rig;
  SpiderMesh mesh;
};

Built Build(int legs) {
  const anim::SpiderConfig config = anim::default_spider_config(legs);
  const anim::SpiderRig rig(config);
  return {config, rig, build_spider_mesh(config, rig)};
}

class SpiderMeshTest : public ::testing::TestWithParam<int> {};

TEST_P(SpiderMeshTest, WeightsAreNormalisedAndUseAtMostFourValidJoints) {
  const Built b = Build(GetParam());
  ASSERT_GT(b.mesh.vertices.size(), 1000u);
  for (const SkinnedVertex& v : b.mesh.vertices) {
    float sum = 0.0f;
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(v.weights[k], 0.0f);
      EXPECT_LT(v.joints[k], b.rig.joint_count);
      sum += v.weights[k];
    }
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
    // Two influences with weight share the same joint only in the unused (zero-weight) slots.
    if (v.weights[1] > 0.0f) {
      EXPECT_NE(v.joints[0], v.joints[1]);
    }
  }
}

TEST_P(SpiderMeshTest, EveryJointButTheFootIsUsedAndLegVerticesBlendNeighbours) {
  const Built b = Build(GetParam());
  std::set<int> used;
  for (const SkinnedVertex& v : b.mesh.vertices) {
    for (int k = 0; k < 4; ++k) {
      if (v.weights[k] > 0.0f) used.insert(v.joints[k]);
    }
    // A blended vertex sits between a joint and its parent.
    if (v.weights[1] > 0.0f) {
      EXPECT_EQ(b.rig.parents[v.joints[1]], v.joints[0]);
    }
  }
  EXPECT_EQ(static_cast<int>(used.size()), b.rig.joint_count);
}

// Smooth normals agree with the geometric normals of the triangles around each vertex, and
// triangles wind counter-clockwise seen from outside (their normals point away from the part's
// centre line, which the vertex normals do by construction).
TEST_P(SpiderMeshTest, NormalsAreUnitAndAgreeWithTheTriangles) {
  const Built b = Build(GetParam());
  std::vector<glm::vec3> face_sum(b.mesh.vertices.size(), glm::vec3(0.0f));
  const auto& vs = b.mesh.vertices;
  for (std::size_t t = 0; t < b.mesh.indices.size(); t += 3) {
    const std::uint32_t i = b.mesh.indices[t], j = b.mesh.indices[t + 1], k = b.mesh.indices[t + 2];
    const glm::vec3 n =
        glm::cross(vs[j].position - vs[i].position, vs[k].position - vs[i].position);
    ASSERT_GT(glm::length(n), 0.0f) << "degenerate triangle " << t / 3;
    face_sum[i] += n;
    face_sum[j] += n;
    face_sum[k] += n;
  }
  int disagreeing = 0;
  for (std::size_t v = 0; v < vs.size(); ++v) {
    EXPECT_NEAR(glm::length(vs[v].normal), 1.0f, 1e-5f);
    if (glm::length(face_sum[v]) == 0.0f) continue;  // seam copy at a pole
    if (glm::dot(glm::normalize(face_sum[v]), vs[v].normal) >= 0.7f) continue;
    // Only the inner side of the knee's tight bend folds (hidden inside the knee bulge): those
    // vertices blend femur and tibia.
    ++disagreeing;
    const int femur = vs[v].joints[0];
    EXPECT_EQ((femur - anim::kRigFirstLegJoint) % anim::kRigJointsPerLeg, 1) << "vertex " << v;
    EXPECT_EQ(vs[v].joints[1], femur + 1) << "vertex " << v;
  }
  EXPECT_LE(disagreeing, 20 * GetParam()) << disagreeing << " of " << vs.size();
}

TEST_P(SpiderMeshTest, UvsStayInsideTheAtlas) {
  const Built b = Build(GetParam());
  for (const SkinnedVertex& v : b.mesh.vertices) {
    EXPECT_GE(v.uv.x, 0.0f);
    EXPECT_LE(v.uv.x, 1.0f);
    EXPECT_GE(v.uv.y, 0.0f);
    EXPECT_LE(v.uv.y, 1.0f);
  }
}

// The body is an ellipsoid body_radius (0.22 m) wide each side, the head sits in front of it, and
// each leg's tube ends exactly on the rig's foot joint, the point the IK puts on the ground.
TEST_P(SpiderMeshTest, GeometryMatchesTheRig) {
  const Built b = Build(GetParam());
  float body_half_width = 0.0f;
  float head_min_z = 1e9f;
  for (const SkinnedVertex& v : b.mesh.vertices) {
    if (v.joints[0] == anim::kRigBodyJoint && v.weights[0] == 1.0f) {
      body_half_width = std::max(body_half_width, std::abs(v.position.x));
    }
    if (v.joints[0] == anim::kRigHeadJoint) head_min_z = std::min(head_min_z, v.position.z);
  }
  EXPECT_NEAR(body_half_width, 0.22f, 1e-3f);
  EXPECT_GT(head_min_z, 0.1f);
  for (int leg = 0; leg < b.config.leg_count; ++leg) {
    const int foot = anim::rig_leg_joint(leg, anim::LegJoint::foot);
    const glm::vec3 foot_point = b.rig.bind_positions[foot];
    EXPECT_NEAR(foot_point.y, -b.config.rest_height, 1e-4f);  // home points are on the ground
    bool tip_found = false;
    float lowest = 1e9f;
    for (const SkinnedVertex& v : b.mesh.vertices) {
      if (v.joints[0] < anim::rig_leg_joint(leg, anim::LegJoint::coxa) || v.joints[0] > foot) {
        continue;
      }
      lowest = std::min(lowest, v.position.y);
      if (glm::length(v.position - foot_point) < 1e-6f) tip_found = true;
    }
    EXPECT_TRUE(tip_found) << "leg " << leg;
    // Nothing of the leg pokes more than a centimetre into the ground.
    EXPECT_GT(lowest, foot_point.y - 0.01f) << "leg " << leg;
  }
}

// A bent knee through compute_joint_globals and linear blend skinning: vertices weighted wholly
// to the tibia keep their distance to the knee, vertices of the other legs do not move.
TEST_P(SpiderMeshTest, SkinningABentKneeMovesOnlyThatLeg) {
  const Built b = Build(GetParam());
  anim::SpiderPose pose = anim::rest_pose(b.config);
  anim::LegChainJob job;
  job.layout = &b.config.legs[0];
  job.foot_target = b.config.legs[0].home_local + glm::vec3(0.0f, 0.15f, 0.1f);
  ASSERT_TRUE(job.Run());
  pose.legs[0] = job.output;
  std::array<glm::mat4, anim::kMaxRigJoints> globals{};
  std::array<glm::mat4, anim::kMaxRigJoints> skin{};
  ASSERT_TRUE(anim::compute_joint_globals(b.rig, pose, globals));
  ASSERT_TRUE(anim::compute_skin_matrices(b.rig, globals, skin));
  const int tibia = anim::rig_leg_joint(0, anim::LegJoint::tibia);
  const glm::vec3 bind_knee = b.rig.bind_positions[tibia];
  int moved_tibia = 0;
  for (const SkinnedVertex& v : b.mesh.vertices) {
    glm::mat4 m(0.0f);
    for (int k = 0; k < 4; ++k) m += v.weights[k] * skin[v.joints[k]];
    const glm::vec3 p(m * glm::vec4(v.position, 1.0f));
    if (v.joints[0] >= anim::rig_leg_joint(1, anim::LegJoint::coxa) || v.joints[0] < 2) {
      EXPECT_NEAR(glm::length(p - v.position), 0.0f, 1e-6f);
    } else if (v.joints[0] == tibia && v.weights[0] == 1.0f) {
      EXPECT_NEAR(glm::length(p - pose.legs[0].joints[2]), glm::length(v.position - bind_knee),
                  1e-5f);
      if (glm::length(p - v.position) > 0.05f) ++moved_tibia;
    }
  }
  EXPECT_GT(moved_tibia, 50);
}

INSTANTIATE_TEST_SUITE_P(LegCounts, SpiderMeshTest, ::testing::Values(4, 6, 8));

TEST(SpiderTexture, PaintsDarkBodyLightLegsAndGlowingEyes) {
  const RgbImage base = paint_base_colour();
  const RgbImage glow = paint_emissive();
  ASSERT_EQ(base.rgb.size(), 256u * 256u * 3u);
  const auto mean = [](const RgbImage& img, int x0, int y0, int x1, int y1) {
    double sum = 0.0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        for (int k = 0; k < 3; ++k) sum += img.rgb[static_cast<std::size_t>((y * 256 + x) * 3 + k)];
      }
    }
    return sum / ((x1 - x0) * (y1 - y0) * 3);
  };
  EXPECT_LT(mean(base, 0, 0, 128, 128), 110.0);    // body: dark metal
  EXPECT_GT(mean(base, 128, 0, 256, 128), 140.0);  // legs: lighter metal
  EXPECT_EQ(mean(glow, 0, 0, 256, 128), 0.0);      // nothing glows but the eyes
  EXPECT_GT(mean(glow, 0, 128, 128, 256), 1.0);    // the eyes, on the head
  const std::vector<std::uint8_t> png = encode_png(base);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(std::memcmp(png.data(), "\x89PNG\r\n\x1a\n", 8), 0);
}

// Written, then read back with tinygltf's loader: the skeleton, the inverse bind matrices and the
// attributes are what the rig and mesh hold.
TEST(SpiderGlb, RoundTripsThroughTinyGltf) {
  for (int legs : {4, 6, 8}) {
    const Built b = Build(legs);
    const std::vector<std::uint8_t> bytes = write_spider_glb(b.rig, b.mesh);
    ASSERT_GT(bytes.size(), 12u);
    EXPECT_EQ(std::memcmp(bytes.data(), "glTF", 4), 0);
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 8, 4);
    EXPECT_EQ(length, bytes.size());
    EXPECT_LT(bytes.size(), 500u * 1024u);

    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                            static_cast<unsigned>(bytes.size())))
        << err;
    EXPECT_TRUE(warn.empty()) << warn;
    ASSERT_EQ(model.skins.size(), 1u);
    const tinygltf::Skin& skin = model.skins[0];
    ASSERT_EQ(static_cast<int>(skin.joints.size()), 2 + 4 * legs);
    for (int j = 0; j < b.rig.joint_count; ++j) {
      EXPECT_EQ(model.nodes[skin.joints[j]].name, b.rig.joint_name(j));
    }
    // The joint nodes' translations compose to the bind positions.
    const tinygltf::Node& foot =
        model.nodes[skin.joints[anim::rig_leg_joint(legs - 1, anim::LegJoint::foot)]];
    ASSERT_EQ(foot.translation.size(), 3u);
    glm::vec3 sum(0.0f);
    for (int j = anim::rig_leg_joint(legs - 1, anim::LegJoint::coxa);
         j <= anim::rig_leg_joint(legs - 1, anim::LegJoint::foot); ++j) {
      const auto& t = model.nodes[skin.joints[j]].translation;
      sum +=
          glm::vec3(static_cast<float>(t[0]), static_cast<float>(t[1]), static_cast<float>(t[2]));
    }
    EXPECT_NEAR(
        glm::length(sum -
                    b.rig.bind_positions[anim::rig_leg_joint(legs - 1, anim::LegJoint::foot)]),
        0.0f, 1e-5f);
    // Inverse bind matrices.
    const tinygltf::Accessor& ibm = model.accessors[skin.inverseBindMatrices];
    const tinygltf::BufferView& view = model.bufferViews[ibm.bufferView];
    const float* m = reinterpret_cast<const float*>(model.buffers[0].data.data() + view.byteOffset +
                                                    ibm.byteOffset);
    for (int j = 0; j < b.rig.joint_count; ++j) {
      const float* expected = glm::value_ptr(b.rig.inverse_binds[j]);
      for (int k = 0; k < 16; ++k) EXPECT_EQ(m[16 * j + k], expected[k]);
    }
    const tinygltf::Primitive& prim = model.meshes.at(0).primitives.at(0);
    for (const char* attribute : {"POSITION", "NORMAL", "TEXCOORD_0", "JOINTS_0", "WEIGHTS_0"}) {
      ASSERT_TRUE(prim.attributes.count(attribute)) << attribute;
      EXPECT_EQ(model.accessors[prim.attributes.at(attribute)].count, b.mesh.vertices.size());
    }
    EXPECT_EQ(model.accessors[prim.indices].count, b.mesh.indices.size());
    ASSERT_EQ(model.images.size(), 2u);
    EXPECT_EQ(model.images[0].width, 256);  // decoded by the loader
  }
}

TEST(SpiderGlb, IsTheSameBytesEveryTime) {
  EXPECT_EQ(generate_spider_glb(4), generate_spider_glb(4));
  EXPECT_NE(generate_spider_glb(4), generate_spider_glb(6));
}

TEST(SpiderGlb, UnsupportedLegCountThrows) {
  EXPECT_THROW(generate_spider_glb(5), anim::Error);
  EXPECT_THROW(generate_spider_glb(0), anim::Error);
  EXPECT_THROW(generate_spider_glb(10), anim::Error);
}

TEST(SpiderGlb, GeneratorCliRejectsBadArguments) {
  const std::string gen = std::string("'") + SKITTER_BIN_DIR + "/skitter-spider-gen'";
  EXPECT_EQ(WEXITSTATUS(std::system((gen + " --legs 5 --out /dev/null 2>/dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((gen + " --legs 4 2>/dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((gen + " --bogus 1 --out /dev/null 2>/dev/null").c_str())), 2);
  EXPECT_EQ(
      WEXITSTATUS(std::system((gen + " --out /nonexistent/dir/x.glb >/dev/null 2>&1").c_str())), 1);
}

TEST(SpiderGlb, GeneratorKeepsTheOldFileWhenTheWriteFails) {
  const std::filesystem::path dir = skitter::testing::temp_path("spider_gen_limit");
  std::filesystem::create_directories(dir);
  const std::filesystem::path out = dir / "spider.glb";
  std::ofstream(out) << "old";
  const std::string gen = std::string("'") + SKITTER_BIN_DIR + "/skitter-spider-gen'";
  const skitter::testing::ProcessResult r =
      skitter::testing::run_with_file_size_limit(2, gen + " --legs 4 --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + out.string() + ": File too large"), std::string::npos)
      << r.err;
  std::ifstream in(out);
  const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(kept, "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "no temporary file";
  const skitter::testing::ProcessResult full =
      skitter::testing::run_command(gen + " --legs 4 --out /dev/full");
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find("cannot write /dev/full: No space left on device"), std::string::npos)
      << full.err;
  std::filesystem::remove_all(dir);
}

TEST(SpiderGlb, GeneratorHelpExitsZeroAndOptionLikeValuesAreRefused) {
  const std::string gen = std::string("'") + SKITTER_BIN_DIR + "/skitter-spider-gen'";
  const skitter::testing::ProcessResult help = skitter::testing::run_command(gen + " --help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  EXPECT_EQ(help.out.rfind("usage: skitter-spider-gen", 0), 0u) << help.out;
  const skitter::testing::ProcessResult bad =
      skitter::testing::run_command(gen + " --out --legs 6");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--out needs a value"), std::string::npos) << bad.err;
}

// The committed asset is what generate_spider_glb writes (the byte-identity ctest checks all three
// through the CLI; this one reports a diff location when run alone).
TEST(SpiderGlb, CommittedFourLegAssetMatches) {
  std::ifstream file(std::string(SKITTER_ASSETS_DIR) + "/spider_4legs.glb", std::ios::binary);
  ASSERT_TRUE(file) << "assets/spider_4legs.glb is missing: run cmake/regenerate-assets.sh";
  const std::vector<std::uint8_t> committed((std::istreambuf_iterator<char>(file)),
                                            std::istreambuf_iterator<char>());
  EXPECT_TRUE(committed == generate_spider_glb(4))
      << "assets/spider_4legs.glb is stale: run cmake/regenerate-assets.sh and commit it";
}

}  // namespace
}  // namespace skitter::spider_asset
