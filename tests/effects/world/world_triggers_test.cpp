// World::trigger, stop and move: handles are slot + generation, stale handles are rejected,
// instances are reused, and what happened is reported as events after the step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <plume/world.hpp>

namespace plume {
namespace {

Scene empty_scene() { return parse_scene(R"({"dt": 0.004166666666666667})", "triggers.json"); }

std::size_t count_events(const World& world, WorldEvent::Kind kind) {
  const auto events = world.events();
  return static_cast<std::size_t>(std::count_if(events.begin(), events.end(), [&](const WorldEvent& e) { return e.kind == kind; }));
}

TEST(WorldTriggers, ATriggerStartsAnInstanceAtThePositionFromNow) {
  World world(empty_scene(), {.threads = 1});
  for (int i = 0; i < 10; ++i) world.step();
  const EffectHandle smoke = world.trigger("smoke", Float3{3.0f, 0.0f, -2.0f});
  ASSERT_TRUE(smoke);
  ASSERT_TRUE(world.valid(smoke));
  ASSERT_TRUE(world.stats(smoke));
  EXPECT_EQ(world.stats(smoke)->type, "smoke");
  EXPECT_EQ(world.stats(smoke)->time, world.time());  // its clock starts now
  EXPECT_EQ(world.stats(smoke)->emitter, (Float3{3.0f, 0.0f, -2.0f}));
  for (int i = 0; i < 60; ++i) world.step();
  ASSERT_GT(world.stats(smoke)->alive, 0u);
  // Every particle was born near the emitter (smoke's spawn sphere, then a quarter second of rise).
  for (const ParticleView& view : world.particles()) {
    EXPECT_EQ(view.effect, smoke);
    for (std::size_t i = 0; i < view.count; ++i) EXPECT_NEAR(view.x[i], 3.0f, 1.5f);
  }
}

TEST(WorldTriggers, HandlesOfFinishedEffectsAreRejectedAndSlotsReusedWithANewGeneration) {
  World world(empty_scene(), {.threads = 1, .rules = {{.effect = "fire", .max_instances = 1}}});
  const EffectHandle first = world.trigger("fire", Float3{}, {.duration = 0.1});
  ASSERT_TRUE(first);
  EXPECT_FALSE(world.trigger("fire", Float3{}));  // its one instance is busy
  EXPECT_EQ(count_events(world, WorldEvent::Kind::trigger_refused), 1u);
  bool finished = false;
  for (int i = 0; i < 2000 && !finished; ++i) {
    world.step();
    finished = count_events(world, WorldEvent::Kind::effect_finished) == 1;
  }
  ASSERT_TRUE(finished);
  EXPECT_EQ(world.events().back().effect, first);
  EXPECT_FALSE(world.valid(first));
  EXPECT_FALSE(world.stats(first));
  EXPECT_FALSE(world.stop(first));
  EXPECT_FALSE(world.move(first, Float3{1.0f, 1.0f, 1.0f}));

  const EffectHandle second = world.trigger("fire", Float3{});
  ASSERT_TRUE(second);
  EXPECT_EQ(second.index(), first.index());
  EXPECT_EQ(second.generation(), first.generation() + 1);
  EXPECT_FALSE(world.valid(first));
  EXPECT_TRUE(world.valid(second));
}

TEST(WorldTriggers, NullAndForgedHandlesAreRejected) {
  World world(empty_scene(), {.threads = 1});
  EXPECT_FALSE(world.valid(EffectHandle{}));
  EXPECT_FALSE(world.stop(EffectHandle{}));
  EXPECT_FALSE(world.valid(EffectHandle(12345, 1)));
  EXPECT_FALSE(world.move(EffectHandle(0xffffffffu, 0xffffffffu), Float3{}));
  const EffectHandle smoke = world.trigger("smoke", Float3{});
  EXPECT_FALSE(world.valid(EffectHandle(smoke.index(), smoke.generation() + 1)));
  EXPECT_EQ(EffectHandle().bits(), 0u);
}

TEST(WorldTriggers, StopEndsEmissionAndTheEffectFinishesWhenItsParticlesHaveDied) {
  World world(empty_scene(), {.threads = 1});
  const EffectHandle smoke = world.trigger("smoke", Float3{});
  for (int i = 0; i < 240; ++i) world.step();
  const auto effect = [&world, slot = smoke.index()] { return world.slot_stats(slot); };
  const std::uint64_t spawned = effect().spawned;
  ASSERT_GT(effect().alive, 0u);
  EXPECT_TRUE(world.stop(smoke));
  EXPECT_TRUE(world.valid(smoke));  // its particles live on
  world.step();
  EXPECT_EQ(effect().spawned, spawned);
  while (world.valid(smoke)) world.step();
  EXPECT_EQ(effect().alive, 0u);
  EXPECT_EQ(count_events(world, WorldEvent::Kind::effect_finished), 1u);
}

TEST(WorldTriggers, MoveCarriesTheEmitterAndNewParticlesAppearWhereItIs) {
  World world(empty_scene(), {.threads = 1});
  const EffectHandle fire = world.trigger("fire", Float3{});
  for (int i = 0; i < 60; ++i) world.step();
  ASSERT_TRUE(world.move(fire, Float3{100.0f, 0.0f, 0.0f}, Float3{240.0f, 0.0f, 0.0f}));
  world.step();  // the emitter moves 1 m in the step; the newborn appear at its end
  EXPECT_NEAR(world.stats(fire)->emitter.x, 101.0f, 1e-3f);
  const ParticleView& view = world.particles().front();
  std::size_t far = 0;
  for (std::size_t i = 0; i < view.count; ++i) far += view.x[i] > 99.0f;
  EXPECT_GT(far, 0u);
  EXPECT_LT(far, view.count);  // the older flames stayed behind
}

TEST(WorldTriggers, FireworksReportABurstEventPerShellWithItsPosition) {
  World world(empty_scene(), {.threads = 1});
  const EffectHandle show = world.trigger("fireworks", Float3{0.0f, 0.0f, 0.0f}, {.duration = 1.0});
  std::size_t bursts = 0;
  for (int i = 0; i < 240 * 4; ++i) {
    world.step();
    for (const WorldEvent& e : world.events()) {
      if (e.kind != WorldEvent::Kind::burst) continue;
      ++bursts;
      EXPECT_EQ(e.effect, show);
      EXPECT_GT(e.position.y, 5.0f);  // shells burst high up
      EXPECT_GT(e.count, 0u);
    }
  }
  EXPECT_GT(bursts, 0u);
}

TEST(WorldTriggers, AFullPoolIsReportedAsAnOverflowEvent) {
  World world(empty_scene(), {.threads = 1});
  const EffectHandle smoke = world.trigger("smoke", Float3{}, {.rate_scale = 50.0});
  std::uint64_t overflowed = 0;
  for (int i = 0; i < 240 * 3; ++i) {
    world.step();
    for (const WorldEvent& e : world.events()) {
      if (e.kind == WorldEvent::Kind::pool_overflowed) overflowed += e.count;
    }
  }
  EXPECT_GT(overflowed, 0u);
  EXPECT_EQ(overflowed, world.stats(smoke)->overflowed);
}

TEST(WorldTriggers, ASceneEffectIsATemplateAndCanBeFoundByName) {
  World world(parse_scene(R"({"effects": [{"type": "smoke", "name": "chimney", "position": [0, 5, 0],
      "rate": 10, "start": 0, "end": 2}]})", "t.json"), {.threads = 1});
  const EffectHandle chimney = world.find("chimney");
  ASSERT_TRUE(chimney);
  EXPECT_EQ(chimney.index(), 0u);
  EXPECT_FALSE(world.find("nothing"));
  const EffectHandle copy = world.trigger("chimney", Float3{9.0f, 0.0f, 0.0f});
  ASSERT_TRUE(world.stats(copy));
  EXPECT_EQ(world.stats(copy)->name, "chimney");
  EXPECT_EQ(world.stats(copy)->emitter, (Float3{9.0f, 0.0f, 0.0f}));
  // The template's window: it emits for 2 s from its trigger, then no more.
  while (world.time() < 2.0 + 2 * world.dt()) world.step();
  const std::uint64_t spawned = world.stats(copy)->spawned;
  EXPECT_GT(spawned, 0u);
  while (world.time() < 2.5) world.step();
  EXPECT_EQ(world.stats(copy)->spawned, spawned);
}

TEST(WorldTriggers, BadTriggersThrowWithTheReason) {
  World world(empty_scene(), {.threads = 1});
  EXPECT_THROW(world.trigger("smokee", Float3{}), std::invalid_argument);
  EXPECT_THROW(world.trigger("particles", Float3{}), std::invalid_argument);
  EXPECT_THROW(world.trigger("cloth", Float3{}), std::invalid_argument);
  EXPECT_THROW(world.trigger("smoke", Float3{std::nanf(""), 0.0f, 0.0f}), std::invalid_argument);
  EXPECT_THROW(world.trigger("smoke", Float3{}, {.duration = -1.0}), std::invalid_argument);
  EXPECT_THROW(world.trigger("smoke", Float3{}, {.rate_scale = -2.0}), std::invalid_argument);
  try {
    world.trigger("smokee", Float3{});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not a preset"), std::string::npos) << e.what();
  }
}

TEST(WorldTriggers, TriggeredWorldsAreBitIdenticalAtAnyThreadCount) {
  const auto run = [](int threads) {
    World world(empty_scene(), {.threads = threads});
    for (int frame = 0; frame < 120; ++frame) {
      if (frame % 20 == 0) world.trigger("fireworks", Float3{static_cast<float>(frame) * 0.1f, 0.0f, 0.0f}, {.duration = 0.5});
      if (frame == 5) world.trigger("smoke", Float3{}, {.velocity = Float3{1.0f, 0.0f, 0.0f}});
      world.advance(1.0 / 60.0);
    }
    return world.state_hash();
  };
  const std::string one = run(1);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(run(4), one);
}

}  // namespace
}  // namespace plume
