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

#include <plume/world.hpp>

#include "effects/presets/preset_catalogue.hpp"
#include "effects/scene/scene_data.hpp"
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
  EXPECT_NE(run.out.find("\nclip       480 frames at 60 fps (plume render's default)\n"), std::string::npos) << run.out;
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

TEST_F(PlumeCommands, CheckWarnsWhereGravityIsGivenTwiceAndSaysWhichApplies) {
  write("twice.json", R"({"forces": [{"type": "gravity", "g": [0, -9.81, 0]}],
      "effects": [{"type": "cloth", "name": "banner"}, {"type": "smoke", "name": "chimney"},
                  {"type": "particles", "name": "chain", "particles": [{"x": [0, 1, 0]}],
                   "forces": [{"type": "gravity"}]}]})");
  const ProgramRun run = plume("check '" + work("twice.json") + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("\nwarning    banner (cloth): gravity is given by the scene's \"forces\" and by the effect's "
                         "own \"gravity\": the scene's acts and the effect's is dropped (a preset's own gravity "
                         "applies only where the scene lists none)\n"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("\nwarning    chain (particles): gravity acts 2 times, adding up (once in the scene's "
                         "\"forces\", once in the effect's own \"forces\"): forces the scene file lists all act as "
                         "written; only a preset's own gravity gives way to the scene's\n"),
            std::string::npos)
      << run.out;
  EXPECT_EQ(run.out.find("warning    chimney"), std::string::npos) << "smoke brings no gravity\n" << run.out;
  EXPECT_NE(run.out.find("  pool cloth     1024 particles, "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(", 1 forces, 0 planes\n"), std::string::npos) << "the cloth's gravity is gone\n" << run.out;

  write("two.json", R"({"forces": [{"type": "gravity"}, {"type": "gravity"}], "effects": [{"type": "snow"}]})");
  const ProgramRun two = plume("check '" + work("two.json") + "'");
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_NE(two.out.find("\nwarning    snow0 (snow): gravity acts 2 times, adding up (2 times in the scene's "
                         "\"forces\"): "),
            std::string::npos)
      << two.out;

  for (const char* shipped : {"cloth.json", "fire.json", "fireworks.json", "jello.json", "pendulum.json", "rain.json",
                              "showcase.json", "smoke.json", "snow.json"}) {
    const ProgramRun clean = plume("check '" + scene(shipped) + "'");
    ASSERT_EQ(clean.status, 0) << shipped << ": " << clean.err;
    EXPECT_EQ(clean.out.find("warning"), std::string::npos) << shipped << "\n" << clean.out;
  }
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
