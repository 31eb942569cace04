// Walks the default four-legged spider straight ahead over rolling hills for five seconds, with no
// window, and prints where its body ended up.
#include <cstdio>

#include <skitter/anim.hpp>
#include <skitter/physics.hpp>

int main() {
  using namespace skitter;

  // A 64 m square of seeded hills, and the collider the legs ray-cast against.
  const physics::Heightfield terrain(physics::TerrainDesc::hills(/*seed=*/7));
  const physics::MeshCollider ground(terrain);

  anim::Spider spider(anim::default_spider_config(), ground, glm::vec3(0.0f));
  spider.set_input(anim::SpiderInput{.forward = 1.0f});  // W held down: walk towards +Z

  const float dt = 1.0f / 60.0f;
  for (int step = 0; step < 5 * 60; ++step) spider.step(dt);

  const glm::vec3 body = spider.body().position();
  std::printf("body at x=%.2f y=%.2f z=%.2f, %.2f m above the ground\n", body.x, body.y, body.z,
              body.y - terrain.height_at(body.x, body.z));
  return spider.finite() ? 0 : 1;
}
