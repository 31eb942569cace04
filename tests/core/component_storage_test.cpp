#include "skitter/core/component_storage.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace skitter::core {
namespace {

struct Position {
  float x = 0;
};

TEST(ComponentStorage, EmplaceGetRemove) {
  ComponentStorage<Position> storage;
  const Entity a{0, 0}, b{5, 0};
  storage.emplace(a, 1.0f);
  storage.emplace(b, 2.0f);
  ASSERT_EQ(storage.size(), 2u);
  EXPECT_EQ(storage.try_get(a)->x, 1.0f);
  EXPECT_EQ(storage.try_get(b)->x, 2.0f);
  EXPECT_EQ(storage.try_get(Entity{3, 0}), nullptr);
  storage.remove(a);
  EXPECT_FALSE(storage.contains(a));
  EXPECT_TRUE(storage.contains(b));
  EXPECT_EQ(storage.try_get(b)->x, 2.0f);
}

TEST(ComponentStorage, StaleGenerationIsNotFound) {
  ComponentStorage<Position> storage;
  storage.emplace(Entity{2, 1}, 7.0f);
  EXPECT_TRUE(storage.contains(Entity{2, 1}));
  EXPECT_FALSE(storage.contains(Entity{2, 0}));
  EXPECT_FALSE(storage.contains(Entity{2, 2}));
}

TEST(ComponentStorage, RemoveSwapsLastIntoHoleKeepingOthersReachable) {
  // dense before: [e0 e1 e2 e3]; remove e1 -> [e0 e3 e2]
  ComponentStorage<Position> storage;
  for (std::uint32_t i = 0; i < 4; ++i) storage.emplace(Entity{i, 0}, float(i));
  storage.remove(Entity{1, 0});
  const std::vector<Entity> expected{{0, 0}, {3, 0}, {2, 0}};
  ASSERT_EQ(storage.size(), 3u);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(storage.entities()[i], expected[i]);
    EXPECT_EQ(storage.components()[i].x, float(expected[i].index));
  }
  for (const Entity e : expected) EXPECT_EQ(storage.try_get(e)->x, float(e.index));
}

TEST(ComponentStorage, EmplaceTwiceReplacesValue) {
  ComponentStorage<Position> storage;
  storage.emplace(Entity{1, 0}, 1.0f);
  storage.emplace(Entity{1, 0}, 9.0f);
  EXPECT_EQ(storage.size(), 1u);
  EXPECT_EQ(storage.try_get(Entity{1, 0})->x, 9.0f);
}

TEST(ComponentStorage, RemoveMissingIsNoOp) {
  ComponentStorage<Position> storage;
  storage.remove(Entity{100, 0});
  storage.emplace(Entity{1, 0}, 1.0f);
  storage.remove(Entity{1, 5});
  EXPECT_EQ(storage.size(), 1u);
}

}  // namespace
}  // namespace skitter::core
