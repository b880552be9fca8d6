#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <stdexcept>

#include <plume/world.hpp>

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
  ASSERT_EQ(world.slot_count(), 2u);
  EXPECT_EQ(world.slot_stats(0).name, "b");
  EXPECT_EQ(world.slot_stats(0).alive, 5u);
  EXPECT_EQ(world.slot_stats(1).name, "a");
  EXPECT_EQ(world.slot_stats(1).alive, 3u);
  ASSERT_EQ(world.particles().size(), 2u);
  EXPECT_EQ(world.particles()[0].effect_name, "b");
  EXPECT_EQ(world.particles()[0].count, 5u);
  EXPECT_EQ(world.particles()[1].x.size(), 3u);
  EXPECT_EQ(world.steps_taken(), 0u);
  EXPECT_EQ(world.time(), 0.0);
}

TEST(EffectsWorld, StepAdvancesEveryEffectByTheSceneStep) {
  World world(parse_scene(R"({"dt": 0.01, "effects": [
      {"type": "particles", "generate": {"count": 3}}, {"type": "particles", "particles": [{}]}]})", "w.json"));
  for (int i = 0; i < 25; ++i) world.step();
  EXPECT_EQ(world.steps_taken(), 25u);
  EXPECT_NEAR(world.time(), 0.25, 1e-12);
  for (std::size_t s = 0; s < world.slot_count(); ++s) EXPECT_EQ(world.slot_stats(s).time, world.time());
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
  EXPECT_EQ(World(scene, {.threads = 1}).threads(), 1);
  EXPECT_EQ(World(scene, {.threads = 3}).threads(), 3);
  EXPECT_GE(World(scene, {.threads = 0}).threads(), 1);
}

TEST(EffectsWorld, SharedAndOwnForcesBothAct) {
  // Symplectic Euler from rest: v1 = (g_shared + g_own) dt.
  World world(parse_scene(R"({"dt": 0.5, "forces": [{"type": "gravity", "g": [0, -2, 0]}],
      "effects": [{"type": "particles", "particles": [{"x": [0, 10, 0]}],
                   "forces": [{"type": "gravity", "g": [1, 0, 0]}]},
                  {"type": "particles", "particles": [{"x": [0, 10, 0]}]}]})", "w.json"));
  world.step();
  ASSERT_EQ(world.particles().size(), 2u);
  const ParticleView& both = world.particles()[0];
  EXPECT_FLOAT_EQ(both.vx[0], 0.5f);
  EXPECT_FLOAT_EQ(both.vy[0], -1.0f);
  const ParticleView& shared_only = world.particles()[1];
  EXPECT_EQ(shared_only.vx[0], 0.0f);
  EXPECT_FLOAT_EQ(shared_only.vy[0], -1.0f);
}

TEST(EffectsWorld, SharedPlaneHoldsEveryEffect) {
  World world(parse_scene(R"({"forces": [{"type": "gravity"}], "planes": [{"point": [0, 0, 0]}],
      "effects": [{"type": "particles", "particles": [{"x": [0, 1, 0]}]},
                  {"type": "particles", "particles": [{"x": [5, 2, 0]}], "planes": [{"point": [0, 1, 0]}]}]})",
                          "w.json"));
  for (int i = 0; i < 480; ++i) world.step();
  ASSERT_EQ(world.particles().size(), 2u);
  EXPECT_GE(world.particles()[0].y[0], 0.0f);
  EXPECT_GE(world.particles()[1].y[0], 1.0f);  // its own plane, higher
  EXPECT_EQ(world.planes().size(), 2u);       // both drawn as grounds
}

TEST(EffectsWorld, PinnedParticleStaysPut) {
  const Scene scene = load_scene(PLUME_SCENES_DIR "/pendulum.json");
  World world(scene, {.threads = 2});
  for (int i = 0; i < 200; ++i) world.step();
  const ParticleView& chain = world.particles()[0];
  EXPECT_EQ(chain.x[0], 0.0f);
  EXPECT_EQ(chain.y[0], 3.0f);
  EXPECT_LT(chain.y[5], 3.0f);  // the free end fell
  EXPECT_FALSE(chain.springs.empty());  // a chain of springs, drawn as lines
}

TEST(EffectsWorld, RejectsImpossibleOptions) {
  const Scene scene = parse_scene("{}", "w.json");
  EXPECT_THROW(World(scene, {.threads = -1}), std::invalid_argument);
  EXPECT_THROW(World(scene, {.threads = kMaxThreads + 1}), std::invalid_argument);
  Scene zero_dt = scene;
  EXPECT_THROW(zero_dt.set_dt(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace plume
