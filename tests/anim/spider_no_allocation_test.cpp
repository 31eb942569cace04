// spider.hpp promises that steps allocate nothing once warmed up. This executable replaces the
// global operator new to count allocations, so it is its own test binary.

#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include "skitter/anim/locomotion_systems.hpp"
#include "skitter/physics/terrain.hpp"

namespace skitter::anim {
namespace {

TEST(SpiderNoAllocation, FixedStepsThroughTheScheduleOnTwoThreadsAllocateNothing) {
  const physics::MeshCollider ground(
      physics::Heightfield(physics::TerrainDesc::mixed(5)).to_mesh());
  core::Registry registry;
  core::WorkerPool pool(2);
  LocomotionContext context{&ground, &pool, {}};
  core::SystemSchedule schedule;
  add_locomotion_systems(schedule, context);
  for (int i = 0; i < 8; ++i) {
    // Every other creature climbs (surface_locomotion.hpp), which casts its own probes.
    SpiderConfig config = default_spider_config(4 + 2 * (i % 3));
    config.climbing = i % 2 == 1;
    const core::Entity e = spawn_creature(registry, make_creature(config), ground,
                                          glm::vec3(i - 4.0f, 0, 0), 0.3f * i);
    registry.get<CreatureControl>(e).input =
        SpiderInput{1.0f, 0.0f, 0.2f * static_cast<float>(i % 3), i % 2 == 0};
  }
  for (int i = 0; i < 100; ++i) schedule.run(registry, 1.0 / 60.0);  // warm up
  const long before = skitter::testing::allocation_count();
  for (int i = 0; i < 1000; ++i) {
    // Varying the step size too: the dynamics recompute their coefficients without allocating.
    schedule.run(registry, i % 2 ? 1.0 / 60.0 : 1.0 / 144.0);
  }
  EXPECT_EQ(skitter::testing::allocation_count() - before, 0);
}

TEST(SpiderNoAllocation, CounterSeesAllocations) {
  // Guards the test above against a counter that never counts.
  const long before = skitter::testing::allocation_count();
  // Through a volatile pointer, so the compiler cannot elide the new/delete pair.
  int* volatile p = new int(3);
  delete p;
  EXPECT_EQ(skitter::testing::allocation_count() - before, 1);
}

}  // namespace
}  // namespace skitter::anim
