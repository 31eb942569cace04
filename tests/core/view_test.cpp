#include "skitter/core/view.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "skitter/core/registry.hpp"

namespace skitter::core {
namespace {

struct A {
  int v = 0;
};
struct B {
  int v = 0;
};

TEST(ViewMultipleStorages, VisitsOnlyEntitiesWithAllComponents) {
  Registry registry;
  std::vector<Entity> e;
  for (int i = 0; i < 6; ++i) e.push_back(registry.create());
  // A on 0..5, B on 1, 3, 5
  for (int i = 0; i < 6; ++i) registry.emplace<A>(e[i], i);
  for (int i = 1; i < 6; i += 2) registry.emplace<B>(e[i], 10 * i);
  std::vector<Entity> seen;
  registry.view<A, B>().each([&](Entity entity, A& a, B& b) {
    EXPECT_EQ(b.v, 10 * a.v);
    seen.push_back(entity);
  });
  EXPECT_EQ(seen, (std::vector<Entity>{e[1], e[3], e[5]}));
  EXPECT_EQ((registry.view<A, B>().count()), 3u);
}

TEST(ViewSingleStorage, WritesThroughReferences) {
  Registry registry;
  const Entity x = registry.create();
  registry.emplace<A>(x, 1);
  registry.view<A>().each([](A& a) { a.v += 41; });
  EXPECT_EQ(registry.get<A>(x).v, 42);
}

TEST(ViewIterationOrder, DependsOnlyOnOperationSequence) {
  // Two registries fed the same operations iterate identically.
  auto build = [](Registry& r) {
    std::vector<Entity> e;
    for (int i = 0; i < 8; ++i) {
      e.push_back(r.create());
      r.emplace<A>(e.back(), i);
    }
    r.destroy(e[2]);
    r.remove<A>(e[5]);
    r.emplace<A>(r.create(), 100);
  };
  Registry r1, r2;
  build(r1);
  build(r2);
  std::vector<int> o1, o2;
  r1.view<A>().each([&](A& a) { o1.push_back(a.v); });
  r2.view<A>().each([&](A& a) { o2.push_back(a.v); });
  EXPECT_EQ(o1, o2);
  // Hand-worked: [0..7]; destroy e2 -> [0 1 7 3 4 5 6]; remove e5 -> [0 1 7 3 4 6];
  // new entity (reuses index 2) appended.
  EXPECT_EQ(o1, (std::vector<int>{0, 1, 7, 3, 4, 6, 100}));
}

TEST(ViewNested, InnerLoopEndDoesNotFlushWhileOuterRuns) {
  Registry registry;
  const Entity x = registry.create();
  registry.emplace<A>(x, 1);
  registry.view<A>().each([&](Entity entity, A&) {
    registry.view<A>().each([&](A&) {});
    registry.defer_emplace(entity, B{2});
    EXPECT_FALSE(registry.has<B>(entity));
    registry.view<A>().each([&](A&) {});
    EXPECT_FALSE(registry.has<B>(entity));  // still deferred: outer loop runs
  });
  EXPECT_TRUE(registry.has<B>(x));
}

}  // namespace
}  // namespace skitter::core
