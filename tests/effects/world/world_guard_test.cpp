// The World's numerical guard: an effect that blows up is found in the step it happens,
// reported with its particle and the likely cause, and stopped or cleaned by the scene's
// "guard"; the others go on. `plume simulate` fails with status 3 and says why.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <plume/scene_error.hpp>
#include <plume/world.hpp>

#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

// A stiff cloth under explicit Euler at 60 Hz: w = sqrt(k (1/m_a + 1/m_b)) is far above
// 2 / h, so it blows up within a few steps. Beside it, smoke that is fine.
std::string exploding_scene(const std::string& guard) {
  return R"({"integrator": "euler", "fps": 60, "substeps": 1, "steps": 600, )" + guard + R"(
    "effects": [{"type": "cloth", "name": "banner", "width": 8, "height": 8, "stretch": {"ks": 50000, "kd": 0}},
                {"type": "smoke", "name": "chimney"}]})";
}

TEST(WorldGuard, AnExplosionIsReportedWithTheEffectParticleAndCauseAndTheEffectStopped) {
  World world(parse_scene(exploding_scene(""), "explode.json"), {.threads = 1});
  std::size_t steps = 0;
  while (world.faults().empty() && steps < 600) {
    world.step();
    ++steps;
  }
  ASSERT_EQ(world.faults().size(), 1u);
  const NumericalFault& fault = world.faults().front();
  EXPECT_EQ(fault.effect_name, "banner");
  EXPECT_EQ(fault.step, steps);
  EXPECT_EQ(fault.action, FaultAction::stop);
  EXPECT_NE(fault.cause.find("explicit Euler adds energy"), std::string::npos) << fault.cause;
  const std::string text = describe(fault);
  EXPECT_NE(text.find("effect \"banner\" (cloth) blew up at step"), std::string::npos) << text;
  ASSERT_FALSE(world.events().empty());
  EXPECT_EQ(world.events().front().kind, WorldEvent::Kind::numerical_fault);
  EXPECT_EQ(world.slot_stats(0).stage, EffectStage::finished);
  EXPECT_FALSE(world.valid(fault.effect));
  for (int i = 0; i < 100; ++i) world.step();
  EXPECT_EQ(world.faults().size(), 1u);
  EXPECT_GT(world.slot_stats(1).alive, 0u);  // the smoke went on
}

TEST(WorldGuard, RemoveTakesOutOnlyTheBadParticles) {
  // One particle flung out at 1 km/s against a 100 m/s limit; two others at rest.
  World world(parse_scene(R"({"guard": {"on_fault": "remove", "max_speed": 100},
      "effects": [{"type": "particles", "particles": [{"v": [1000, 0, 0]}, {}, {}]}]})", "remove.json"),
              {.threads = 1});
  world.step();
  ASSERT_EQ(world.faults().size(), 1u);
  EXPECT_EQ(world.faults().front().removed, 1u);
  EXPECT_EQ(world.faults().front().particle.serial, 0u);
  EXPECT_EQ(world.slot_stats(0).alive, 2u);
  for (int i = 0; i < 10; ++i) world.step();
  EXPECT_EQ(world.faults().size(), 1u);
}

TEST(WorldGuard, BadGuardSettingsAreSceneErrors) {
  EXPECT_THROW(parse_scene(R"({"guard": {"on_fault": "ignore"}})", "g.json"), SceneError);
  EXPECT_THROW(parse_scene(R"({"guard": {"max_speed": -1}})", "g.json"), SceneError);
  EXPECT_THROW(parse_scene(R"({"guard": {"max_sped": 1}})", "g.json"), SceneError);
}

class GuardCli : public testing_support::PlumeProgram {};

TEST_F(GuardCli, SimulateFailsWithStatusThreeNamingTheEffectAndWritesNoDump) {
  write("explode.json", exploding_scene(""));
  const testing_support::ProgramRun run = plume("simulate '" + work("explode.json") + "' --dump '" + work("state.csv") + "'");
  EXPECT_EQ(run.status, 3) << run.err;
  EXPECT_NE(run.err.find("plume: effect \"banner\" (cloth) blew up at step"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("implicit_euler"), std::string::npos) << run.err;
  EXPECT_EQ(work_files(), std::vector<std::string>{"explode.json"});  // no dump, not even a temporary
}

TEST_F(GuardCli, SimulateWithRemoveGoesOnAndSaysWhatItRemoved) {
  write("explode.json", exploding_scene(R"("guard": {"on_fault": "remove"},)"));
  const testing_support::ProgramRun run = plume("simulate '" + work("explode.json") + "' --steps 60");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("guard      removed"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace plume
