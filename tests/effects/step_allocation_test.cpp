// Once every pool is allocated and every scratch sized, stepping a scene allocates nothing:
// spawning, bursting, dying and compaction all work in place. One thread: each worker
// thread sizes its own scratch the first time it steps a system, so with more threads the
// warm-up lasts until every thread has met every system, which no fixed count of steps
// ensures.
#include <gtest/gtest.h>

#include "effects/scene.hpp"
#include "effects/world.hpp"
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
  EXPECT_GT(world.effects()[0].alive(), 1000u);  // the sparks were really there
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

}  // namespace
}  // namespace plume
