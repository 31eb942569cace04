#include "skitter/core/registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace skitter::core {
namespace {

struct Health {
  int value = 0;
};
struct Tag {};

TEST(Registry, CreateGivesDistinctLiveEntities) {
  Registry registry;
  const Entity a = registry.create();
  const Entity b = registry.create();
  EXPECT_NE(a, b);
  EXPECT_TRUE(registry.alive(a));
  EXPECT_TRUE(registry.alive(b));
  EXPECT_EQ(registry.alive_count(), 2u);
}

TEST(Registry, StaleHandleIsDetectedAfterIndexReuse) {
  Registry registry;
  const Entity old = registry.create();
  registry.emplace<Health>(old, 10);
  registry.destroy(old);
  const Entity reused = registry.create();
  ASSERT_EQ(reused.index, old.index);            // the index is recycled...
  EXPECT_NE(reused.generation, old.generation);  // ...under a new generation
  EXPECT_FALSE(registry.alive(old));
  EXPECT_TRUE(registry.alive(reused));
  EXPECT_FALSE(registry.has<Health>(reused));  // components did not leak to the new owner
  EXPECT_FALSE(registry.has<Health>(old));
  EXPECT_EQ(registry.try_get<Health>(old), nullptr);
  EXPECT_THROW(registry.emplace<Health>(old, 1), std::logic_error);
  registry.destroy(old);  // destroying a stale handle is a no-op
  EXPECT_TRUE(registry.alive(reused));
}

TEST(Registry, NullEntityIsNeverAlive) {
  Registry registry;
  registry.create();
  EXPECT_FALSE(registry.alive(kNullEntity));
  EXPECT_THROW(registry.emplace<Health>(kNullEntity, 1), std::logic_error);
}

TEST(Registry, GetThrowsWhenMissing) {
  Registry registry;
  const Entity e = registry.create();
  EXPECT_THROW(registry.get<Health>(e), std::out_of_range);
  registry.emplace<Health>(e, 4);
  EXPECT_EQ(registry.get<Health>(e).value, 4);
  registry.remove<Health>(e);
  EXPECT_FALSE(registry.has<Health>(e));
}

TEST(Registry, DestroyRemovesEveryComponent) {
  Registry registry;
  const Entity e = registry.create();
  registry.emplace<Health>(e, 1);
  registry.emplace<Tag>(e);
  registry.destroy(e);
  EXPECT_EQ(registry.storage<Health>().size(), 0u);
  EXPECT_EQ(registry.storage<Tag>().size(), 0u);
  EXPECT_EQ(registry.alive_count(), 0u);
}

TEST(Registry, StructuralChangeDuringIterationThrowsAndDeferredFormApplies) {
  Registry registry;
  const Entity a = registry.create();
  const Entity b = registry.create();
  registry.emplace<Health>(a, 1);
  registry.emplace<Health>(b, 2);
  registry.view<Health>().each([&](Entity e, Health&) {
    EXPECT_THROW(registry.emplace<Tag>(e), std::logic_error);
    EXPECT_THROW(registry.remove<Health>(e), std::logic_error);
    EXPECT_THROW(registry.destroy(e), std::logic_error);
    registry.defer_emplace(e, Tag{});
    if (e == a) registry.defer_destroy(a);
  });
  EXPECT_EQ(registry.deferred_count(), 0u);  // applied when the loop ended
  EXPECT_FALSE(registry.alive(a));
  EXPECT_TRUE(registry.has<Tag>(b));
  EXPECT_TRUE(registry.has<Health>(b));
}

TEST(Registry, DeferredChangesApplyInRecordedOrder) {
  Registry registry;
  const Entity e = registry.create();
  registry.emplace<Health>(e, 0);
  registry.view<Health>().each([&](Entity entity, Health&) {
    registry.defer_emplace(entity, Health{1});
    registry.defer_remove<Health>(entity);
    registry.defer_emplace(entity, Health{3});
  });
  ASSERT_TRUE(registry.has<Health>(e));
  EXPECT_EQ(registry.get<Health>(e).value, 3);
}

TEST(Registry, DeferredEmplaceOnEntityDestroyedMeanwhileIsDropped) {
  Registry registry;
  const Entity e = registry.create();
  registry.emplace<Health>(e, 0);
  registry.view<Health>().each([&](Entity entity, Health&) {
    registry.defer_destroy(entity);
    registry.defer_emplace(entity, Tag{});
  });
  EXPECT_FALSE(registry.alive(e));
  EXPECT_EQ(registry.storage<Tag>().size(), 0u);
}

TEST(Registry, DeferOutsideIterationAppliesImmediately) {
  Registry registry;
  const Entity e = registry.create();
  registry.defer_emplace(e, Health{5});
  EXPECT_EQ(registry.get<Health>(e).value, 5);
}

TEST(Registry, CreateDuringIterationIsAllowed) {
  Registry registry;
  registry.emplace<Health>(registry.create(), 1);
  Entity created;
  registry.view<Health>().each([&](Health&) { created = registry.create(); });
  EXPECT_TRUE(registry.alive(created));
  EXPECT_EQ(registry.alive_count(), 2u);
}

}  // namespace
}  // namespace skitter::core

namespace skitter::core {
namespace {

TEST(Registry, ConstAccessFindsTheSameComponent) {
  Registry registry;
  const Entity e = registry.create();
  registry.emplace<Health>(e, 7);
  const Registry& view = registry;
  EXPECT_EQ(view.get<Health>(e).value, 7);
  EXPECT_EQ(view.try_get<Tag>(e), nullptr);
  EXPECT_THROW(view.get<Tag>(e), std::out_of_range);
}

}  // namespace
}  // namespace skitter::core
