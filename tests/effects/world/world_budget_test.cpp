// The World's particle budget caps what all effects spawn together, and an effect's rules
// cap its own pools.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <plume/world.hpp>

namespace plume {
namespace {

const char* const kBusyScene = R"({"effects": [
    {"type": "snow", "name": "snow", "rate": 4000},
    {"type": "smoke", "name": "smoke", "rate": 1000},
    {"type": "fireworks", "name": "show", "rate": 4}]})";

TEST(WorldBudget, LiveParticlesNeverExceedTheBudgetAndTheShortfallIsReported) {
  constexpr std::uint64_t kBudget = 3000;
  World world(parse_scene(kBusyScene, "budget.json"), {.threads = 1, .particle_budget = kBudget});
  std::uint64_t reported = 0;
  for (int i = 0; i < 240 * 4; ++i) {
    world.step();
    ASSERT_LE(world.alive(), kBudget) << "step " << i;
    for (const WorldEvent& e : world.events()) {
      if (e.kind == WorldEvent::Kind::budget_limited) reported += e.count;
    }
  }
  std::uint64_t limited = 0;
  for (std::size_t s = 0; s < world.slot_count(); ++s) limited += world.slot_stats(s).budget_limited;
  EXPECT_GT(limited, 0u);
  EXPECT_EQ(reported, limited);
  EXPECT_GT(world.alive(), kBudget * 9 / 10);  // the budget is used, not just respected
}

TEST(WorldBudget, WithoutABudgetNothingIsLimited) {
  World world(parse_scene(kBusyScene, "budget.json"), {.threads = 1});
  for (int i = 0; i < 240; ++i) world.step();
  for (std::size_t s = 0; s < world.slot_count(); ++s) EXPECT_EQ(world.slot_stats(s).budget_limited, 0u);
  EXPECT_GT(world.alive(), 3000u);
}

TEST(WorldBudget, AnEffectsCapBoundsItsPools) {
  World world(parse_scene(kBusyScene, "budget.json"),
              {.threads = 1, .rules = {{.effect = "snow", .max_particles = 500}, {.effect = "fireworks", .max_particles = 300}}});
  for (int i = 0; i < 240 * 3; ++i) {
    world.step();
    ASSERT_LE(world.slot_stats(0).alive, 500u);
    ASSERT_LE(world.slot_stats(2).alive, 300u);
  }
  std::size_t snow_capacity = world.slot_stats(0).capacity;
  EXPECT_LE(snow_capacity, 500u);
  EXPECT_GT(world.slot_stats(0).overflowed, 0u);  // it wanted more
  EXPECT_EQ(world.slot_stats(2).layers, 2u);  // rockets and sparks share the cap
  EXPECT_LE(world.slot_stats(2).capacity, 300u);
}

TEST(WorldBudget, RulesOutOfRangeAreRejected) {
  const Scene scene = parse_scene(kBusyScene, "budget.json");
  EXPECT_THROW(World(scene, {.rules = {{.effect = "snow", .radius = -1.0f}}}), std::invalid_argument);
  EXPECT_THROW(World(scene, {.rules = {{.effect = "snow", .max_instances = 0}}}), std::invalid_argument);
  EXPECT_THROW(World(scene, {.culled_step_ratio = 1}), std::invalid_argument);
  tbb::task_arena arena(1);
  EXPECT_THROW(World(scene, {.threads = 2, .arena = &arena}), std::invalid_argument);
}

}  // namespace
}  // namespace plume
