#include "skitter/core/entity.hpp"

#include <gtest/gtest.h>

#include <unordered_set>

namespace skitter::core {
namespace {

TEST(Entity, DefaultIsNull) {
  EXPECT_TRUE(Entity{}.is_null());
  EXPECT_TRUE(kNullEntity.is_null());
  EXPECT_FALSE((Entity{0, 0}).is_null());
}

TEST(Entity, EqualityUsesIndexAndGeneration) {
  EXPECT_EQ((Entity{3, 1}), (Entity{3, 1}));
  EXPECT_NE((Entity{3, 1}), (Entity{3, 2}));
  EXPECT_NE((Entity{3, 1}), (Entity{4, 1}));
}

TEST(Entity, HashDistinguishesGenerations) {
  std::unordered_set<Entity> set{{1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(set.size(), 3u);
}

}  // namespace
}  // namespace skitter::core
