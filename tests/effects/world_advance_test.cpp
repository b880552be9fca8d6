// World::advance steps at the scene's fixed dt, carries leftover time between frames, and
// caps the steps per call, counting the time it drops.
#include <gtest/gtest.h>

#include <cmath>

#include "effects/scene.hpp"
#include "effects/world.hpp"

namespace plume {
namespace {

Scene scene_with_dt(double dt) {
  Scene scene = parse_scene(R"({"effects": [{"type": "particles", "particles": [{}]}]})", "advance.json");
  scene.dt = dt;
  return scene;
}

TEST(WorldAdvance, WholeFramesTakeWholeSteps) {
  World world(scene_with_dt(1.0 / 240.0), {.threads = 1});
  for (int frame = 0; frame < 60; ++frame) EXPECT_EQ(world.advance(1.0 / 60.0), 4u) << frame;
  EXPECT_EQ(world.steps_taken(), 240u);
  EXPECT_NEAR(world.time(), 1.0, 1e-12);
  EXPECT_EQ(world.dropped_time(), 0.0);
}

TEST(WorldAdvance, LeftoverTimeIsCarriedToTheNextFrame) {
  World world(scene_with_dt(0.01), {.threads = 1});
  std::size_t steps = 0;
  for (int frame = 0; frame < 100; ++frame) steps += world.advance(0.025);  // 2.5 steps a frame
  EXPECT_EQ(steps, 250u);
  EXPECT_NEAR(world.pending_time(), 0.0, 1e-9);
  EXPECT_EQ(world.advance(0.004), 0u);  // not yet a step's worth
  EXPECT_NEAR(world.pending_time(), 0.004, 1e-9);
  EXPECT_EQ(world.advance(0.006), 1u);
}

TEST(WorldAdvance, ALongStallIsCappedAndTheDroppedTimeCounted) {
  World world(scene_with_dt(0.01), {.threads = 1, .max_steps_per_advance = 5});
  EXPECT_EQ(world.advance(1.0), 5u);
  EXPECT_NEAR(world.dropped_time(), 0.95, 1e-9);
  EXPECT_LT(world.pending_time(), 0.01);
  EXPECT_EQ(world.advance(0.02), 2u);  // back to real time, no backlog
  EXPECT_NEAR(world.time(), 0.07, 1e-9);
}

TEST(WorldAdvance, RejectsNonsense) {
  EXPECT_THROW(World(scene_with_dt(0.01), {.max_steps_per_advance = 0}), std::invalid_argument);
  World world(scene_with_dt(0.01), {.threads = 1});
  EXPECT_THROW(world.advance(-1.0), std::invalid_argument);
  EXPECT_THROW(world.advance(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace plume
