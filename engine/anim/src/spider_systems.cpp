#include "skitter/anim/spider_systems.hpp"

namespace skitter::anim {

void add_spider_systems(core::SystemSchedule& schedule) {
  schedule.add(kSpiderSystemNames[0], [](core::Registry& r, double dt) {
    r.view<Spider>().each([dt](Spider& s) { s.step_control(static_cast<float>(dt)); });
  });
  schedule.add(kSpiderSystemNames[1], [](core::Registry& r, double dt) {
    r.view<Spider>().each([dt](Spider& s) { s.step_body(static_cast<float>(dt)); });
  });
  schedule.add(kSpiderSystemNames[2], [](core::Registry& r, double dt) {
    r.view<Spider>().each([dt](Spider& s) { s.step_legs(static_cast<float>(dt)); });
  });
  schedule.add(kSpiderSystemNames[3], [](core::Registry& r, double) {
    r.view<Spider>().each([](Spider& s) { s.solve_legs(); });
  });
}

core::Entity spawn_spider(core::Registry& registry, const SpiderConfig& config,
                          const physics::MeshCollider& ground, const glm::vec3& position,
                          float yaw) {
  const core::Entity e = registry.create();
  registry.emplace<Spider>(e, config, ground, position, yaw);
  return e;
}

}  // namespace skitter::anim
