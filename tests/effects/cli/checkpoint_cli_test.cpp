// End-to-end checks of `plume simulate --checkpoint/--resume`: a run resumed from its
// checkpoint ends with the state hash of one uninterrupted run, also when saved and resumed
// at other thread counts, when the checkpoint is one --checkpoint-every left before the run
// was killed, and when SIGTERM stopped the run (status 4, the checkpoint at the next step
// boundary); a truncated, damaged, newer or another scene's checkpoint is refused with
// status 2 and a message naming the file and what is wrong; a checkpoint that cannot be
// written whole leaves nothing under its name; and a resumed --cache keeps the frames on
// disk and ends with the files and .pvd index of one whole run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

using testing_support::ProgramRun;
using testing_support::read_file;
using testing_support::scene_path;

const std::string kSmoke = scene_path("smoke.json");
const std::string kFire = scene_path("fire.json");

class CheckpointCli : public testing_support::PlumeProgram {
 protected:

  // The state hash `plume simulate` prints for `args`.
  std::string hash(const std::string& args) const {
    const ProgramRun run = plume("simulate " + args + " --hash");
    EXPECT_EQ(run.status, 0) << args << ": " << run.err;
    return run.out;
  }

  // The step a checkpoint holds, as a resumed run of no steps reports it.
  std::size_t steps_in(const std::string& scene, const std::string& checkpoint) const {
    const ProgramRun run = plume("simulate '" + scene + "' --resume " + q(checkpoint) + " --steps 0");
    EXPECT_EQ(run.status, 0) << run.err;
    std::smatch match;
    const std::regex steps_line("steps +([0-9]+) of");
    if (!std::regex_search(run.out, match, steps_line)) ADD_FAILURE() << run.out;
    return match.empty() ? 0 : std::stoul(match[1]);
  }

  // Rewrites byte `offset` of the work file `name` with `f(byte)`.
  void change_byte(const std::string& name, std::size_t offset, unsigned char (*f)(unsigned char)) const {
    std::string bytes = read_file(work(name));
    ASSERT_LT(offset, bytes.size());
    bytes[offset] = static_cast<char>(f(static_cast<unsigned char>(bytes[offset])));
    std::ofstream(work(name), std::ios::binary | std::ios::trunc) << bytes;
  }

  static bool wait_until(const std::function<bool()>& ready) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!ready()) {
      if (std::chrono::steady_clock::now() > give_up) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
  }
};

TEST_F(CheckpointCli, ResumedRunsEndWithTheHashOfOneRunAtAnyThreadCount) {
  const std::string whole = hash("'" + kSmoke + "' --steps 150 --threads 1");
  for (const auto& [save, resume] : {std::pair{1, 2}, std::pair{2, 1}}) {
    SCOPED_TRACE("saved at " + std::to_string(save) + " threads, resumed at " + std::to_string(resume));
    const ProgramRun first = plume("simulate '" + kSmoke + "' --steps 100 --threads " + std::to_string(save) +
                                   " --checkpoint " + q("smoke.ckpt") + " --hash");
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_EQ(hash("'" + kSmoke + "' --resume " + q("smoke.ckpt") + " --steps 50 --threads " + std::to_string(resume)),
              whole);
  }
  EXPECT_EQ(work_files(), std::vector<std::string>{"smoke.ckpt"}) << "no temporary left";
}

TEST_F(CheckpointCli, TheLastPeriodicCheckpointOfAKilledRunResumesIt) {
  const pid_t pid = start("simulate '" + kSmoke + "' --steps 1000000000 --checkpoint " + q("run.ckpt") +
                          " --checkpoint-every 25");
  ASSERT_TRUE(wait_until([&] { return fs::exists(work("run.ckpt")); }));
  kill(pid, SIGKILL);
  finish(pid);
  const std::size_t k = steps_in(kSmoke, "run.ckpt");
  EXPECT_EQ(k % 25, 0u) << "written at a multiple of --checkpoint-every";
  EXPECT_GT(k, 0u);
  EXPECT_EQ(hash("'" + kSmoke + "' --resume " + q("run.ckpt") + " --steps 20"),
            hash("'" + kSmoke + "' --steps " + std::to_string(k + 20)));
}

TEST_F(CheckpointCli, SigtermWritesTheCheckpointAtTheNextStepAndExitsWithStatus4) {
  // Stopped once it is stepping (its first periodic checkpoint is on disk), a little later.
  const pid_t pid = start("simulate '" + kSmoke + "' --steps 1000000000 --checkpoint " + q("run.ckpt") +
                          " --checkpoint-every 50 --hash");
  ASSERT_TRUE(wait_until([&] { return fs::exists(work("run.ckpt")); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(-pid, SIGTERM);
  const ProgramRun run = finish(pid);
  EXPECT_EQ(run.status, 4) << run.err;
  std::smatch match;
  const std::regex stop_line("^plume: stopped by SIGTERM at step ([0-9]+); checkpoint \".*run\\.ckpt\" holds it");
  ASSERT_TRUE(std::regex_search(run.err, match, stop_line)) << run.err;
  const std::size_t k = std::stoul(match[1]);
  EXPECT_EQ(steps_in(kSmoke, "run.ckpt"), k);
  EXPECT_EQ(hash("'" + kSmoke + "' --resume " + q("run.ckpt") + " --steps 30"),
            hash("'" + kSmoke + "' --steps " + std::to_string(k + 30)));
}

TEST_F(CheckpointCli, BrokenNewerAndForeignCheckpointsAreRefused) {
  ASSERT_EQ(plume("simulate '" + kSmoke + "' --steps 40 --checkpoint " + q("good.ckpt")).status, 0);
  const std::string good = read_file(work("good.ckpt"));
  const auto refused = [&](const std::string& name, const std::string& scene, const std::string& what) {
    const ProgramRun run = plume("simulate '" + scene + "' --resume " + q(name) + " --steps 1");
    EXPECT_EQ(run.status, 2) << name;
    EXPECT_NE(run.err.find("plume: checkpoint \"" + work(name) + "\": " + what), std::string::npos) << run.err;
    EXPECT_EQ(run.out, "");
  };

  std::ofstream(work("truncated.ckpt"), std::ios::binary) << good.substr(0, good.size() / 2);
  refused("truncated.ckpt", kSmoke, "truncated: ");
  std::ofstream(work("header.ckpt"), std::ios::binary) << good.substr(0, 20);
  refused("header.ckpt", kSmoke, "truncated: 20 bytes, less than its 40-byte header");

  std::ofstream(work("flipped.ckpt"), std::ios::binary) << good;
  change_byte("flipped.ckpt", good.size() / 2, [](unsigned char b) -> unsigned char { return b ^ 0x10; });
  refused("flipped.ckpt", kSmoke, "damaged: its checksum is ");

  std::ofstream(work("newer.ckpt"), std::ios::binary) << good;
  change_byte("newer.ckpt", 8, [](unsigned char b) -> unsigned char { return static_cast<unsigned char>(b + 1); });
  refused("newer.ckpt", kSmoke, "format version 4 is newer than this Plume reads (3)");

  std::ofstream(work("other.txt"), std::ios::binary) << "step,time,effect\n";
  refused("other.txt", kSmoke, "not a Plume checkpoint");

  std::ofstream(work("smoke.ckpt"), std::ios::binary) << good;
  refused("smoke.ckpt", kFire, "written for another scene or other options");
  // Other options count as another scene (the step size here; the integrator likewise).
  const ProgramRun other_dt = plume("simulate '" + kSmoke + "' --dt 0.001 --resume " + q("smoke.ckpt") + " --steps 1");
  EXPECT_EQ(other_dt.status, 2);
  EXPECT_NE(other_dt.err.find("written for another scene or other options"), std::string::npos) << other_dt.err;

  const ProgramRun missing = plume("simulate '" + kSmoke + "' --resume " + q("missing.ckpt") + " --steps 1");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("missing.ckpt\": No such file or directory"), std::string::npos) << missing.err;
  EXPECT_EQ(plume("simulate '" + kSmoke + "' --checkpoint-every 5").status, 2) << "--checkpoint-every needs --checkpoint";
}

TEST_F(CheckpointCli, ACheckpointThatCannotBeWrittenWholeLeavesTheOldOneUnderItsName) {
  std::ofstream(work("run.ckpt")) << "the old checkpoint\n";
  // Smoke after 300 steps holds a few hundred particles: far more than 8 blocks of 512 bytes.
  const ProgramRun run = plume("simulate '" + kSmoke + "' --steps 300 --checkpoint " + q("run.ckpt"),
                               testing_support::size_limit(8));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("run.ckpt\": File too large"), std::string::npos) << run.err;
  EXPECT_EQ(read_file(work("run.ckpt")), "the old checkpoint\n");
  EXPECT_EQ(work_files(), std::vector<std::string>{"run.ckpt"}) << "no temporary left";
}

TEST_F(CheckpointCli, AResumedCacheKeepsTheFramesOnDiskAndEndsAsOneRunsCache) {
  const std::string cache = " --cache-format vtk --cache-every 20";
  ASSERT_EQ(plume("simulate '" + kSmoke + "' --steps 120 --cache " + q("whole") + cache).status, 0);
  ASSERT_EQ(plume("simulate '" + kSmoke + "' --steps 60 --checkpoint " + q("run.ckpt") + " --cache " + q("split") +
                  cache).status,
            0);
  struct stat before {};
  ASSERT_EQ(stat(work("split/chimney.0003.vtp").c_str(), &before), 0);
  const ProgramRun resumed = plume("simulate '" + kSmoke + "' --resume " + q("run.ckpt") + " --steps 60 --cache " +
                                   q("split") + cache);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  struct stat after {};
  ASSERT_EQ(stat(work("split/chimney.0003.vtp").c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino) << "the frame at the checkpoint was kept, not written again";

  std::vector<std::string> whole_files, split_files;
  for (const auto& entry : fs::directory_iterator(work("whole"))) whole_files.push_back(entry.path().filename());
  for (const auto& entry : fs::directory_iterator(work("split"))) split_files.push_back(entry.path().filename());
  std::sort(whole_files.begin(), whole_files.end());
  std::sort(split_files.begin(), split_files.end());
  ASSERT_EQ(split_files, whole_files);
  EXPECT_EQ(whole_files.size(), 8u) << "frames 0 to 6 and the index";
  for (const std::string& name : whole_files) {
    EXPECT_EQ(read_file(work("split/" + name)), read_file(work("whole/" + name))) << name;
  }
}

}  // namespace
}  // namespace plume
