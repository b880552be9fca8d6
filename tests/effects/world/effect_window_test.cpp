// A scene simulates only what it calls for: only listed effects are built, an effect holds
// no memory and does no work before its start or after its end and last particle, and a
// scene's step cost does not grow with the presets that exist but are not listed.
#include <gtest/gtest.h>

#include <string>

#include <plume/world.hpp>

namespace plume {
namespace {

World world_of(const std::string& effects) {
  return World(parse_scene(R"({"effects": [)" + effects + "]}", "window.json"), {.threads = 2});
}

constexpr const char* kSnow = R"({"type": "snow", "name": "flurry", "position": [0, 5, 0], "rate": 500})";

TEST(EffectWindow, ASnowOnlySceneBuildsAndAllocatesNothingElse) {
  World world = world_of(kSnow);
  ASSERT_EQ(world.slot_count(), 1u);
  EXPECT_EQ(world.slot_stats(0).type, "snow");
  ASSERT_EQ(world.slot_stats(0).layers, 1u);
  EXPECT_EQ(world.bytes(), 0u);  // nothing until the first step
  EXPECT_EQ(world.slot_stats(0).capacity, 0u);
  world.step();
  const EffectStats snow = world.slot_stats(0);
  EXPECT_EQ(world.bytes(), snow.bytes);
  EXPECT_GT(snow.capacity, 0u);
  EXPECT_GT(snow.bytes, 0u);
}

TEST(EffectWindow, StepCostDoesNotDependOnPresetsOutsideTheirWindow) {
  World alone = world_of(kSnow);
  World crowded = world_of(std::string(kSnow) +
                           R"(, {"type": "fire", "start": 100}, {"type": "smoke", "start": 100},
                               {"type": "fireworks", "start": 100})");
  for (int i = 0; i < 480; ++i) {
    alone.step();
    crowded.step();
  }
  // The same particles stepped: the waiting effects did no work and hold no memory.
  EXPECT_EQ(crowded.slot_stats(0).particle_steps, alone.slot_stats(0).particle_steps);
  for (std::size_t e = 1; e < 4; ++e) {
    EXPECT_EQ(crowded.slot_stats(e).stage, EffectStage::waiting);
    EXPECT_EQ(crowded.slot_stats(e).bytes, 0u);
    EXPECT_EQ(crowded.slot_stats(e).particle_steps, 0u);
    EXPECT_EQ(crowded.slot_stats(e).capacity, 0u);  // no pool allocated
  }
  EXPECT_EQ(crowded.bytes(), alone.bytes());
  // An effect's particles do not depend on which others the scene lists.
  EXPECT_EQ(crowded.state_hash(), alone.state_hash());
}

TEST(EffectWindow, AnEffectAllocatesAtItsStartAndReleasesAfterItsEndAndLastParticle) {
  World world = world_of(R"({"type": "fire", "start": 0.5, "end": 1.0})");
  const auto fire = [&world] { return world.slot_stats(0); };
  while (world.time() + world.dt() <= 0.5) {
    world.step();
    ASSERT_EQ(fire().stage, EffectStage::waiting);
    ASSERT_EQ(fire().bytes, 0u);
  }
  world.step();
  EXPECT_EQ(fire().stage, EffectStage::running);
  EXPECT_GT(fire().bytes, 0u);
  EXPECT_GT(fire().alive, 0u);
  while (world.time() < 1.0) world.step();
  EXPECT_EQ(fire().stage, EffectStage::running);  // its flames live on for up to 0.9 s
  const std::uint64_t spawned = fire().spawned;
  EXPECT_NEAR(static_cast<double>(spawned), 400.0 * 0.5, 1.0);
  while (world.time() < 2.0) world.step();
  EXPECT_EQ(fire().stage, EffectStage::finished);
  EXPECT_EQ(fire().bytes, 0u);
  EXPECT_EQ(fire().spawned, spawned);  // nothing after the end
  const std::uint64_t work = fire().particle_steps;
  for (int i = 0; i < 100; ++i) world.step();
  EXPECT_EQ(fire().particle_steps, work);  // and no work once finished
}

TEST(EffectWindow, PoolsAreSizedFromRateTimesLongestLifetime) {
  World world = world_of(R"({"type": "smoke", "rate": 100, "lifetime": [2, 3]},
                            {"type": "smoke", "rate": 100000, "lifetime": 10, "max_particles": 5000})");
  world.step();
  const std::size_t sized = world.slot_stats(0).capacity;
  EXPECT_GE(sized, 300u);
  EXPECT_LE(sized, 310u);
  EXPECT_EQ(world.slot_stats(1).capacity, 5000u);  // capped
}

}  // namespace
}  // namespace plume
