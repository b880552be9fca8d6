#include "effects/world/world.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <stdexcept>

#include "core/pool_hash.hpp"
#include "emitters/rain_block.hpp"

namespace plume {
namespace {

// Lets an arena run more threads than this machine has cores, so the determinism checks
// really run 4 threads on a 2-core machine.
const tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

std::string hash_after(const Scene& scene, std::size_t steps, int threads) {
  World world(scene, {.threads = threads});
  for (std::size_t i = 0; i < steps; ++i) world.step();
  return world.state_hash();
}

TEST(EffectsWorld, BuildsTheListedEffectsInOrder) {
  const World world(parse_scene(R"({"effects": [
      {"type": "particles", "name": "b", "generate": {"count": 5}},
      {"type": "particles", "name": "a", "particles": [{}, {}, {}]}]})", "w.json"));
  ASSERT_EQ(world.effects().size(), 2u);
  EXPECT_EQ(world.effects()[0].name(), "b");
  EXPECT_EQ(world.effects()[0].system()->pool().alive(), 5u);
  EXPECT_EQ(world.effects()[1].name(), "a");
  EXPECT_EQ(world.effects()[1].system()->pool().alive(), 3u);
  EXPECT_EQ(world.steps_taken(), 0u);
  EXPECT_EQ(world.time(), 0.0);
}

TEST(EffectsWorld, StepAdvancesEveryEffectByTheSceneStep) {
  World world(parse_scene(R"({"dt": 0.01, "effects": [
      {"type": "particles", "generate": {"count": 3}}, {"type": "particles", "particles": [{}]}]})", "w.json"));
  for (int i = 0; i < 25; ++i) world.step();
  EXPECT_EQ(world.steps_taken(), 25u);
  EXPECT_NEAR(world.time(), 0.25, 1e-12);
  for (const Effect& e : world.effects()) EXPECT_EQ(e.system()->time(), world.time());
}

TEST(EffectsWorld, MatchesAParticleSystemBuiltByHand) {
  const Scene scene = load_scene(PLUME_SCENES_DIR "/rain.json");
  ParticleSystem by_hand(PoolDescription{10000, ColumnGroup{}},
                         ParticleModel{{Gravity{{0.0f, -9.81f, 0.0f}}, Drag{0.1f}}, {}, {Plane{}}, {}});
  spawn_rain_block(by_hand.pool(), 10000);
  World world(scene, {.threads = 2});
  for (int i = 0; i < 60; ++i) {
    by_hand.step(Integrator::symplectic_euler, 1.0 / 240.0);
    world.step();
  }
  StateHash expected;
  hash_pool(by_hand.pool(), expected);
  EXPECT_EQ(world.state_hash(), expected.hex());
}

TEST(EffectsWorld, RainHashIsTheSameForEveryThreadCount) {
  const Scene scene = load_scene(PLUME_SCENES_DIR "/rain.json");
  const std::string one = hash_after(scene, 240, 1);
  EXPECT_NE(one, World(scene, {.threads = 1}).state_hash());  // stepping changed the state
  for (int threads : {2, 3, 4, 8, 0}) EXPECT_EQ(hash_after(scene, 240, threads), one) << threads << " threads";
}

TEST(EffectsWorld, SpringSceneHashIsTheSameForOneTwoAndFourThreads) {
  const Scene scene = load_scene(PLUME_SCENES_DIR "/pendulum.json");
  const std::string one = hash_after(scene, 500, 1);
  EXPECT_EQ(hash_after(scene, 500, 2), one);
  EXPECT_EQ(hash_after(scene, 500, 4), one);
}

TEST(EffectsWorld, ArenaHasTheRequestedThreads) {
  const Scene scene = parse_scene("{}", "w.json");
  EXPECT_EQ(World(scene, {.threads = 1}).arena().max_concurrency(), 1);
  EXPECT_EQ(World(scene, {.threads = 3}).arena().max_concurrency(), 3);
  EXPECT_GE(World(scene, {.threads = 0}).arena().max_concurrency(), 1);
}

TEST(EffectsWorld, SharedAndOwnForcesBothAct) {
  // Symplectic Euler from rest: v1 = (g_shared + g_own) dt.
  World world(parse_scene(R"({"dt": 0.5, "forces": [{"type": "gravity", "g": [0, -2, 0]}],
      "effects": [{"type": "particles", "particles": [{"x": [0, 10, 0]}],
                   "forces": [{"type": "gravity", "g": [1, 0, 0]}]},
                  {"type": "particles", "particles": [{"x": [0, 10, 0]}]}]})", "w.json"));
  world.step();
  const ParticlePool& both = world.effects()[0].system()->pool();
  EXPECT_FLOAT_EQ(both.column(Attribute::vx)[0], 0.5f);
  EXPECT_FLOAT_EQ(both.column(Attribute::vy)[0], -1.0f);
  const ParticlePool& shared_only = world.effects()[1].system()->pool();
  EXPECT_EQ(shared_only.column(Attribute::vx)[0], 0.0f);
  EXPECT_FLOAT_EQ(shared_only.column(Attribute::vy)[0], -1.0f);
}

TEST(EffectsWorld, SharedPlaneHoldsEveryEffect) {
  World world(parse_scene(R"({"forces": [{"type": "gravity"}], "planes": [{"point": [0, 0, 0]}],
      "effects": [{"type": "particles", "particles": [{"x": [0, 1, 0]}]},
                  {"type": "particles", "particles": [{"x": [5, 2, 0]}], "planes": [{"point": [0, 1, 0]}]}]})",
                          "w.json"));
  for (int i = 0; i < 480; ++i) world.step();
  EXPECT_GE(world.effects()[0].system()->pool().column(Attribute::py)[0], 0.0f);
  EXPECT_GE(world.effects()[1].system()->pool().column(Attribute::py)[0], 1.0f);  // its own plane, higher
}

TEST(EffectsWorld, PinnedParticleStaysPut) {
  const Scene scene = load_scene(PLUME_SCENES_DIR "/pendulum.json");
  World world(scene, {.threads = 2});
  for (int i = 0; i < 200; ++i) world.step();
  const ParticlePool& chain = world.effects()[0].system()->pool();
  EXPECT_EQ(chain.column(Attribute::px)[0], 0.0f);
  EXPECT_EQ(chain.column(Attribute::py)[0], 3.0f);
  EXPECT_LT(chain.column(Attribute::py)[5], 3.0f);  // the free end fell
}

TEST(EffectsWorld, RejectsImpossibleOptions) {
  const Scene scene = parse_scene("{}", "w.json");
  EXPECT_THROW(World(scene, {.threads = -1}), std::invalid_argument);
  EXPECT_THROW(World(scene, {.threads = kMaxThreads + 1}), std::invalid_argument);
  Scene zero_dt = scene;
  zero_dt.dt = 0.0;
  EXPECT_THROW(World(zero_dt, {}), std::invalid_argument);
}

}  // namespace
}  // namespace plume
