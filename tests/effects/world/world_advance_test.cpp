// World::advance steps at the scene's fixed dt, carries leftover time between frames, and
// caps the steps per call, counting the time it drops.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include <plume/world.hpp>

namespace plume {
namespace {

Scene scene_with_dt(double dt) {
  Scene scene = parse_scene(R"({"effects": [{"type": "particles", "particles": [{}]}]})", "advance.json");
  scene.set_dt(dt);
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

// Frames of 1/30, 1/48, 1/80 and 1/120 s in an irregular order, summing to 2 s, step the
// same 480 steps of 1/240 s as 120 frames of 1/60 s: the same state, bit for bit.
TEST(WorldAdvance, VariableFrameTimesGiveTheStateOfASteadyRate) {
  const char* const scene = R"({"effects": [{"type": "smoke", "rate": 300}, {"type": "fireworks", "rate": 3}]})";
  World steady(parse_scene(scene, "frames.json"), {.threads = 1});
  for (int frame = 0; frame < 120; ++frame) steady.advance(1.0 / 60.0);
  World varied(parse_scene(scene, "frames.json"), {.threads = 2});
  const double frames[] = {1.0 / 30.0, 1.0 / 120.0, 1.0 / 48.0, 1.0 / 80.0, 1.0 / 120.0, 1.0 / 30.0, 1.0 / 80.0};
  constexpr int steps_in_cycle = 8 + 2 + 5 + 3 + 2 + 8 + 3;  // 31 steps of 1/240 s
  std::size_t steps = 0;
  for (int cycle = 0; cycle < 480 / steps_in_cycle; ++cycle) {
    for (double frame : frames) steps += varied.advance(frame);
  }
  while (steps < 480) steps += varied.advance(1.0 / 240.0);
  ASSERT_EQ(varied.steps_taken(), steady.steps_taken());
  EXPECT_NEAR(varied.time(), steady.time(), 1e-12);
  EXPECT_GT(steady.alive(), 0u);
  EXPECT_EQ(varied.state_hash(), steady.state_hash());
}

TEST(WorldAdvance, InterpolationIsTheFractionOfAStepOwed) {
  World world(scene_with_dt(0.01), {.threads = 1});
  world.advance(0.025);
  EXPECT_NEAR(world.interpolation(), 0.5, 1e-9);
  world.advance(0.005);
  EXPECT_NEAR(world.interpolation(), 0.0, 1e-9);
}

TEST(WorldAdvance, RunsInTheHostsArena) {
  tbb::task_arena arena(2);
  const char* const scene = R"({"effects": [{"type": "snow", "rate": 3000}]})";
  World hosted(parse_scene(scene, "arena.json"), {.arena = &arena});
  EXPECT_EQ(&hosted.arena(), &arena);
  World own(parse_scene(scene, "arena.json"), {.threads = 1});
  for (int frame = 0; frame < 60; ++frame) {
    hosted.advance(1.0 / 60.0);
    own.advance(1.0 / 60.0);
  }
  EXPECT_EQ(hosted.state_hash(), own.state_hash());
}

TEST(WorldAdvance, RejectsNonsense) {
  EXPECT_THROW(World(scene_with_dt(0.01), {.max_steps_per_advance = 0}), std::invalid_argument);
  World world(scene_with_dt(0.01), {.threads = 1});
  EXPECT_THROW(world.advance(-1.0), std::invalid_argument);
  EXPECT_THROW(world.advance(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace plume
