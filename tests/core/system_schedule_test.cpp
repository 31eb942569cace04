#include "skitter/core/system_schedule.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace skitter::core {
namespace {

struct Marker {};

TEST(SystemSchedule, RunsSystemsInDeclaredOrderWithStep) {
  SystemSchedule schedule;
  std::vector<std::string> log;
  schedule.add("input",
               [&](Registry&, double dt) { log.push_back("input " + std::to_string(dt)); });
  schedule.add("physics", [&](Registry&, double) { log.push_back("physics"); });
  schedule.add("render", [&](Registry&, double) { log.push_back("render"); });
  Registry registry;
  schedule.run(registry, 0.5);
  schedule.run(registry, 0.5);
  EXPECT_EQ(log, (std::vector<std::string>{"input 0.500000", "physics", "render", "input 0.500000",
                                           "physics", "render"}));
  ASSERT_EQ(schedule.systems().size(), 3u);
  EXPECT_EQ(schedule.systems()[1].name, "physics");
}

TEST(SystemSchedule, LaterSystemSeesEarlierSystemsDeferredChanges) {
  SystemSchedule schedule;
  Registry registry;
  const Entity e = registry.create();
  registry.emplace<int>(e, 1);
  bool seen = false;
  schedule.add("spawn", [](Registry& r, double) {
    r.view<int>().each([&](Entity entity, int&) { r.defer_emplace(entity, Marker{}); });
  });
  schedule.add("check", [&](Registry& r, double) { seen = r.has<Marker>(e); });
  schedule.run(registry, 0.02);
  EXPECT_TRUE(seen);
}

TEST(SystemSchedule, RejectsEmptyAndDuplicateSystems) {
  SystemSchedule schedule;
  EXPECT_THROW(schedule.add("empty", {}), core::Error);
  schedule.add("a", [](Registry&, double) {});
  EXPECT_THROW(schedule.add("a", [](Registry&, double) {}), core::Error);
}

}  // namespace
}  // namespace skitter::core
