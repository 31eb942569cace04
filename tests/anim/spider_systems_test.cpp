#include "skitter/anim/spider_systems.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "skitter/physics/terrain.hpp"

namespace skitter::anim {
namespace {

TEST(SpiderSystems, AreAddedInTheirFixedOrder) {
  core::SystemSchedule schedule;
  add_spider_systems(schedule);
  ASSERT_EQ(schedule.systems().size(), 4u);
  EXPECT_EQ(schedule.systems()[0].name, "spider.control");
  EXPECT_EQ(schedule.systems()[1].name, "spider.body");
  EXPECT_EQ(schedule.systems()[2].name, "spider.legs");
  EXPECT_EQ(schedule.systems()[3].name, "spider.ik");
}

// Running the phases system by system over many spiders must give each spider exactly the state
// it gets when stepped on its own: the phases of one spider never read another's state.
TEST(SpiderSystems, ScheduleOverManySpidersEqualsSteppingEachAlone) {
  const physics::MeshCollider ground(
      physics::Heightfield(physics::TerrainDesc::hills(3)).to_mesh());
  const SpiderConfig config = default_spider_config(6);
  core::Registry registry;
  core::SystemSchedule schedule;
  add_spider_systems(schedule);
  std::vector<core::Entity> entities;
  std::vector<Spider> alone;
  for (int i = 0; i < 5; ++i) {
    const glm::vec3 start(static_cast<float>(i) * 2.0f - 4.0f, 0.0f, 1.0f);
    const SpiderInput input{1.0f, 0.2f * static_cast<float>(i - 2), 0.1f * static_cast<float>(i),
                            i % 2 == 0};
    entities.push_back(spawn_spider(registry, config, ground, start, 0.1f * static_cast<float>(i)));
    registry.get<Spider>(entities.back()).set_input(input);
    alone.emplace_back(config, ground, start, 0.1f * static_cast<float>(i));
    alone.back().set_input(input);
  }
  for (int step = 0; step < 200; ++step) {
    schedule.run(registry, 0.02);
    for (Spider& s : alone) s.step(0.02f);
  }
  for (std::size_t i = 0; i < alone.size(); ++i) {
    core::StateHash a, b;
    registry.get<Spider>(entities[i]).hash_state(a);
    alone[i].hash_state(b);
    EXPECT_EQ(a.hex(), b.hex()) << "spider " << i;
  }
}

}  // namespace
}  // namespace skitter::anim
