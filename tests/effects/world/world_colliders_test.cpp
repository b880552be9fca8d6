// A host moving a scene collider with a game object, and drawing the colliders, through the
// public API alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

// The highest and the mean vertex of a collider's view, along y.
float top_of(const ColliderView& view) {
  float top = -1e30f;
  for (std::size_t k = 1; k < view.positions.size(); k += 3) top = std::max(top, view.positions[k]);
  return top;
}

TEST(WorldColliders, EachSceneColliderIsDrawnOnItsSurface) {
  World world(parse_scene(R"({"colliders": [
      {"type": "sphere", "name": "rock", "centre": [1, 2, 3], "radius": 0.5},
      {"type": "box", "name": "crate", "centre": [0, 0, 0], "half_extents": [1, 2, 3], "rotation": [0, 1, 0, 30]},
      {"type": "capsule", "name": "log", "a": [0, 0, 0], "b": [2, 0, 0], "radius": 0.25},
      {"type": "sphere", "name": "room", "centre": [0, 0, 0], "radius": 50, "inside": true}]})", "shapes.json"));
  const std::span<const ColliderView> views = world.colliders();
  ASSERT_EQ(views.size(), 4u);
  EXPECT_EQ(views[0].name, "rock");
  const auto each_vertex = [](const ColliderView& v, auto check) {
    for (std::size_t k = 0; k + 2 < v.positions.size(); k += 3) {
      check(v.positions[k], v.positions[k + 1], v.positions[k + 2]);
    }
  };
  each_vertex(views[0], [](float x, float y, float z) {
    EXPECT_NEAR(std::sqrt((x - 1) * (x - 1) + (y - 2) * (y - 2) + (z - 3) * (z - 3)), 0.5f, 1e-5f);
  });
  // The box's eight corners, turned 30 degrees about y: |q| = e in the box's own frame.
  ASSERT_EQ(views[1].positions.size(), 8u * 3u);
  ASSERT_EQ(views[1].triangles.size(), 12u * 3u);
  const float c = std::cos(30.0f * 3.14159265f / 180.0f), s = std::sin(30.0f * 3.14159265f / 180.0f);
  each_vertex(views[1], [&](float x, float y, float z) {
    EXPECT_NEAR(std::abs(c * x - s * z), 1.0f, 1e-5f);
    EXPECT_NEAR(std::abs(y), 2.0f, 1e-5f);
    EXPECT_NEAR(std::abs(s * x + c * z), 3.0f, 1e-5f);
  });
  // The capsule's: a quarter metre from the segment between its ends.
  each_vertex(views[2], [](float x, float y, float z) {
    const float along = std::clamp(x, 0.0f, 2.0f);
    EXPECT_NEAR(std::sqrt((x - along) * (x - along) + y * y + z * z), 0.25f, 1e-5f);
  });
  for (const ColliderView& v : views.first(3)) {
    EXPECT_GT(v.triangles.size(), 0u) << v.name;
    for (const std::uint32_t corner : v.triangles) EXPECT_LT(3u * corner, v.positions.size()) << v.name;
  }
  EXPECT_TRUE(views[3].triangles.empty()) << "a container is a room, not drawn";
}

// A lift rising at 0.5 m/s from y = 0, and a drop that appears at 1 s, 2 m over it: the drop
// lands on the lift where it has risen to, and the view shows the lift there too.
constexpr const char* kLift = R"({"colliders": [
    {"type": "box", "name": "lift", "centre": [0, -0.1, 0], "half_extents": [2, 0.1, 2], "velocity": [0, 0.5, 0],
     "restitution": 0}],
  "effects": [{"type": "snow", "name": "drop", "start": 1, "position": [0, 2, 0], "shape": {"type": "point"},
               "rate": 0, "bursts": [{"time": 0, "count": 1}], "lifetime": 100, "speed": [0, 0], "spread": 0,
               "drag": 0, "turbulence": 0, "ground": null}]})";

TEST(WorldColliders, AnEffectThatStartsLaterMeetsAMovingColliderWhereItHasMoved) {
  World world(parse_scene(kLift, "lift.json"), {.threads = 1});
  const int steps = 600;  // 2.5 s at 1/240 s
  for (int s = 0; s < steps; ++s) world.step();
  const float lift_top = 0.5f * static_cast<float>(world.time());
  EXPECT_NEAR(top_of(world.colliders()[0]), lift_top, 1e-3f) << "the view rose with the lift";
  ASSERT_EQ(world.particles().size(), 1u);
  EXPECT_NEAR(world.particles()[0].y[0], lift_top, 2e-3f) << "the drop rides on the lift's top";
}

}  // namespace
}  // namespace plume
