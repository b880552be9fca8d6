// End-to-end checks of the plume program: exit statuses, output formats, and that a failed
// run leaves no output file behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <plume/world.hpp>

#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

const std::string kRain = PLUME_SCENES_DIR "/rain.json";
const std::string kPendulum = PLUME_SCENES_DIR "/pendulum.json";

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

using testing_support::lines_of;
using testing_support::read_file;
using testing_support::ProgramRun;
using EffectsCli = testing_support::PlumeProgram;

TEST_F(EffectsCli, VersionAndHelp) {
  const ProgramRun version = plume("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_TRUE(std::regex_match(version.out, std::regex("plume [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << version.out;
  for (const char* help : {"--help", "help", "simulate --help"}) {
    const ProgramRun run = plume(help);
    EXPECT_EQ(run.status, 0) << help;
    EXPECT_NE(run.out.find("Usage: plume simulate SCENE [options]"), std::string::npos) << help;
    EXPECT_NE(run.out.find("--dump-every K"), std::string::npos) << help;
    EXPECT_EQ(run.err, "") << help;
  }
}

TEST_F(EffectsCli, HashIsOneLineAndTheSameForEveryThreadCount) {
  const ProgramRun one = plume("simulate '" + kRain + "' --hash --threads 1");
  EXPECT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.err, "");
  EXPECT_TRUE(std::regex_match(one.out, std::regex("state-hash: [0-9a-f]{16}\n"))) << one.out;
  EXPECT_EQ(plume("simulate --threads=2 --hash '" + kRain + "'").out, one.out);
  const ProgramRun four = plume("simulate '" + kRain + "' --hash --threads 4");
  EXPECT_EQ(four.out, one.out);
  EXPECT_EQ(four.err, "");  // more threads than cores is honoured without complaint
  EXPECT_EQ(plume("simulate '" + kRain + "' --hash --threads 0").out, one.out);

  // The same state the World API reaches in-process.
  World world(load_scene(kRain), {.threads = 1});
  for (int i = 0; i < 240; ++i) world.step();
  EXPECT_EQ(one.out, "state-hash: " + world.state_hash() + "\n");
}

TEST_F(EffectsCli, OptionsOverrideTheScene) {
  const ProgramRun run = plume("simulate '" + kPendulum + "' --hash --steps 30 --dt 0.002 --integrator rk4");
  ASSERT_EQ(run.status, 0) << run.err;
  Scene scene = load_scene(kPendulum);
  scene.set_dt(0.002);
  scene.set_integrator("rk4");
  World world(scene, {});
  for (int i = 0; i < 30; ++i) world.step();
  EXPECT_EQ(run.out, "state-hash: " + world.state_hash() + "\n");

  const ProgramRun initial = plume("simulate '" + kPendulum + "' --hash --steps 0");
  EXPECT_EQ(initial.out, "state-hash: " + World(load_scene(kPendulum), {}).state_hash() + "\n");
}

TEST_F(EffectsCli, SummaryWithoutHashOrDump) {
  const ProgramRun run = plume("simulate '" + kRain + "' --steps 12");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("effects    1 (rain: 10000)\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("particles  10000\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("steps      12 of 0.00416667 s, symplectic_euler\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("simulated  0.05 s\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("steps/s"), std::string::npos) << run.out;
}

TEST_F(EffectsCli, DumpWritesTheFinalStateInSerialOrder) {
  const ProgramRun run = plume("simulate '" + kRain + "' --steps 10 --dump '" + work("rain.csv") + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(work_files(), std::vector<std::string>{"rain.csv"});  // no temporary left behind
  const std::vector<std::string> lines = lines_of(read_file(work("rain.csv")));
  ASSERT_EQ(lines.size(), 10001u);
  EXPECT_EQ(lines[0], "step,time,effect,id,x,y,z,vx,vy,vz");

  World world(load_scene(kRain), {});
  for (int i = 0; i < 10; ++i) world.step();
  const ParticleView& pool = world.particles()[0];
  for (std::size_t row : {std::size_t{1}, std::size_t{5000}, std::size_t{10000}}) {
    const std::vector<std::string> f = fields_of(lines[row]);
    ASSERT_EQ(f.size(), 10u) << lines[row];
    EXPECT_EQ(f[0], "10");
    EXPECT_EQ(std::stod(f[1]), world.time());
    EXPECT_EQ(f[2], "rain");
    const std::size_t i = row - 1;
    EXPECT_EQ(f[3], std::to_string(pool.id[i]));
    // Every value reads back to the same float bits.
    EXPECT_EQ(std::stof(f[4]), pool.x[i]) << lines[row];
    EXPECT_EQ(std::stof(f[5]), pool.y[i]) << lines[row];
    EXPECT_EQ(std::stof(f[9]), pool.vz[i]) << lines[row];
  }
}

TEST_F(EffectsCli, DumpEveryWritesPeriodicStatesAndTheLast) {
  const ProgramRun run = plume("simulate '" + kPendulum + "' --steps 250 --dump-every 100 --dump '" + work("p.csv") + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  std::vector<std::string> steps;
  const std::vector<std::string> lines = lines_of(read_file(work("p.csv")));
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string step = fields_of(lines[i])[0];
    if (steps.empty() || steps.back() != step) steps.push_back(step);
  }
  EXPECT_EQ(steps, (std::vector<std::string>{"0", "100", "200", "250"}));
  EXPECT_EQ(lines.size(), 1u + 4u * 6u);

  // When the last step is a multiple of K it is written once.
  ASSERT_EQ(plume("simulate '" + kPendulum + "' --steps 200 --dump-every 100 --dump '" + work("q.csv") + "'").status, 0);
  EXPECT_EQ(lines_of(read_file(work("q.csv"))).size(), 1u + 3u * 6u);
}

TEST_F(EffectsCli, DumpIntoAMissingFolderFailsAndLeavesNothing) {
  const std::string target = work("missing/out.csv");
  const ProgramRun run = plume("simulate '" + kRain + "' --dump '" + target + "'");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "plume: cannot write \"" + target + "\": No such file or directory\n");
  EXPECT_TRUE(work_files().empty());
}

TEST_F(EffectsCli, FailedDumpKeepsWhatWasThere) {
  // A folder in the way of the final rename: the run fails after writing everything.
  fs::create_directory(work("taken.csv"));
  const ProgramRun run = plume("simulate '" + kPendulum + "' --steps 5 --dump '" + work("taken.csv") + "'");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err.rfind("plume: cannot write \"" + work("taken.csv") + "\": ", 0), 0u) << run.err;
  EXPECT_EQ(work_files(), std::vector<std::string>{"taken.csv"});  // the temporary is gone

  // Bad input never touches an existing dump.
  std::ofstream(work("old.csv")) << "old\n";
  EXPECT_EQ(plume("simulate '" + kRain + "' --dt 0 --dump '" + work("old.csv") + "'").status, 2);
  EXPECT_EQ(read_file(work("old.csv")), "old\n");
}

TEST_F(EffectsCli, BadUsageExitsWithTwoAndOneLine) {
  struct Case {
    std::string args;
    std::string err;
  };
  const std::vector<Case> cases = {
      {"", "plume: no command given (see plume --help)\n"},
      {"simulat x.json", "plume: unknown command \"simulat\" (did you mean \"simulate\"?) (see plume --help)\n"},
      {"simulate", "plume: simulate needs a scene file (see plume --help)\n"},
      {"simulate '" + kRain + "' --dt 0", "plume: --dt: expected a positive number of seconds, got \"0\"\n"},
      {"simulate '" + kRain + "' --dt inf", "plume: --dt: expected a positive number of seconds, got \"inf\"\n"},
      {"simulate '" + kRain + "' --steps -1", "plume: --steps: expected a non-negative integer, got \"-1\"\n"},
      {"simulate '" + kRain + "' --steps 12x", "plume: --steps: expected a non-negative integer, got \"12x\"\n"},
      {"simulate '" + kRain + "' --threads 5000",
       "plume: --threads: expected a thread count from 0 (all cores) to 1024, got \"5000\"\n"},
      {"simulate '" + kRain + "' --step 5",
       "plume: unknown option \"--step\" (did you mean \"--steps\"?) (see plume --help)\n"},
      {"simulate '" + kRain + "' --integrator rk5",
       "plume: unknown integrator \"rk5\" (valid: euler, midpoint, rk4, symplectic_euler, verlet, implicit_euler, bdf2)\n"},
      {"simulate '" + kRain + "' --hash=yes", "plume: --hash takes no value\n"},
      {"simulate '" + kRain + "' --steps", "plume: --steps needs a value\n"},
      {"simulate '" + kRain + "' --dump-every 5", "plume: --dump-every needs --dump FILE.csv\n"},
      {"simulate '" + kRain + "' '" + kPendulum + "'",
       "plume: simulate takes one scene file, got a second: \"" + kPendulum + "\"\n"},
      {"simulate no-such-scene.json",
       "plume: cannot read scene file \"no-such-scene.json\": No such file or directory\n"},
  };
  for (const Case& c : cases) {
    const ProgramRun run = plume(c.args);
    EXPECT_EQ(run.status, 2) << c.args;
    EXPECT_EQ(run.err, c.err) << c.args;
    EXPECT_EQ(run.out, "") << c.args;
  }
}

TEST_F(EffectsCli, SceneErrorsExitWithTwo) {
  std::ofstream(work("bad.json")) << "{\n  \"effects\": [{\"type\": \"particles\", \"generate\": {\"count\": -5}}]\n}\n";
  const ProgramRun run = plume("simulate '" + work("bad.json") + "' --hash");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "plume: " + work("bad.json") + ": /effects/0/generate/count: expected a positive integer, got -5\n");
  EXPECT_EQ(run.out, "");

  std::ofstream(work("broken.json")) << "{\"dt\": 0.1,,}";
  const ProgramRun broken = plume("simulate '" + work("broken.json") + "'");
  EXPECT_EQ(broken.status, 2);
  EXPECT_EQ(broken.err.rfind("plume: " + work("broken.json") + ":1:12: malformed JSON: ", 0), 0u) << broken.err;
}

}  // namespace
}  // namespace plume
