// Once every pool is allocated and every scratch sized, stepping a scene allocates nothing:
// spawning, bursting, dying and compaction all work in place. One thread: each worker
// thread sizes its own scratch the first time it steps a system, so with more threads the
// warm-up lasts until every thread has met every system, which no fixed count of steps
// ensures.
#include <gtest/gtest.h>

#include <cmath>

#include <plume/world.hpp>

#include "tests/core/allocation_counter.hpp"

namespace plume {
namespace {

TEST(StepAllocation, APresetSceneStepsWithoutAllocatingAfterWarmUp) {
  World world(parse_scene(R"({"effects": [
      {"type": "fireworks", "rate": 30, "lifetime": [0.3, 0.5], "sparks": 100},
      {"type": "smoke", "rate": 200}, {"type": "fire"},
      {"type": "snow", "position": [0, 1, 0], "rate": 500}]})", "alloc.json"),
              {.threads = 1});
  // Warm-up: every pool allocated, and every layer has had particles (the first sparks come
  // with the first rocket's death), so every scratch is sized.
  for (int i = 0; i < 240; ++i) world.step();
  const std::size_t before = test_support::heap_allocations();
  for (int i = 0; i < 240; ++i) world.step();
  EXPECT_EQ(test_support::heap_allocations() - before, 0u);
  EXPECT_GT(world.slot_stats(0).alive, 1000u);  // the sparks were really there
}

TEST(StepAllocation, AClothUnderImplicitEulerStepsWithoutAllocatingAfterWarmUp) {
  // The first step builds the solver's sparsity pattern and sizes its vectors; after it,
  // assembly and the conjugate-gradient solve reuse them.
  World world(parse_scene(R"({"integrator": "implicit_euler", "dt": 0.016666666666666666,
      "planes": [{"point": [0, 0, 0], "normal": [0, 1, 0]}],
      "effects": [{"type": "cloth", "width": 16, "height": 16}, {"type": "jello", "size": 4}]})", "alloc.json"),
              {.threads = 1});
  world.step();
  const std::size_t before = test_support::heap_allocations();
  for (int i = 0; i < 60; ++i) world.step();
  EXPECT_EQ(test_support::heap_allocations() - before, 0u);
}

// A game loop: 60 Hz frames with fireworks triggered every half second, a smoke emitter
// following a moving object, the camera turning (culling effects in and out), events read
// and particle views handed out. Once every instance has run once, 1,000 frames of it
// allocate nothing.
TEST(StepAllocation, AGameLoopWithTriggersAndDeathsAllocatesNothingPerFrame) {
  World world(parse_scene(R"({"effects": [{"type": "snow", "rate": 400}, {"type": "fire", "name": "torch"}]})",
                          "game.json"),
              {.threads = 1, .particle_budget = 20000, .rules = {{.effect = "fireworks", .max_instances = 4}}});
  world.prepare("fireworks");
  world.prepare("smoke");
  const EffectHandle smoke = world.trigger("smoke", Float3{});
  std::size_t events = 0;
  std::size_t drawn = 0;
  const auto frame = [&](int i) {
    const float angle = 0.01f * static_cast<float>(i);
    Camera camera;
    camera.eye = {0.0f, 2.0f, 0.0f};
    camera.target = {std::sin(angle), 2.0f, std::cos(angle)};
    world.set_view(camera, 16.0f / 9.0f);
    if (i % 30 == 0) {
      const float x = static_cast<float>(i % 7) - 3.0f;
      world.trigger("fireworks", Float3{x, 0.0f, 20.0f}, {.duration = 0.4});
    }
    world.move(smoke, Float3{5.0f * std::cos(angle), 0.0f, 5.0f * std::sin(angle)}, Float3{});
    world.advance(1.0 / 60.0);
    events += world.events().size();
    for (const ParticleView& view : world.particles()) drawn += view.count;
  };
  int i = 0;
  for (; i < 600; ++i) frame(i);  // warm-up: every instance has had shells and sparks
  const std::size_t before = test_support::heap_allocations();
  for (; i < 1600; ++i) frame(i);
  EXPECT_EQ(test_support::heap_allocations() - before, 0u);
  EXPECT_GT(events, 30u);
  EXPECT_GT(drawn, 1000u);
}

}  // namespace
}  // namespace plume
