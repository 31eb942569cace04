// MeshCollider owns a mesh and its BVH and forwards queries.

#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

#include "skitter/physics/mesh_collider.hpp"

namespace skitter::physics {
namespace {

TriangleMesh ground_quad(float height) {
  // 2 x 2 m quad at y = height, front faces up.
  TriangleMesh mesh;
  mesh.positions = {
      {-1.0f, height, -1.0f}, {1.0f, height, -1.0f}, {-1.0f, height, 1.0f}, {1.0f, height, 1.0f}};
  mesh.indices = {0, 2, 3, 0, 3, 1};
  return mesh;
}

TEST(MeshCollider, OwnsTheMeshAndAnswersQueries) {
  const MeshCollider collider(ground_quad(0.25f));
  EXPECT_EQ(collider.mesh().triangle_count(), 2u);
  EXPECT_EQ(collider.bvh().triangle_count(), 2u);
  const Ray down{{0.3f, 2.0f, -0.4f}, {0.0f, -1.0f, 0.0f}};
  const auto hit = collider.closest_hit(down);
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->distance, 1.75f);
  EXPECT_TRUE(collider.any_hit(down));
  EXPECT_FALSE(collider.any_hit({{3.0f, 2.0f, 0.0f}, {0.0f, -1.0f, 0.0f}}));
  EXPECT_FALSE(collider.closest_hit({{0.3f, -2.0f, -0.4f}, {0.0f, 1.0f, 0.0f}}, {false}));
}

TEST(MeshCollider, StillWorksAfterAMove) {
  MeshCollider first(ground_quad(0.0f));
  const MeshCollider moved(std::move(first));
  const auto hit = moved.closest_hit({{0.0f, 1.0f, 0.5f}, {0.0f, -1.0f, 0.0f}});
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->distance, 1.0f);
}

TEST(MeshCollider, RejectsAnInvalidMesh) {
  TriangleMesh mesh = ground_quad(0.0f);
  mesh.indices.back() = 99;
  EXPECT_THROW(MeshCollider{mesh}, physics::Error);
}

}  // namespace
}  // namespace skitter::physics
