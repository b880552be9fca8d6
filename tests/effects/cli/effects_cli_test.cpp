// End-to-end checks of `plume effects`, `plume check`, and `plume simulate` on the preset
// scenes: every listed parameter, a check that allocates nothing, per-effect live counts
// and per-phase timings.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "effects/presets/preset_catalogue.hpp"
#include "effects/scene/scene_data.hpp"
#include <plume/world.hpp>
#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

using testing_support::ProgramRun;
using PlumeCommands = testing_support::PlumeProgram;

std::string scene(const char* name) { return testing_support::scene_path(name); }

TEST_F(PlumeCommands, EffectsCommandListsEveryPresetWithEveryParameterAndItsDefault) {
  const ProgramRun run = plume("effects");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  for (const PresetEntry& preset : preset_catalogue()) {
    // Appended, not concatenated: GCC 12 warns falsely (-Wrestrict) on "x" + std::string.
    std::string heading = "\n";
    heading.append(preset.type).append(": ");
    EXPECT_NE(run.out.find(heading), std::string::npos) << preset.type;
    for (const ParameterValue& p : preset.defaults) {
      std::string row = "  ";
      row.append(p.name).append(" ");
      EXPECT_NE(run.out.find(row), std::string::npos) << preset.type << " " << p.name;
      EXPECT_NE(run.out.find(p.value.dump()), std::string::npos) << preset.type << " " << p.name;
    }
  }
  EXPECT_NE(run.out.find("\"additive\""), std::string::npos);
  EXPECT_EQ(plume("effects extra").status, 2);
}

TEST_F(PlumeCommands, CheckCommandValidatesAndDescribesWhatWouldBeSimulated) {
  const ProgramRun run = plume("check '" + scene("fireworks.json") + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find(": valid\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("steps      1920 of 0.00416667 s (8 s)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("show (fireworks) at [0, 0, 0], from 0 s to 6 s, blend additive"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("pool rockets"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("pool sparks"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("sparks                 200"), std::string::npos) << run.out;

  write("bad.json", R"({"effects": [{"type": "snow", "start": 3, "end": 2}]})");
  const ProgramRun failed = plume("check '" + work("bad.json") + "'");
  EXPECT_EQ(failed.status, 2);
  EXPECT_EQ(failed.err, "plume: " + work("bad.json") + ": /effects/0/end: expected an end after the start (3 s), got 2\n");
  EXPECT_EQ(failed.out, "");
  EXPECT_EQ(plume("check").status, 2);
}

TEST_F(PlumeCommands, SimulateCommandEveryPresetSceneRunsAndReportsLiveCountsAndPhases) {
  for (const char* name : {"smoke.json", "fire.json", "snow.json", "fireworks.json"}) {
    const ProgramRun run = plume("simulate '" + scene(name) + "' --steps 120");
    ASSERT_EQ(run.status, 0) << name << ": " << run.err;
    for (const char* column : {"live", "peak", "dropped", "memory", "emit", "forces", "integrate", "collide", "age",
                               "compact"}) {
      EXPECT_NE(run.out.find(column), std::string::npos) << name << " " << column;
    }
    // The summary's live counts are the World's.
    World world(load_scene(scene(name)), {.threads = 1});
    for (int i = 0; i < 120; ++i) world.step();
    for (std::size_t slot = 0; slot < world.slot_count(); ++slot) {
      const EffectStats effect = world.slot_stats(slot);
      EXPECT_NE(run.out.find(std::string(effect.name) + ": " + std::to_string(effect.alive)), std::string::npos)
          << name << "\n" << run.out;
    }
  }
}

TEST_F(PlumeCommands, SimulateCommandHashesThePresetScenesTheSameAtEveryThreadCount) {
  for (const char* name : {"smoke.json", "fireworks.json"}) {
    const ProgramRun one = plume("simulate '" + scene(name) + "' --steps 600 --hash --threads 1");
    ASSERT_EQ(one.status, 0) << one.err;
    EXPECT_EQ(plume("simulate '" + scene(name) + "' --steps 600 --hash --threads 4").out, one.out) << name;
  }
}

}  // namespace
}  // namespace plume
