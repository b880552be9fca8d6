// A host moving a scene collider with a game object, through the public API alone.
#include <gtest/gtest.h>

#include <stdexcept>

#include <plume/world.hpp>

namespace plume {
namespace {

// Two drops falling at 10 m/s, one above x = 3 and one above x = 0, and a bouncing sphere
// of radius 0.5 the scene puts under the second.
constexpr const char* kScene = R"({"colliders": [
    {"type": "sphere", "name": "paddle", "centre": [0, 1, 0], "radius": 0.5, "restitution": 1}],
  "effects": [{"type": "particles", "name": "drops",
               "particles": [{"x": [3, 3, 0], "v": [0, -10, 0]}, {"x": [0, 3, 0], "v": [0, -10, 0]}]}]})";

// The drops' heights and vertical speeds after 0.3 s, once the paddle is wherever `place` put it.
template <class Place>
ParticleView after_fall(World& world, Place place) {
  place(world);
  for (int s = 0; s < 72; ++s) world.step();  // 0.3 s at 1/240 s
  EXPECT_EQ(world.particles().size(), 1u);
  return world.particles()[0];
}

TEST(WorldColliders, AMovedSphereDeflectsParticlesWhereItIsNow) {
  World world(parse_scene(kScene, "paddle.json"), {.threads = 1});
  const ParticleView drops = after_fall(world, [](World& w) {
    const ColliderHandle paddle = w.find_collider("paddle");
    ASSERT_TRUE(paddle);
    ASSERT_TRUE(w.move_collider(paddle, {3.0f, 1.0f, 0.0f}));
  });
  // The drop above x = 3 met the paddle's top at y = 1.5 after 0.15 s and came back up as
  // fast; the one above x = 0 fell through where the paddle was, 3 m in 0.3 s.
  ASSERT_EQ(drops.count, 2u);
  EXPECT_GT(drops.vy[0], 9.0f);
  EXPECT_NEAR(drops.y[0], 3.0f, 0.1f);
  EXPECT_LT(drops.vy[1], -9.0f);
  EXPECT_NEAR(drops.y[1], 0.0f, 0.01f);
}

TEST(WorldColliders, WhereTheSceneLeftItTheSphereDeflectsTheOtherDrop) {
  World world(parse_scene(kScene, "paddle.json"), {.threads = 1});
  const ParticleView drops = after_fall(world, [](World&) {});
  EXPECT_LT(drops.vy[0], -9.0f);
  EXPECT_GT(drops.vy[1], 9.0f);
}

TEST(WorldColliders, AMovingTurnedBoxHitsWithItsSurfaceVelocity) {
  // A floor 0.2 m thick, turned a quarter about z, stands as a wall at x = 3.5 moving at
  // +2 m/s. A drop meeting it at 10 m/s: V = 10 - 2, V' = -V (k_r = 1), v' = -8 + 2 = -6.
  World world(parse_scene(R"({"colliders": [
      {"type": "box", "name": "bat", "centre": [0, -5, 0], "half_extents": [2, 0.1, 2], "restitution": 1}],
    "effects": [{"type": "particles", "particles": [{"x": [2, 0, 0], "v": [10, 0, 0]}]}]})", "bat.json"),
              {.threads = 1});
  const ColliderHandle bat = world.find_collider("bat");
  ASSERT_TRUE(bat);
  ASSERT_TRUE(world.move_collider(bat, {3.5f, 0.0f, 0.0f}, {0.70710678f, 0.0f, 0.0f, 0.70710678f}, {2.0f, 0.0f, 0.0f}));
  for (int s = 0; s < 72; ++s) world.step();  // 0.3 s: met after 0.175 s
  ASSERT_EQ(world.particles().size(), 1u);
  EXPECT_NEAR(world.particles()[0].vx[0], -6.0f, 1e-3f);
}

TEST(WorldColliders, AnUnknownNameGivesANullHandleThatMovesNothing) {
  World world(parse_scene(kScene, "paddle.json"));
  EXPECT_FALSE(world.find_collider("bat"));
  EXPECT_FALSE(world.find_collider(""));
  EXPECT_FALSE(world.move_collider(ColliderHandle{}, {3.0f, 1.0f, 0.0f}));
  EXPECT_FALSE(world.move_collider(ColliderHandle(7), {3.0f, 1.0f, 0.0f}));
  EXPECT_THROW(world.move_collider(world.find_collider("paddle"), {3.0f, 1.0f, 0.0f}, {0, 0, 0, 0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace plume
