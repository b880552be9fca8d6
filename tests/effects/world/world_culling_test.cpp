// Culling by the host's camera: an effect off-screen or too far is paused (no work, and it
// resumes exactly where it stopped), stepped at a lower rate, or kept in sync, by its policy.
#include <gtest/gtest.h>

#include <plume/world.hpp>

#include "tests/effects/world/test_cameras.hpp"

namespace plume {
namespace {

using testing_support::kAway;
using testing_support::kTowards;

Scene fire_at_origin() { return parse_scene(R"({"effects": [{"type": "fire", "name": "campfire"}]})", "cull.json"); }

TEST(WorldCulling, APausedEffectCostsNoWorkAndResumesWhereItStopped) {
  World culled(fire_at_origin(), {.threads = 1});
  World watched(fire_at_origin(), {.threads = 1});
  for (int i = 0; i < 120; ++i) {
    culled.step();
    watched.step();
  }
  culled.set_view(kAway, 16.0f / 9.0f);
  const EffectHandle fire = culled.find("campfire");
  EXPECT_TRUE(culled.culled(fire));
  const std::uint64_t work = culled.slot_stats(0).particle_steps;
  const double clock = culled.slot_stats(0).time;
  for (int i = 0; i < 500; ++i) culled.step();
  EXPECT_EQ(culled.slot_stats(0).particle_steps, work);
  EXPECT_EQ(culled.slot_stats(0).time, clock);
  culled.set_view(kTowards, 16.0f / 9.0f);
  EXPECT_FALSE(culled.culled(fire));
  for (int i = 0; i < 120; ++i) {
    culled.step();
    watched.step();
  }
  EXPECT_GT(culled.alive(), 0u);
  EXPECT_EQ(culled.state_hash(), watched.state_hash());  // as if the pause never happened
}

TEST(WorldCulling, FarEffectsAreCulledToo) {
  World world(fire_at_origin(), {.threads = 1, .rules = {{.effect = "fire", .radius = 1.0f, .max_distance = 5.0f}}});
  world.set_view(kTowards, 1.0f);  // 10 m away
  EXPECT_TRUE(world.culled(world.find("campfire")));
}

TEST(WorldCulling, FireworksStayInSyncOffScreen) {
  const auto run = [](bool look_away) {
    World world(parse_scene(R"({"effects": [{"type": "fireworks", "name": "show"}]})", "cull.json"), {.threads = 1});
    if (look_away) world.set_view(kAway, 1.0f);
    for (int i = 0; i < 600; ++i) world.step();
    return world.state_hash();
  };
  EXPECT_EQ(run(true), run(false));
}

TEST(WorldCulling, ALowerRateStepsTheEffectEveryFewStepsWithThatManyTimesTheStep) {
  World world(fire_at_origin(), {.threads = 1, .rules = {{.effect = "fire", .cull = CullPolicy::lower_rate}},
                                 .culled_step_ratio = 4});
  for (int i = 0; i < 4; ++i) world.step();  // into the running stage, at a multiple of 4 steps
  world.set_view(kAway, 1.0f);
  const double clock = world.slot_stats(0).time;
  const std::uint64_t work = world.slot_stats(0).particle_steps;
  const std::size_t alive = world.alive();
  for (int i = 0; i < 40; ++i) world.step();
  EXPECT_NEAR(world.slot_stats(0).time - clock, 40 * world.dt(), 1e-12);  // in sync, in 10 steps
  EXPECT_LE(world.slot_stats(0).particle_steps - work, 10 * (alive + 400));
  EXPECT_GT(world.slot_stats(0).particle_steps, work);
}

TEST(WorldCulling, TriggeredInstancesAreCulledFromWhereTheyStart) {
  World world(parse_scene("{}", "cull.json"), {.threads = 1});
  world.set_view(kTowards, 1.0f);
  const EffectHandle seen = world.trigger("smoke", Float3{});
  const EffectHandle unseen = world.trigger("smoke", Float3{0.0f, 0.0f, 100.0f});
  EXPECT_FALSE(world.culled(seen));
  EXPECT_TRUE(world.culled(unseen));
  for (int i = 0; i < 60; ++i) world.step();
  EXPECT_GT(world.stats(seen)->alive, 0u);
  EXPECT_EQ(world.stats(unseen)->particle_steps, 0u);
}

}  // namespace
}  // namespace plume
