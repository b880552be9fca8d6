// A World saved between steps and restored into a World built afresh from the same scene
// steps on exactly as the saved one: after N steps, a checkpoint, and M more steps, the
// state hash equals that of N + M uninterrupted steps. Each effect type and integrator the
// shipped scenes use is checked (emitters and sub-emitter bursts, spring meshes under
// implicit Euler and their solver's warm start, moving colliders, an SPH fluid, forces
// between neighbours) and a World whose effects are triggered and moved by the host; each
// at 1 and 2 threads, and saved at one thread count and resumed at the other.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <plume/scene.hpp>
#include <plume/world.hpp>

#include "effects/checkpoint/checkpoint.hpp"
#include "effects/checkpoint/checkpoint_error.hpp"

namespace plume {
namespace {

constexpr std::uint64_t kFingerprint = 0x5eed;

struct Case {
  const char* scene;   // under scenes/, or small_dam_break
  std::size_t before;  // steps before the checkpoint
  std::size_t after;   // steps after it
  const char* integrator = nullptr;  // else the scene's
};

// Threads of the saving World and of the resuming one.
struct Threads {
  int save;
  int resume;
};

// scenes/dam_break.json at a quarter of its particles' count per side and a shorter step:
// the same SPH method, in milliseconds.
constexpr const char* kSmallDamBreak = R"({
  "fps": 60, "substeps": 4,
  "planes": [{"point": [0, 0, 0], "normal": [0, 1, 0], "restitution": 0},
             {"point": [0, 0, 0], "normal": [1, 0, 0], "restitution": 0},
             {"point": [1, 0, 0], "normal": [-1, 0, 0], "restitution": 0}],
  "effects": [{"type": "fluid", "name": "water", "block": {"min": [0, 0, 0], "max": [0.2, 0.4, 0.08]},
               "spacing": 0.04, "sound_speed": 15, "rest_density": 1000, "viscosity": 0.001,
               "artificial_viscosity": 0.05}]
})";

// A scene under scenes/ by file name, or kSmallDamBreak.
World built(const Case& c, int threads) {
  const std::string scene = c.scene;
  if (scene == "small_dam_break") return World(parse_scene(kSmallDamBreak, "small_dam_break"), {.threads = threads});
  Scene loaded = load_scene(std::string(PLUME_SCENES_DIR) + "/" + scene);
  if (c.integrator != nullptr) loaded.set_integrator(c.integrator);
  return World(std::move(loaded), {.threads = threads});
}
World built(const char* scene, int threads) { return built(Case{scene, 0, 0}, threads); }

void run(World& world, std::size_t steps) {
  for (std::size_t i = 0; i < steps; ++i) world.step();
}

class WorldCheckpoint : public testing::TestWithParam<std::tuple<Case, Threads>> {};

TEST_P(WorldCheckpoint, ResumedRunEqualsTheUninterruptedOne) {
  const auto [c, threads] = GetParam();
  World whole = built(c, threads.save);
  run(whole, c.before + c.after);

  World first = built(c, threads.save);
  run(first, c.before);
  const std::vector<std::uint8_t> bytes = checkpoint_bytes(first, kFingerprint);
  ASSERT_GT(first.alive(), 0u) << "a checkpoint with particles in it";

  World resumed = built(c, threads.resume);
  restore_checkpoint(resumed, "test.ckpt", bytes, kFingerprint);
  EXPECT_EQ(resumed.state_hash(), first.state_hash()) << "restored as saved";
  EXPECT_EQ(resumed.steps_taken(), first.steps_taken());
  EXPECT_EQ(resumed.time(), first.time());
  run(resumed, c.after);
  EXPECT_EQ(resumed.state_hash(), whole.state_hash());
  EXPECT_EQ(resumed.time(), whole.time());
  EXPECT_EQ(resumed.alive(), whole.alive());
}

// Step counts that reach the interesting part of each scene: fireworks past their first
// bursts, the cloth and jello moving under implicit Euler and under BDF2 (whose state one
// step back is kept), the paddle sweeping, the water column falling, the flock turning.
const Case kCases[] = {
    {"fireworks.json", 560, 100}, {"smoke.json", 90, 30},   {"fire.json", 60, 30},
    {"snow.json", 60, 30},       {"rain.json", 20, 10},    {"cloth.json", 12, 8},
    {"jello.json", 16, 8},      {"colliders.json", 150, 20}, {"small_dam_break", 6, 4},
    {"flock.json", 6, 4},        {"cloth.json", 12, 8, "bdf2"}, {"jello.json", 16, 8, "bdf2"},
};

std::string case_name(const testing::TestParamInfo<std::tuple<Case, Threads>>& info) {
  const Case& c = std::get<0>(info.param);
  std::string name = c.scene;
  name = name.substr(0, name.find('.'));
  if (c.integrator != nullptr) name += std::string("_") + c.integrator;
  const Threads t = std::get<1>(info.param);
  return name + "_" + std::to_string(t.save) + "to" + std::to_string(t.resume) + "threads";
}

INSTANTIATE_TEST_SUITE_P(Scenes, WorldCheckpoint,
                         testing::Combine(testing::ValuesIn(kCases),
                                          testing::Values(Threads{1, 1}, Threads{2, 2}, Threads{1, 2})),
                         case_name);

// The host's part of a game: fireworks triggered now and then, one of them moved while it
// flies, on a campfire scene.
void play(World& world, std::size_t from, std::size_t to) {
  for (std::size_t step = from; step < to; ++step) {
    if (step % 40 == 5) world.trigger("fireworks", {static_cast<float>(step % 7) - 3.0f, 0.0f, 0.0f});
    if (step % 60 == 30) world.trigger("smoke", {1.0f, 0.0f, 0.0f}, {.velocity = {0.5f, 0.0f, 0.0f}, .rate_scale = 0.5});
    if (step == 70) {
      for (std::size_t s = 0; s < world.slot_count(); ++s) {
        const EffectStats stats = world.slot_stats(s);
        if (stats.name == "fireworks" && stats.handle) world.move(stats.handle, {2.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f});
      }
    }
    world.step();
  }
}

class TriggeredCheckpoint : public testing::TestWithParam<Threads> {};

TEST_P(TriggeredCheckpoint, ATriggeredAndMovedWorldResumesAsItWould) {
  const Threads threads = GetParam();
  constexpr std::size_t kBefore = 130, kAfter = 90;
  World whole = built("fire.json", threads.save);
  play(whole, 0, kBefore + kAfter);

  World first = built("fire.json", threads.save);
  play(first, 0, kBefore);
  const std::vector<std::uint8_t> bytes = checkpoint_bytes(first, kFingerprint);

  std::size_t triggered_alive = 0;
  for (std::size_t s = 1; s < first.slot_count(); ++s) triggered_alive += first.slot_stats(s).alive;
  ASSERT_GT(triggered_alive, 0u) << "triggered effects running at the checkpoint";

  World resumed = built("fire.json", threads.resume);
  restore_checkpoint(resumed, "test.ckpt", bytes, kFingerprint);
  ASSERT_EQ(resumed.slot_count(), first.slot_count()) << "the triggered effects' instances built again";
  play(resumed, kBefore, kBefore + kAfter);
  EXPECT_EQ(resumed.state_hash(), whole.state_hash());
  for (std::size_t s = 0; s < whole.slot_count(); ++s) {
    EXPECT_EQ(resumed.slot_stats(s).handle, whole.slot_stats(s).handle) << "slot " << s << ": same generation";
    EXPECT_EQ(resumed.slot_stats(s).spawned, whole.slot_stats(s).spawned) << "slot " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(Threads, TriggeredCheckpoint, testing::Values(Threads{1, 1}, Threads{2, 2}, Threads{2, 1}),
                         [](const testing::TestParamInfo<Threads>& info) {
                           return std::to_string(info.param.save) + "to" + std::to_string(info.param.resume) + "threads";
                         });

// The advance() clock: time owed between frames is part of the state.
TEST(WorldCheckpointClock, PendingTimeIsKept) {
  World whole = built("smoke.json", 1);
  for (int frame = 0; frame < 30; ++frame) whole.advance(1.0 / 70.0);
  World first = built("smoke.json", 1);
  for (int frame = 0; frame < 17; ++frame) first.advance(1.0 / 70.0);
  World resumed = built("smoke.json", 1);
  restore_checkpoint(resumed, "test.ckpt", checkpoint_bytes(first, kFingerprint), kFingerprint);
  EXPECT_EQ(resumed.interpolation(), first.interpolation());
  for (int frame = 17; frame < 30; ++frame) resumed.advance(1.0 / 70.0);
  EXPECT_EQ(resumed.state_hash(), whole.state_hash());
  EXPECT_EQ(resumed.steps_taken(), whole.steps_taken());
}

// World::move_collider's jump counts as the next step's motion, so a checkpoint between the
// move and that step holds it: a bat jumping up through a drop lifts the drop onto its top
// face after a resume as in one run (without the jump the drop, nearer the bottom face,
// would be pushed out below).
TEST(WorldCheckpointColliders, AJumpPlacedBeforeTheCheckpointIsMadeAfterIt) {
  const auto build = [] {
    return World(parse_scene(R"({"colliders": [
        {"type": "box", "name": "bat", "centre": [0, -5, 0], "half_extents": [2, 0.1, 2], "restitution": 0}],
      "effects": [{"type": "particles", "particles": [{"x": [0, 0.5, 0], "v": [0, 0, 0]}]}]})", "bat.json"),
                 {.threads = 1});
  };
  const auto jump = [](World& world) { return world.move_collider(world.find_collider("bat"), {0.0f, 0.58f, 0.0f}); };
  World whole = build();
  run(whole, 3);
  ASSERT_TRUE(jump(whole));
  run(whole, 4);
  ASSERT_EQ(whole.particles().size(), 1u);
  EXPECT_NEAR(whole.particles()[0].y[0], 0.68f, 1e-3f) << "the jump lifted the drop onto the bat's top face";

  World first = build();
  run(first, 3);
  ASSERT_TRUE(jump(first));
  World resumed = build();
  restore_checkpoint(resumed, "test.ckpt", checkpoint_bytes(first, kFingerprint), kFingerprint);
  run(resumed, 4);
  EXPECT_EQ(resumed.state_hash(), whole.state_hash());
}

TEST(WorldCheckpointColliders, AMovingColliderAndAnEffectWaitingToStartResumeWhereTheyWere) {
  // A lift rising at 0.5 m/s, a rock the host moves at step 100 into the path of a flake that
  // appears at 1 s; the checkpoint at step 120 falls while the flake's effect still waits.
  const auto build = [] {
    return World(parse_scene(R"({"colliders": [
        {"type": "box", "name": "lift", "centre": [0, -0.1, 0], "half_extents": [2, 0.1, 2], "velocity": [0, 0.5, 0]},
        {"type": "sphere", "name": "rock", "centre": [5, 0, 0], "radius": 0.5}],
      "effects": [{"type": "snow", "name": "drop", "start": 1, "position": [0, 2, 0], "shape": {"type": "point"},
                   "rate": 0, "bursts": [{"time": 0, "count": 1}], "lifetime": 100, "speed": [0, 0], "spread": 0,
                   "drag": 0, "turbulence": 0, "ground": null}]})", "lift.json"),
                 {.threads = 1});
  };
  const auto play = [](World& world, int from, int to) {
    for (int s = from; s < to; ++s) {
      if (s == 100) world.move_collider(world.find_collider("rock"), {0.0f, 1.2f, 0.0f});
      world.step();
    }
  };
  World whole = build();
  play(whole, 0, 480);
  World first = build();
  play(first, 0, 120);
  World resumed = build();
  restore_checkpoint(resumed, "test.ckpt", checkpoint_bytes(first, kFingerprint), kFingerprint);
  play(resumed, 120, 480);
  ASSERT_EQ(whole.particles().size(), 1u);
  EXPECT_NEAR(whole.particles()[0].y[0], 1.7f, 2e-3f) << "the flake lies on the moved rock";
  EXPECT_EQ(resumed.state_hash(), whole.state_hash());
  ASSERT_EQ(resumed.colliders().size(), whole.colliders().size());
  for (std::size_t i = 0; i < whole.colliders().size(); ++i) {
    const std::span<const float> a = resumed.colliders()[i].positions, b = whole.colliders()[i].positions;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin())) << "collider " << i << " is drawn where it was";
  }
}

// A checkpoint of one scene does not restore into another, even under the right fingerprint.
TEST(WorldCheckpointMismatch, AnotherScenesStateIsRefused) {
  World smoke = built("smoke.json", 1);
  run(smoke, 10);
  World fire = built("fire.json", 1);
  try {
    restore_checkpoint(fire, "smoke.ckpt", checkpoint_bytes(smoke, kFingerprint), kFingerprint);
    FAIL() << "restored";
  } catch (const CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find("smoke.ckpt"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("not this scene's state"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace plume
