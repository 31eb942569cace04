#include "skitter/anim/locomotion_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "skitter/anim/spider.hpp"
#include "skitter/physics/terrain.hpp"

namespace skitter::anim {
namespace {

const physics::MeshCollider& hills() {
  static const physics::MeshCollider ground(
      physics::Heightfield(physics::TerrainDesc::hills(3)).to_mesh());
  return ground;
}

TEST(LocomotionSystems, AreAddedInTheirFixedOrder) {
  core::SystemSchedule schedule;
  LocomotionContext context;
  add_locomotion_systems(schedule, context);
  ASSERT_EQ(schedule.systems().size(), 4u);
  EXPECT_EQ(schedule.systems()[0].name, "locomotion.control");
  EXPECT_EQ(schedule.systems()[1].name, "locomotion.body");
  EXPECT_EQ(schedule.systems()[2].name, "locomotion.legs");
  EXPECT_EQ(schedule.systems()[3].name, "locomotion.ik");
}

TEST(LocomotionSystems, ContextWithoutGroundThrows) {
  core::Registry registry;
  spawn_creature(registry, make_creature(default_spider_config(4)), hills(), glm::vec3(0.0f));
  LocomotionContext context;
  EXPECT_THROW(legs_system(registry, context, 0.02f), std::logic_error);
}

TEST(LocomotionSystems, SpawnRejectsNullDefinitionAndNonFiniteStart) {
  core::Registry registry;
  EXPECT_THROW(spawn_creature(registry, nullptr, hills(), glm::vec3(0.0f)), anim::Error);
  EXPECT_THROW(spawn_creature(registry, make_creature(default_spider_config(4)), hills(),
                              glm::vec3(NAN, 0.0f, 0.0f)),
               anim::Error);
}

// The error contract (README, "Errors"): a failed IK run is reported, not dropped. A NaN foot
// target leaves that leg with its previous joints, marks it unsolved and counts it; the other legs
// are solved as before, and the next finite target is solved again.
TEST(LocomotionSystems, FailedIkRunIsReportedAndKeepsThePreviousJoints) {
#ifndef NDEBUG
  GTEST_SKIP() << "debug builds stop at the assertion on a failed IK run";
#endif
  Spider spider(default_spider_config(4), hills(), glm::vec3(0.0f));
  spider.solve_legs();
  const SpiderPose& pose = spider.pose();
  EXPECT_EQ(pose.ik_failures, 0u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(pose.solved[static_cast<std::size_t>(i)]) << i;

  CreatureLegs& legs = spider.registry().get<CreatureLegs>(spider.entity());
  const glm::vec3 foot = legs.legs[2].foot;
  const LegChainPose before = pose.legs[2];
  legs.legs[2].foot.x = NAN;
  spider.solve_legs();
  EXPECT_EQ(pose.ik_failures, 1u);
  EXPECT_FALSE(pose.solved[2]);
  EXPECT_TRUE(pose.solved[0] && pose.solved[1] && pose.solved[3]);
  EXPECT_EQ(pose.legs[2].joint_count, before.joint_count);
  for (std::size_t j = 0; j < before.joints.size(); ++j) {
    EXPECT_EQ(pose.legs[2].joints[j], before.joints[j]) << j;
  }
  spider.solve_legs();
  EXPECT_EQ(pose.ik_failures, 2u);

  legs.legs[2].foot = foot;
  spider.solve_legs();
  EXPECT_EQ(pose.ik_failures, 2u);
  EXPECT_TRUE(pose.solved[2]);
}

struct Crowd {
  core::Registry registry;
  std::vector<core::Entity> entities;
  std::vector<glm::vec3> starts;
  std::vector<float> yaws;
};

// A small mixed crowd: three kinds of creature, each steering its own way.
void spawn_mixed(Crowd& crowd, int count) {
  const CreatureHandle kinds[] = {make_creature(default_spider_config(4)),
                                  make_creature(default_spider_config(6)),
                                  make_creature(default_spider_config(8))};
  for (int i = 0; i < count; ++i) {
    const glm::vec3 start(static_cast<float>(i % 8) * 2.5f - 9.0f, 0.0f,
                          static_cast<float>(i / 8) * 2.5f - 9.0f);
    const core::Entity e =
        spawn_creature(crowd.registry, kinds[i % 3], hills(), start, 0.37f * static_cast<float>(i));
    crowd.registry.get<CreatureControl>(e).input =
        SpiderInput{1.0f, 0.2f * static_cast<float>(i % 5 - 2),
                    0.1f * static_cast<float>(i % 7 - 3), i % 2 == 0};
    crowd.entities.push_back(e);
    crowd.starts.push_back(start);
    crowd.yaws.push_back(0.37f * static_cast<float>(i));
  }
}

std::string crowd_hash(const Crowd& crowd) {
  core::StateHash hash;
  for (const core::Entity e : crowd.entities) hash_creature(crowd.registry, e, hash);
  return hash.hex();
}

std::string run_crowd(int threads, int steps) {
  Crowd crowd;
  spawn_mixed(crowd, 37);  // not a multiple of any thread count
  core::WorkerPool pool(threads);
  LocomotionContext context;
  context.ground = &hills();
  context.pool = &pool;
  core::SystemSchedule schedule;
  add_locomotion_systems(schedule, context);
  for (int i = 0; i < steps; ++i) schedule.run(crowd.registry, 0.02);
  for (const core::Entity e : crowd.entities) EXPECT_TRUE(creature_finite(crowd.registry, e));
  return crowd_hash(crowd);
}

// The threaded tests below also run under ThreadSanitizer in CI (their suite names hold
// "Threads").
TEST(CrowdThreads, SameStateHashFor1_2And8Threads) {
  const std::string one = run_crowd(1, 150);
  EXPECT_EQ(run_crowd(2, 150), one);
  EXPECT_EQ(run_crowd(8, 150), one);
}

TEST(CrowdThreads, ThreadedCrowdMovesEveryCreature) {
  Crowd crowd;
  spawn_mixed(crowd, 12);
  std::vector<glm::vec3> start;
  for (const core::Entity e : crowd.entities) {
    start.push_back(crowd.registry.get<SpiderBody>(e).position());
  }
  core::WorkerPool pool(2);
  LocomotionContext context{&hills(), &pool, {}};
  core::SystemSchedule schedule;
  add_locomotion_systems(schedule, context);
  for (int i = 0; i < 100; ++i) schedule.run(crowd.registry, 0.02);
  for (std::size_t k = 0; k < crowd.entities.size(); ++k) {
    const glm::vec3 now = crowd.registry.get<SpiderBody>(crowd.entities[k]).position();
    EXPECT_GT(glm::length(now - start[k]), 0.5f) << "creature " << k;
    std::uint32_t steps = 0;
    for (const LegFix& leg : crowd.registry.get<CreatureLegs>(crowd.entities[k]).legs) {
      steps += leg.step_count;
    }
    EXPECT_GT(steps, 4u) << "creature " << k;
  }
}

// Running the systems over a crowd must give each creature exactly the state it gets when stepped
// on its own: no creature reads another's state, and batching the casts changes no result.
TEST(LocomotionSystems, CrowdEqualsSteppingEachCreatureAlone) {
  Crowd crowd;
  spawn_mixed(crowd, 9);
  std::vector<std::unique_ptr<Spider>> alone;
  for (std::size_t k = 0; k < crowd.entities.size(); ++k) {
    const core::Entity e = crowd.entities[k];
    alone.push_back(std::make_unique<Spider>(crowd.registry.get<CreatureRef>(e).definition, hills(),
                                             crowd.starts[k], crowd.yaws[k]));
    alone.back()->set_input(crowd.registry.get<CreatureControl>(e).input);
  }
  LocomotionContext context{&hills(), nullptr, {}};
  core::SystemSchedule schedule;
  add_locomotion_systems(schedule, context);
  for (int step = 0; step < 200; ++step) {
    schedule.run(crowd.registry, 0.02);
    for (auto& s : alone) s->step(0.02f);
  }
  for (std::size_t i = 0; i < alone.size(); ++i) {
    core::StateHash a, b;
    hash_creature(crowd.registry, crowd.entities[i], a);
    alone[i]->hash_state(b);
    EXPECT_EQ(a.hex(), b.hex()) << "creature " << i;
  }
}

// A leg with tip_clearance c holds its tip c above its foothold along the body's up: standing
// on flat ground, straight above it; the feet themselves stay on the ground.
TEST(LocomotionSystems, TipClearanceHoldsTheTipAboveTheFoothold) {
  static const physics::MeshCollider flat(
      physics::Heightfield(physics::TerrainDesc::flat()).to_mesh());
  SpiderConfig config = default_spider_config(4);
  for (int i = 0; i < 4; ++i) config.legs[static_cast<std::size_t>(i)].tip_clearance = 0.05f;
  core::Registry registry;
  const core::Entity e = spawn_creature(registry, make_creature(config), flat, glm::vec3(1, 0, 2));
  const CreaturePose& pose = registry.get<CreaturePose>(e);
  const CreatureLegs& legs = registry.get<CreatureLegs>(e);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(legs.legs[k].foot.y, 0.0f, 1e-6f);
    const glm::vec3 d = pose.legs[k].foot() - legs.legs[k].foot;
    EXPECT_NEAR(d.x, 0.0f, 1e-5f);
    EXPECT_NEAR(d.y, 0.05f, 1e-5f);
    EXPECT_NEAR(d.z, 0.0f, 1e-5f);
  }
  // Tilted by 90 degrees about z, the offset turns with the body: up becomes -x.
  const glm::quat roll = glm::angleAxis(1.5707963f, glm::vec3(0, 0, 1));
  const glm::vec3 offset = config.legs[0].tip_offset(roll);
  EXPECT_NEAR(offset.x, -0.05f, 1e-6f);
  EXPECT_NEAR(offset.y, 0.0f, 1e-6f);
  SpiderConfig bad = config;
  bad.legs[2].tip_clearance = -0.01f;
  EXPECT_THROW(bad.validate(), ConfigError);
  bad.legs[2].tip_clearance = 0.5f * bad.legs[2].reach();
  EXPECT_THROW(bad.validate(), ConfigError);
}

TEST(LocomotionSystems, RedefineWithSameLegsKeepsTheFeetAndNewLegsRespawnInPlace) {
  core::Registry registry;
  const core::Entity e = spawn_creature(registry, make_creature(default_spider_config(6)), hills(),
                                        glm::vec3(1, 0, 2));
  registry.get<CreatureControl>(e).input.forward = 1.0f;
  LocomotionContext context{&hills(), nullptr, {}};
  core::SystemSchedule schedule;
  add_locomotion_systems(schedule, context);
  for (int i = 0; i < 60; ++i) schedule.run(registry, 0.02);

  SpiderConfig slower = default_spider_config(6);
  slower.walk_speed = 0.3f;
  const glm::vec3 foot0 = registry.get<CreatureLegs>(e).legs[0].planted_at;
  redefine_creature(registry, e, make_creature(slower), hills());
  EXPECT_EQ(registry.get<CreatureLegs>(e).legs[0].planted_at, foot0);
  EXPECT_FLOAT_EQ(registry.get<CreatureRef>(e).definition->config.walk_speed, 0.3f);

  const glm::vec3 body = registry.get<SpiderBody>(e).position();
  redefine_creature(registry, e, make_creature(default_spider_config(8)), hills());
  EXPECT_EQ(registry.get<CreaturePose>(e).leg_count, 8);
  const glm::vec3 after = registry.get<SpiderBody>(e).position();
  EXPECT_NEAR(after.x, body.x, 1e-5f);
  EXPECT_NEAR(after.z, body.z, 1e-5f);
  for (int i = 0; i < 100; ++i) schedule.run(registry, 0.02);
  EXPECT_TRUE(creature_finite(registry, e));
}

}  // namespace
}  // namespace skitter::anim
