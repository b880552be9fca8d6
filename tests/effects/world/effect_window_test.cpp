// A scene simulates only what it calls for: only listed effects are built, an effect holds
// no memory and does no work before its start or after its end and last particle, and a
// scene's step cost does not grow with the presets that exist but are not listed.
#include <gtest/gtest.h>

#include <string>

#include "effects/presets/preset_catalogue.hpp"
#include "effects/scene/scene.hpp"
#include "effects/world/world.hpp"

namespace plume {
namespace {

World world_of(const std::string& effects) {
  return World(parse_scene(R"({"effects": [)" + effects + "]}", "window.json"), {.threads = 2});
}

constexpr const char* kSnow = R"({"type": "snow", "name": "flurry", "position": [0, 5, 0], "rate": 500})";

TEST(EffectWindow, ASnowOnlySceneBuildsAndAllocatesNothingElse) {
  World world = world_of(kSnow);
  ASSERT_EQ(world.effects().size(), 1u);
  const Effect& snow = world.effects()[0];
  EXPECT_EQ(snow.type(), "snow");
  ASSERT_EQ(snow.layers().size(), 1u);
  EXPECT_EQ(world.bytes(), 0u);  // nothing until the first step
  world.step();
  EXPECT_EQ(world.bytes(), snow.bytes());
  EXPECT_EQ(snow.bytes(), snow.system()->pool().bytes());
  EXPECT_GT(snow.bytes(), 0u);
  // Six effect types have parameters (four presets, cloth and jello); the World knows one.
  EXPECT_EQ(preset_catalogue().size(), 6u);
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
  EXPECT_EQ(crowded.effects()[0].particle_steps(), alone.effects()[0].particle_steps());
  for (std::size_t e = 1; e < 4; ++e) {
    EXPECT_EQ(crowded.effects()[e].stage(), Effect::Stage::waiting);
    EXPECT_EQ(crowded.effects()[e].bytes(), 0u);
    EXPECT_EQ(crowded.effects()[e].particle_steps(), 0u);
    for (const EffectLayer& layer : crowded.effects()[e].layers()) EXPECT_FALSE(layer.system.has_value());
  }
  EXPECT_EQ(crowded.bytes(), alone.bytes());
  // An effect's particles do not depend on which others the scene lists.
  EXPECT_EQ(crowded.state_hash(), alone.state_hash());
}

TEST(EffectWindow, AnEffectAllocatesAtItsStartAndReleasesAfterItsEndAndLastParticle) {
  World world = world_of(R"({"type": "fire", "start": 0.5, "end": 1.0})");
  const Effect& fire = world.effects()[0];
  while (world.time() + world.dt() <= 0.5) {
    world.step();
    ASSERT_EQ(fire.stage(), Effect::Stage::waiting);
    ASSERT_EQ(fire.bytes(), 0u);
  }
  world.step();
  EXPECT_EQ(fire.stage(), Effect::Stage::running);
  EXPECT_GT(fire.bytes(), 0u);
  EXPECT_GT(fire.alive(), 0u);
  while (world.time() < 1.0) world.step();
  EXPECT_EQ(fire.stage(), Effect::Stage::running);  // its flames live on for up to 0.9 s
  const std::uint64_t spawned = fire.spawned();
  EXPECT_NEAR(static_cast<double>(spawned), 400.0 * 0.5, 1.0);
  while (world.time() < 2.0) world.step();
  EXPECT_EQ(fire.stage(), Effect::Stage::finished);
  EXPECT_EQ(fire.bytes(), 0u);
  EXPECT_EQ(fire.spawned(), spawned);  // nothing after the end
  const std::uint64_t work = fire.particle_steps();
  for (int i = 0; i < 100; ++i) world.step();
  EXPECT_EQ(fire.particle_steps(), work);  // and no work once finished
}

TEST(EffectWindow, PoolsAreSizedFromRateTimesLongestLifetime) {
  World world = world_of(R"({"type": "smoke", "rate": 100, "lifetime": [2, 3]},
                            {"type": "smoke", "rate": 100000, "lifetime": 10, "max_particles": 5000})");
  world.step();
  const std::size_t sized = world.effects()[0].system()->pool().capacity();
  EXPECT_GE(sized, 300u);
  EXPECT_LE(sized, 310u);
  EXPECT_EQ(world.effects()[1].system()->pool().capacity(), 5000u);  // capped
}

}  // namespace
}  // namespace plume
