// A game reading the impacts on colliders and planes through the public API: where, along
// which normal and how hard particles hit, which scene collider or plane, the per-step budget
// and drop count, the speed relative to a moving collider's surface, and on_collision's
// splash, kill and stick.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <plume/world.hpp>

namespace plume {
namespace {

// Drops at rest above a 1 m rock at the origin, at (x, 2 + i / 10, 0) for x = -0.6 ... 0.6.
constexpr const char* kRock = R"({"dt": 0.001, "collision_events": {"budget": 100},
  "colliders": [{"type": "sphere", "name": "rock", "centre": [0, 0, 0], "radius": 1, "restitution": 0}],
  "effects": [{"type": "particles", "name": "drops", "forces": [{"type": "gravity", "g": [0, -9.81, 0]}],
               "particles": [{"x": [-0.6, 2.0, 0]}, {"x": [-0.3, 2.1, 0]}, {"x": [0, 2.2, 0]},
                             {"x": [0.3, 2.3, 0]}, {"x": [0.6, 2.4, 0]}]}]})";

TEST(WorldCollisionEvents, DropsFallingOnARockHitWhereAndAsHardAsTheFallSays) {
  World world(parse_scene(kRock, "rock.json"), {.threads = 2});
  const ColliderHandle rock = world.find_collider("rock");
  std::vector<CollisionEvent> hits;
  for (int s = 0; s < 800; ++s) {
    world.step();
    EXPECT_EQ(world.collisions_dropped(), 0u);
    hits.insert(hits.end(), world.collisions().begin(), world.collisions().end());
  }
  ASSERT_EQ(hits.size(), 5u);
  for (const CollisionEvent& e : hits) {
    const auto i = static_cast<float>(e.particle);
    const float x = 0.3f * i - 0.6f, y = std::sqrt(1.0f - x * x);
    EXPECT_EQ(e.collider, rock);
    EXPECT_EQ(e.effect, world.find("drops"));
    // Where the step crossed the surface, or ended within epsilon (1 mm) of it.
    const float r = std::sqrt(e.position.x * e.position.x + e.position.y * e.position.y + e.position.z * e.position.z);
    EXPECT_NEAR(e.position.x, x, 1e-5f);
    EXPECT_GE(r, 1.0f - 1e-5f);
    EXPECT_LE(r, 1.0f + 1e-3f + 1e-5f);
    EXPECT_NEAR(e.normal.x, x, 1e-3f);
    EXPECT_NEAR(e.normal.y, y, 1e-3f);
    // |V_N| = sqrt(2 g h) n_y, the step's end velocity at most g dt ahead.
    const float expected = std::sqrt(2.0f * 9.81f * (2.0f + 0.1f * i - y)) * y;
    EXPECT_NEAR(e.speed, expected, 9.81f * 0.001f + 1e-3f);
    EXPECT_GT(e.time, std::sqrt(2.0 * (2.0 + 0.1 * i - y) / 9.81) - 0.002);
  }
}

TEST(WorldCollisionEvents, DropsFallingOnTheGroundPlaneReportItAsAPlane) {
  World world(parse_scene(R"({"dt": 0.001, "collision_events": {"budget": 100},
    "planes": [{"point": [0, 0, 0], "normal": [0, 1, 0], "restitution": 0}],
    "colliders": [{"type": "sphere", "name": "rock", "centre": [50, 0, 0], "radius": 1}],
    "effects": [{"type": "particles", "name": "drops", "forces": [{"type": "gravity", "g": [0, -9.81, 0]}],
                 "particles": [{"x": [0, 1, 0]}, {"x": [1, 1.5, 2]}]}]})", "ground.json"),
              {.threads = 2});
  std::vector<CollisionEvent> hits;
  for (int s = 0; s < 800; ++s) {
    world.step();
    hits.insert(hits.end(), world.collisions().begin(), world.collisions().end());
  }
  ASSERT_EQ(hits.size(), 2u);
  for (const CollisionEvent& e : hits) {
    const float x = e.particle == 0 ? 0.0f : 1.0f, z = e.particle == 0 ? 0.0f : 2.0f;
    const float h = e.particle == 0 ? 1.0f : 1.5f;
    EXPECT_TRUE(e.plane);
    EXPECT_EQ(e.shape, 0u);
    EXPECT_FALSE(e.collider) << "a plane is not a collider";
    EXPECT_EQ(e.effect, world.find("drops"));
    EXPECT_NEAR(e.position.x, x, 1e-5f);
    EXPECT_NEAR(e.position.y, 0.0f, 1e-6f);
    EXPECT_NEAR(e.position.z, z, 1e-5f);
    EXPECT_NEAR(e.normal.y, 1.0f, 1e-6f);
    EXPECT_NEAR(e.speed, std::sqrt(2.0f * 9.81f * h), 9.81f * 0.001f + 1e-3f);
  }
}

// A slab rising at 2 m/s into drops at rest: ten of a first effect at heights 1.0 ... 1.9 m,
// five of a second at 1.0 ... 1.4, so that the slab's top, from y = 0, meets one of each a
// step apart from 0.5 s on, and from 0.75 s the first effect's alone.
constexpr const char* kSlab = R"({"collision_events": {"budget": 1},
  "colliders": [{"type": "box", "name": "slab", "centre": [0, -0.1, 0], "half_extents": [10, 0.1, 10],
                 "velocity": [0, 2, 0], "restitution": 0}],
  "effects": [{"type": "particles", "name": "first",
               "particles": [{"x": [0, 1.0, 0]}, {"x": [0.1, 1.1, 0]}, {"x": [0.2, 1.2, 0]}, {"x": [0.3, 1.3, 0]},
                             {"x": [0.4, 1.4, 0]}, {"x": [0.5, 1.5, 0]}, {"x": [0.6, 1.6, 0]}, {"x": [0.7, 1.7, 0]},
                             {"x": [0.8, 1.8, 0]}, {"x": [0.9, 1.9, 0]}]},
              {"type": "particles", "name": "second",
               "particles": [{"x": [0, 1.0, 1]}, {"x": [0.1, 1.1, 1]}, {"x": [0.2, 1.2, 1]}, {"x": [0.3, 1.3, 1]},
                             {"x": [0.4, 1.4, 1]}]}]})";

TEST(WorldCollisionEvents, AStepKeepsItsBudgetInSlotOrderAndCountsTheRest) {
  World world(parse_scene(kSlab, "slab.json"), {.threads = 2});
  std::size_t kept = 0;
  std::uint64_t dropped = 0;
  std::size_t first_effect = 0;
  for (int s = 0; s < 240; ++s) {
    world.step();
    ASSERT_LE(world.collisions().size(), 1u);
    for (const CollisionEvent& e : world.collisions()) {
      EXPECT_NEAR(e.speed, 2.0f, 1e-3f);  // relative to the rising surface
      EXPECT_NEAR(e.normal.y, 1.0f, 1e-6f);
      EXPECT_EQ(e.collider, world.find_collider("slab"));
      first_effect += e.effect == world.find("first") ? 1 : 0;
    }
    kept += world.collisions().size();
    dropped += world.collisions_dropped();
  }
  // In the five steps both effects are hit, the first (in slot order) is kept.
  EXPECT_EQ(kept, 10u);
  EXPECT_EQ(dropped, 5u);
  EXPECT_EQ(first_effect, 10u);
}

TEST(WorldCollisionEvents, AnAdvanceReportsEveryStepsImpactsEachUpToTheBudget) {
  World world(parse_scene(kSlab, "slab.json"), {.threads = 1});
  std::size_t total = 0;
  std::uint64_t dropped = 0;
  for (int frame = 0; frame < 60; ++frame) {
    world.advance(1.0 / 60.0);  // four steps, each keeping one impact at most
    EXPECT_LE(world.collisions().size(), 4u);
    for (std::size_t k = 1; k < world.collisions().size(); ++k) {
      EXPECT_LE(world.collisions()[k - 1].time, world.collisions()[k].time);
    }
    total += world.collisions().size();
    dropped += world.collisions_dropped();
  }
  EXPECT_EQ(total + dropped, 15u);
}

TEST(WorldCollisionEvents, WithoutABudgetTheWorldReportsNone) {
  World world(parse_scene(R"({"colliders": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1}],
    "effects": [{"type": "particles", "particles": [{"x": [0, 1.5, 0], "v": [0, -5, 0]}]}]})", "quiet.json"));
  for (int s = 0; s < 60; ++s) {
    world.step();
    EXPECT_TRUE(world.collisions().empty());
    EXPECT_EQ(world.collisions_dropped(), 0u);
  }
}

// Rain from a point 1 m over a slab, straight down at 4 m/s: every drop dies on impact and
// throws up three droplets within 30 degrees of the normal at 1 to 2 m/s.
constexpr const char* kSplash = R"({"collision_events": {"budget": 1000},
  "colliders": [{"type": "box", "name": "slab", "centre": [0, -0.1, 0], "half_extents": [10, 0.1, 10]}],
  "effects": [{"type": "snow", "name": "rain", "position": [0, 1, 0], "rate": 240, "lifetime": 5, "ground": null,
               "shape": {"type": "point"}, "direction": [0, -1, 0], "speed": 4, "spread": 0,
               "gravity": [0, -9.81, 0], "drag": 0, "turbulence": 0, "lift": 0,
               "on_collision": {"spawn": "splash", "count": 3, "speed": [1, 2], "spread": 30,
                                "kill": true, "lifetime": [0.05, 0.05]}}]})";

const ParticleView* layer(const World& world, std::string_view name) {
  for (const ParticleView& view : world.particles()) {
    if (view.layer_name == name) return &view;
  }
  return nullptr;
}

TEST(WorldCollisionEvents, OnCollisionKillsTheDropAndSplashesAtTheContact) {
  World world(parse_scene(kSplash, "splash.json"), {.threads = 2});
  std::size_t impacts = 0;
  for (int s = 0; s < 240; ++s) {
    world.step();
    const std::size_t hits = world.collisions().size();
    impacts += hits;
    const ParticleView* splash = layer(world, "splash");
    if (hits == 0) continue;
    ASSERT_NE(splash, nullptr);
    // The droplets spawned this step are the newest three per impact, not yet stepped:
    // at the contact, flying off within the cone.
    ASSERT_GE(splash->count, 3 * hits);
    for (std::size_t i = splash->count - 3 * hits; i < splash->count; ++i) {
      EXPECT_NEAR(splash->y[i], 0.0f, 1e-5f);
      const float speed = std::sqrt(splash->vx[i] * splash->vx[i] + splash->vy[i] * splash->vy[i] +
                                    splash->vz[i] * splash->vz[i]);
      EXPECT_GE(speed, 1.0f - 1e-5f);
      EXPECT_LE(speed, 2.0f + 1e-5f);
      EXPECT_GE(splash->vy[i] / speed, std::cos(30.0f * 3.14159265f / 180.0f) - 1e-5f);
    }
  }
  // A drop falls 1 m in about 0.2 s: one a step from then on, each dying as it lands.
  EXPECT_GT(impacts, 150u);
  const ParticleView* rain = layer(world, "snow");
  ASSERT_NE(rain, nullptr);
  for (std::size_t i = 0; i < rain->count; ++i) EXPECT_GT(rain->y[i], -1e-5f);
  EXPECT_LT(rain->count, 60u);  // the ones in the air
}

// Snow with "on_collision": {"stick": true}, blown along x at 2 m/s from 1 m over a ground
// that `ground` (JSON keys) makes: after 3 s over a hundred flakes lie on it, still, where they
// landed (the wind no longer carries them), none below it.
void snow_sticks_on(const std::string& ground) {
  World world(parse_scene("{" + ground + R"(,
    "effects": [{"type": "snow", "position": [0, 1, 0], "rate": 100, "lifetime": 100, "wind": [2, 0, 0], "ground": null,
                 "on_collision": {"stick": true}}]})", "settle.json"),
              {.threads = 2});
  for (int s = 0; s < 720; ++s) world.step();
  ASSERT_EQ(world.particles().size(), 1u);
  const ParticleView& snow = world.particles()[0];
  std::size_t landed = 0;
  for (std::size_t i = 0; i < snow.count; ++i) {
    if (snow.y[i] > 1e-3f) continue;
    ++landed;
    EXPECT_GT(snow.y[i], -1e-6f);
    EXPECT_EQ(snow.vx[i], 0.0f);
    EXPECT_EQ(snow.vy[i], 0.0f);
    EXPECT_EQ(snow.vz[i], 0.0f);
  }
  EXPECT_GT(landed, 100u);
}

TEST(WorldCollisionEvents, OnCollisionStickHoldsSnowWhereItLands) {
  snow_sticks_on(R"("colliders": [{"type": "box", "centre": [0, -0.1, 0], "half_extents": [100, 0.1, 100]}])");
}

TEST(WorldCollisionEvents, OnCollisionStickHoldsSnowWhereItLandsOnTheGroundPlane) {
  snow_sticks_on(R"("planes": [{"point": [0, 0, 0], "normal": [0, 1, 0]}])");
}

std::vector<CollisionEvent> rainy_collisions(int threads) {
  // 0.625 s: the rain lands from 0.55 s on.
  Scene scene = load_scene(std::string(PLUME_SCENES_DIR) + "/colliders.json");
  World world(std::move(scene), {.threads = threads});
  std::vector<CollisionEvent> all;
  for (int s = 0; s < 150; ++s) {
    world.step();
    all.insert(all.end(), world.collisions().begin(), world.collisions().end());
  }
  return all;
}

TEST(WorldCollisionEvents, TheCollidersSceneReportsTheSameImpactsAtOneTwoAndSevenThreads) {
  const std::vector<CollisionEvent> serial = rainy_collisions(1);
  ASSERT_GT(serial.size(), 100u);
  for (const int threads : {2, 7}) {
    const std::vector<CollisionEvent> parallel = rainy_collisions(threads);
    ASSERT_EQ(parallel.size(), serial.size()) << threads << " threads";
    for (std::size_t k = 0; k < serial.size(); ++k) {
      const CollisionEvent &a = serial[k], &b = parallel[k];
      ASSERT_TRUE(a.effect == b.effect && a.collider == b.collider && a.layer == b.layer && a.particle == b.particle &&
                  a.time == b.time && a.speed == b.speed && a.position == b.position && a.normal == b.normal)
          << threads << " threads, event " << k;
    }
  }
}

}  // namespace
}  // namespace plume
