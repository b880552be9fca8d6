// Each preset does what it is for, checked on its physics, not on snapshots: snow settles
// and stays, smoke rises, fire burns out within its lifetime, a rocket bursts into exactly
// its sparks, separated sparks settle apart, sparks with spark_on_collision die on the ground
// and throw off embers, pools never exceed their capacity, and every preset is thread-count invariant.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <plume/world.hpp>

#include "effects/world/world_access.hpp"

namespace plume {
namespace {

const tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

World world_of(const std::string& effects, int threads = 2, const std::string& globals = "") {
  return World(parse_scene("{" + globals + R"("effects": [)" + effects + "]}", "presets.json"), {.threads = threads});
}

void run(World& world, double seconds) {
  const auto steps = static_cast<std::size_t>(std::llround(seconds / world.dt()));
  for (std::size_t i = 0; i < steps; ++i) world.step();
}

const ParticlePool& pool_of(const World& world, std::size_t effect = 0, std::size_t layer = 0) {
  return WorldAccess::impl(world).effects()[effect].system(layer)->pool();
}

TEST(EffectPresets, SnowSettlesOnTheGroundAndStays) {
  // Flakes from 3 m land within a few seconds (slower where eddies hold them up); from then
  // on each must hold its place exactly.
  World world = world_of(R"({"type": "snow", "position": [0, 3, 0], "rate": 400, "end": 1})");
  run(world, 8.0);
  const ParticlePool& snow = pool_of(world);
  ASSERT_GT(snow.alive(), 350u);
  std::vector<float> x(snow.live(Attribute::px).begin(), snow.live(Attribute::px).end());
  std::vector<float> z(snow.live(Attribute::pz).begin(), snow.live(Attribute::pz).end());
  for (std::size_t i = 0; i < snow.alive(); ++i) {
    ASSERT_NEAR(snow.column(Attribute::py)[i], 0.0f, 1e-3f) << "flake " << i << " is not on the ground";
    ASSERT_EQ(snow.column(Attribute::vx)[i], 0.0f);
    ASSERT_EQ(snow.column(Attribute::vz)[i], 0.0f);
  }
  run(world, 3.0);  // gusts come and go; nobody dies yet (lifetimes 14-16 s), so indices hold
  ASSERT_EQ(snow.alive(), x.size());
  for (std::size_t i = 0; i < snow.alive(); ++i) {
    ASSERT_EQ(snow.column(Attribute::px)[i], x[i]) << "flake " << i << " slid";
    ASSERT_EQ(snow.column(Attribute::pz)[i], z[i]) << "flake " << i << " slid";
    ASSERT_NEAR(snow.column(Attribute::py)[i], 0.0f, 1e-3f);
  }
}

TEST(EffectPresets, SmokesMeanHeightRises) {
  World world = world_of(R"({"type": "smoke", "position": [0, 1, 0], "rate": 200})");
  double previous = 1.0;
  for (int second = 1; second <= 4; ++second) {
    run(world, 1.0);
    const ParticlePool& smoke = pool_of(world);
    double mean = 0.0;
    for (float y : smoke.live(Attribute::py)) mean += y;
    mean /= static_cast<double>(smoke.alive());
    // The plume grows upwards as it fills: its mean height climbs second after second.
    EXPECT_GT(mean, previous + 0.2) << "after " << second << " s";
    previous = mean;
  }
  // Older puffs are larger and fainter, as the look says.
  const ParticlePool& smoke = pool_of(world);
  EXPECT_GT(*std::max_element(smoke.live(Attribute::size).begin(), smoke.live(Attribute::size).end()), 1.0f);
}

TEST(EffectPresets, FireBurnsOutWithinItsLifetime) {
  // Lifetimes at most 0.9 s: 0.9 s after the fire stops emitting, nothing is left.
  World world = world_of(R"({"type": "fire", "end": 0.5, "rate": 2000})");
  run(world, 0.5);
  const auto fire = [&world] { return world.slot_stats(0); };
  ASSERT_GT(fire().alive, 500u);
  for (std::size_t i = 0; i < fire().alive; ++i) {
    const ParticlePool& pool = pool_of(world);
    ASSERT_LT(pool.column(Attribute::age)[i], pool.column(Attribute::lifetime)[i]);
    ASSERT_LE(pool.column(Attribute::lifetime)[i], 0.9f);
  }
  run(world, 0.9 + world.dt());
  EXPECT_EQ(fire().alive, 0u);
  EXPECT_EQ(fire().stage, EffectStage::finished);
  EXPECT_EQ(fire().bytes, 0u);
  EXPECT_EQ(fire().spawned, 1000u);  // 2000 /s for 0.5 s
}

TEST(EffectPresets, ARocketBurstsIntoExactlyItsSparks) {
  // One rocket (a burst of one at 0 s), fuse 1 s, 137 sparks.
  World world = world_of(R"({"type": "fireworks", "rate": 0, "bursts": [{"time": 0, "count": 1}],
                             "lifetime": 1, "sparks": 137, "spark_lifetime": [2, 3]})");
  run(world, 0.5);
  EXPECT_EQ(pool_of(world, 0, 0).alive(), 1u);
  EXPECT_EQ(pool_of(world, 0, 1).alive(), 0u);
  const float rocket_vy = pool_of(world, 0, 0).column(Attribute::vy)[0];
  EXPECT_GT(rocket_vy, 5.0f);
  run(world, 0.6);
  EXPECT_EQ(pool_of(world, 0, 0).alive(), 0u);
  const ParticlePool& sparks = pool_of(world, 0, 1);
  ASSERT_EQ(sparks.alive(), 137u);
  EXPECT_EQ(world.slot_stats(0).spawned, 138u);
  // The shell flies out around the rocket and carries 0.3 of its upward speed.
  double mean_vy = 0.0;
  for (float vy : sparks.live(Attribute::vy)) mean_vy += vy / 137.0;
  EXPECT_GT(mean_vy, 0.0);
  // Sparks fade out within their lives.
  const float alpha_at_burst = sparks.column(Attribute::alpha)[0];
  run(world, 1.8);  // none has died yet (lifetimes from 2 s), so slot 0 holds the same spark
  EXPECT_LT(sparks.column(Attribute::alpha)[0], alpha_at_burst);
  run(world, 1.2);
  EXPECT_EQ(world.slot_stats(0).alive, 0u);
}

TEST(EffectPresets, AGravityInTheSceneReplacesThePresetsOwnSoFlakesAndRocketsFallAtOneG) {
  // Flakes and rockets without drag, spawned at rest high up, fall freely: symplectic Euler
  // adds g dt to v each step, so the acceleration measured between two steps is g. Before
  // the rule the scene's gravity added to the preset's own and it measured 2 g. Where the
  // scene lists none, the preset's own acts.
  const std::string effects =
      R"({"type": "snow", "name": "flakes", "position": [0, 100, 0], "rate": 0, "bursts": [{"time": 0, "count": 8}],
          "shape": {"type": "point"}, "speed": 0, "drag": 0, "ground": null},
         {"type": "fireworks", "name": "show", "position": [0, 100, 0], "rate": 0,
          "bursts": [{"time": 0, "count": 4}], "speed": 0, "rocket_drag": 0})";
  for (const char* forces : {R"("forces": [{"type": "gravity", "g": [0, -9.81, 0]}], )", ""}) {
    World world = world_of(effects, 1, std::string(R"("dt": 0.001, )") + forces);
    run(world, 0.02);
    std::vector<float> v1;
    for (const Effect& e : WorldAccess::impl(world).effects()) v1.push_back(e.system()->pool().column(Attribute::vy)[0]);
    const int steps = 40;  // well inside the rockets' fuse, 1.2 s at the least
    for (int i = 0; i < steps; ++i) world.step();
    for (std::size_t k = 0; k < world.slot_count(); ++k) {
      const ParticlePool& pool = pool_of(world, k);
      ASSERT_GT(pool.alive(), 0u) << world.slot_stats(k).name;
      const double a = (pool.column(Attribute::vy)[0] - v1[k]) / (steps * world.dt());
      EXPECT_NEAR(a, -9.81, 1e-3) << world.slot_stats(k).name << " with \"" << forces << "\"";
    }
  }
}

// One shell bursts 0.5 m over a frictionless floor at under 0.5 m/s, so its 80 sparks land
// within ~0.3 m of one point. With spark_separation (r = 0.15 m, 100 N: a spark stacked on
// another would sink 9.81 / 100 of r, and a frictionless floor lets it slide off) they spread
// until every two are at least 0.8 r apart; without it they stay heaped, closer than that.
float settled_sparks_closest_pair(const std::string& separation) {
  World world = world_of(R"({"type": "fireworks", "position": [0, 0.5, 0], "shape": {"type": "point"},
                             "rate": 0, "bursts": [{"time": 0, "count": 1}], "lifetime": 0.05, "speed": [0, 0],
                             "sparks": 80, "spark_speed": [0.2, 0.5], "spark_inherit": 0,
                             "spark_lifetime": [30, 30], "spark_drag": 2)" +
                             separation + "}",
                         2, R"("planes": [{"point": [0, 0, 0], "normal": [0, 1, 0], "restitution": 0}],)");
  run(world, 6.0);
  const ParticlePool& sparks = pool_of(world, 0, 1);
  EXPECT_EQ(sparks.alive(), 80u);
  const auto x = sparks.live(Attribute::px), y = sparks.live(Attribute::py), z = sparks.live(Attribute::pz);
  const auto vx = sparks.live(Attribute::vx), vy = sparks.live(Attribute::vy), vz = sparks.live(Attribute::vz);
  float closest = INFINITY, fastest = 0.0f;
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_LT(y[i], 0.05f);  // on the floor
    fastest = std::max(fastest, std::hypot(vx[i], vy[i], vz[i]));
    for (std::size_t j = i + 1; j < x.size(); ++j) closest = std::min(closest, std::hypot(x[i] - x[j], y[i] - y[j], z[i] - z[j]));
  }
  EXPECT_LT(fastest, 0.05f);  // settled
  return closest;
}

TEST(EffectPresets, SparksWithSeparationSettleOnTheGroundAtLeastFourFifthsOfTheRadiusApart) {
  EXPECT_GE(settled_sparks_closest_pair(R"(, "spark_separation": {"radius": 0.15, "stiffness": 100})"), 0.8f * 0.15f);
  EXPECT_LT(settled_sparks_closest_pair(""), 0.8f * 0.15f);
}

// One shell of 100 sparks bursts 1 m over a ground plane at 2 to 3 m/s and no drag; the sparks
// live 10 s, so every spark that goes is one that landed. `reaction` is the entry's
// spark_on_collision, if any.
World landing_shell(const std::string& reaction, int threads = 2) {
  return world_of(R"({"type": "fireworks", "position": [0, 1, 0], "shape": {"type": "point"},
                      "rate": 0, "bursts": [{"time": 0, "count": 1}], "lifetime": 0.05, "speed": [0, 0],
                      "sparks": 100, "spark_speed": [2, 3], "spark_inherit": 0, "spark_lifetime": [10, 10],
                      "spark_drag": 0)" + reaction + "}",
                  threads, R"("planes": [{"point": [0, 0, 0], "normal": [0, 1, 0], "restitution": 0}],)");
}

std::size_t layer_count(const World& world) { return WorldAccess::impl(world).effects()[0].layers().size(); }

TEST(EffectPresets, SparksOnCollisionDieOnTheGroundAndThrowEmbersOffItWithinTheCone) {
  World world = landing_shell(R"(, "spark_on_collision": {"spawn": "embers", "count": 2, "kill": true,
                                   "speed": [1, 2], "spread": 30, "lifetime": [0.05, 0.05]})");
  ASSERT_EQ(layer_count(world), 3u);
  EXPECT_EQ(WorldAccess::impl(world).effects()[0].layers()[2].blueprint.name, "embers");
  // The rocket still bursts into the sparks' layer, and none has landed yet: the fastest,
  // fired straight down, reaches the ground after about 0.2 s.
  run(world, 0.1);
  ASSERT_EQ(pool_of(world, 0, 1).alive(), 100u);
  EXPECT_EQ(pool_of(world, 0, 2).alive(), 0u);
  const float cos_spread = std::cos(30.0f * 3.14159265f / 180.0f);
  std::size_t landed = 0;
  for (int s = 0; s < 480; ++s) {
    const std::size_t before = pool_of(world, 0, 1).alive();
    world.step();
    const ParticlePool& sparks = pool_of(world, 0, 1);
    for (float y : sparks.live(Attribute::py)) ASSERT_GT(y, -1e-5f);
    const std::size_t died = before - sparks.alive();
    landed += died;
    if (died == 0) continue;
    // The embers spawned this step are the newest two per landing, not yet stepped: on the
    // ground, flying off at 1 to 2 m/s within 30 degrees of the plane's normal.
    const ParticlePool& embers = pool_of(world, 0, 2);
    ASSERT_GE(embers.alive(), 2 * died);
    const auto y = embers.live(Attribute::py), vx = embers.live(Attribute::vx), vy = embers.live(Attribute::vy),
               vz = embers.live(Attribute::vz);
    for (std::size_t i = embers.alive() - 2 * died; i < embers.alive(); ++i) {
      EXPECT_NEAR(y[i], 0.0f, 1e-5f);
      const float speed = std::hypot(vx[i], vy[i], vz[i]);
      EXPECT_GE(speed, 1.0f - 1e-5f);
      EXPECT_LE(speed, 2.0f + 1e-5f);
      EXPECT_GE(vy[i] / speed, cos_spread - 1e-5f);
    }
  }
  // Within 2 s every spark has landed and died; each threw off two embers.
  EXPECT_EQ(landed, 100u);
  EXPECT_EQ(pool_of(world, 0, 1).alive(), 0u);
  EXPECT_EQ(world.slot_stats(0).spawned, 1u + 100u + 200u);
}

TEST(EffectPresets, WithoutSparkOnCollisionSparksLandAndStayWithNoThirdLayer) {
  World world = landing_shell("");
  EXPECT_EQ(layer_count(world), 2u);
  run(world, 2.1);
  const ParticlePool& sparks = pool_of(world, 0, 1);
  ASSERT_EQ(sparks.alive(), 100u);
  for (float y : sparks.live(Attribute::py)) EXPECT_NEAR(y, 0.0f, 1e-3f);  // landed, alive
  EXPECT_EQ(world.slot_stats(0).spawned, 101u);
  // A null spark_on_collision is none: the same particles, bit for bit.
  World explicit_none = landing_shell(R"(, "spark_on_collision": null)");
  EXPECT_EQ(layer_count(explicit_none), 2u);
  run(explicit_none, 2.1);
  EXPECT_EQ(explicit_none.state_hash(), world.state_hash());
}

// About twenty shells of 300 sparks over the ground, each spark landing throwing off three embers
// that bounce about under gravity: thousands in each pool, so threads share the chunks.
std::string fireworks_with_embers_state(int threads) {
  World world = world_of(R"({"type": "fireworks", "position": [0, 1, 0], "rate": 20, "end": 1, "lifetime": [0.05, 0.1],
                             "speed": [0, 1], "sparks": 300, "spark_speed": [2, 4], "spark_lifetime": [10, 10],
                             "spark_on_collision": {"spawn": "embers", "count": 3, "kill": true, "speed": [0.5, 2],
                                                    "spread": 60, "lifetime": [1, 2]}})",
                         threads, R"("planes": [{"point": [0, 0, 0], "normal": [0, 1, 0], "restitution": 0.3}],)");
  run(world, 1.0);
  EXPECT_GT(pool_of(world, 0, 1).alive(), 2 * kChunk) << threads << " threads";
  EXPECT_GT(pool_of(world, 0, 2).alive(), 2 * kChunk) << threads << " threads";
  return world.state_hash();
}

TEST(EffectPresets, SparksOnCollisionGiveTheSameParticlesAtOneAndTwoThreads) {
  EXPECT_EQ(fireworks_with_embers_state(2), fireworks_with_embers_state(1));
}

TEST(EffectPresets, APoolNeverExceedsItsCapacityAndCountsWhatItDropped) {
  World world = world_of(R"({"type": "fire", "rate": 5000, "max_particles": 600})");
  std::size_t most = 0;
  for (int i = 0; i < 240; ++i) {
    world.step();
    most = std::max(most, world.slot_stats(0).alive);
    ASSERT_LE(world.slot_stats(0).alive, 600u);
  }
  EXPECT_EQ(pool_of(world).capacity(), 600u);
  EXPECT_EQ(most, 600u);
  const auto fire = [&world] { return world.slot_stats(0); };
  EXPECT_GT(fire().overflowed, 0u);
  // Every spawn asked for was either made or counted as dropped.
  EXPECT_NEAR(static_cast<double>(fire().spawned + fire().overflowed), 5000.0 * world.time(), 1.0);
}

TEST(EffectPresets, EveryPresetHashesTheSameAtOneTwoAndFourThreads) {
  const char* presets[] = {
      R"({"type": "smoke", "rate": 3000})",
      R"({"type": "fire", "rate": 5000})",
      R"({"type": "snow", "position": [0, 2, 0], "rate": 3000})",
      R"({"type": "fireworks", "rate": 20, "lifetime": [0.2, 0.4], "sparks": 300})",
  };
  for (const char* preset : presets) {
    std::string hashes[3];
    int k = 0;
    for (int threads : {1, 2, 4}) {
      World world = world_of(preset, threads);
      run(world, 1.0);
      ASSERT_GT(world.slot_stats(0).alive, 2 * kChunk) << preset;  // several chunks, so threads share work
      hashes[k++] = world.state_hash();
    }
    EXPECT_EQ(hashes[1], hashes[0]) << preset;
    EXPECT_EQ(hashes[2], hashes[0]) << preset;
  }
}

}  // namespace
}  // namespace plume
