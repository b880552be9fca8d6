// End-to-end checks that a run stopped part way leaves the outputs as they were before it:
// SIGTERM (a scheduler), SIGINT (Ctrl-C, sent to the whole job as a terminal sends it) and
// SIGHUP at a random point of a render with a video and a contact sheet, or of a simulation
// dumping its state, end it with status 128 + n and one line, no new file under a final
// name, no staging folder or temporary left and every earlier output byte for byte as it
// was; a run killed outright (SIGKILL) leaves debris that the next run removes before it
// starts; and a run still going keeps its staging while a second run into its outputs is
// refused. The stopped runs are asked for far more frames or steps than they get through,
// so each stop lands mid-run.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <sstream>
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

constexpr const char* kScene = testing_support::kTinyCampfireScene;

// Longer than any test waits: the stop always comes first.
const std::string kEndless = " --size 128x128 --frames 5000";
const std::string kEndlessSteps = " --steps 1000000000 --dump-every 10";

class InterruptedRun : public testing_support::PlumeProgram {
 protected:
  void SetUp() override {
    PlumeProgram::SetUp();
    write("tiny.json", kScene);
  }
  std::string render_all(const std::string& folder) const {
    return "render " + q("tiny.json") + " --out " + q(folder) + " --video " + q("clip.mp4") + " --contact-sheet " +
           q("sheet.png");
  }

  // The names in a folder of the work folder ("" for itself) that begin with `prefix`.
  std::vector<std::string> names_in(const std::string& folder, const std::string& prefix = "") const {
    std::vector<std::string> names;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(folder.empty() ? dir_ / "work" : fs::path(work(folder)), error)) {
      const std::string name = entry.path().filename().string();
      if (name.compare(0, prefix.size(), prefix) == 0) names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  // Every file under the work folder and its content, by path.
  std::map<std::string, std::string> snapshot() const {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir_ / "work")) {
      const std::string path = fs::relative(entry.path(), dir_ / "work").string();
      files[path] = entry.is_regular_file() ? read_file(entry.path()) : "(folder)";
    }
    return files;
  }

  // Polls until `ready`, for at most 30 s (sanitizer builds start slowly).
  static bool wait_until(const std::function<bool()>& ready) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!ready()) {
      if (std::chrono::steady_clock::now() > give_up) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
  }

  // A random point up to 150 ms on (the tests report it with any failure).
  std::chrono::milliseconds random_delay() {
    return std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 150)(random_));
  }

  std::mt19937 random_{std::random_device{}()};
};

// A process's parent, process group and state, from /proc/<pid>/stat: "12 (comm) S 1 12 ...".
struct ProcessStat {
  pid_t parent = 0;
  pid_t group = 0;
  char state = 0;  // 0: no such process
};

ProcessStat process_stat(pid_t pid) {
  const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t end_of_name = stat.rfind(')');
  ProcessStat result;
  if (end_of_name == std::string::npos) return result;
  std::istringstream fields(stat.substr(end_of_name + 1));
  fields >> result.state >> result.parent >> result.group;
  return result;
}

// The processes whose parent is `parent`.
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> children;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto pid = static_cast<pid_t>(std::stol(name));
    if (process_stat(pid).parent == parent) children.push_back(pid);
  }
  return children;
}

std::string stop_line(int signal) {
  const char* name = signal == SIGTERM ? "SIGTERM" : signal == SIGINT ? "SIGINT" : "SIGHUP";
  return std::string("plume: stopped by ") + name + "; outputs left as they were\n";
}

class StopSignal : public InterruptedRun, public testing::WithParamInterface<int> {};

TEST_P(StopSignal, ARenderWithVideoAndContactSheetStopsAndLeavesTheOldOutputs) {
  const int signal = GetParam();
  // An earlier clip, video and sheet (what they hold is beside the point: only that the
  // stopped run leaves it).
  fs::create_directories(work("clip"));
  for (const std::string name : {"clip/frame_0000.png", "clip/frame_0001.png", "clip.mp4", "sheet.png"}) {
    write(name, "the old " + name + "\n");
  }
  const std::map<std::string, std::string> before = snapshot();

  const pid_t pid = start(render_all("clip") + " --force" + kEndless);
  ASSERT_TRUE(wait_until([&] { return !names_in("clip", ".plume-staging.").empty(); }));
  const auto delay = random_delay();
  SCOPED_TRACE("stopped " + std::to_string(delay.count()) + " ms after the staging folder appeared");
  std::this_thread::sleep_for(delay);
  kill(-pid, signal);
  const ProgramRun run = finish(pid);

  EXPECT_EQ(run.status, 128 + signal);
  EXPECT_EQ(run.err, stop_line(signal));
  EXPECT_EQ(snapshot(), before) << "the old clip, video and sheet as they were; no staging, no temporary";
}

TEST_P(StopSignal, ASimulationDumpingItsStateStopsAndLeavesTheOldDump) {
  const int signal = GetParam();
  write("state.csv", "the old dump\n");
  const pid_t pid = start("simulate '" + scene_path("rain.json") + "' --dump " + q("state.csv") + kEndlessSteps);
  ASSERT_TRUE(wait_until([&] { return !names_in("", ".state.csv.plume-").empty(); }));
  const auto delay = random_delay();
  SCOPED_TRACE("stopped " + std::to_string(delay.count()) + " ms after the temporary dump appeared");
  std::this_thread::sleep_for(delay);
  kill(-pid, signal);
  const ProgramRun run = finish(pid);

  EXPECT_EQ(run.status, 128 + signal);
  EXPECT_EQ(run.err, stop_line(signal));
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(names_in(""), (std::vector<std::string>{"state.csv", "tiny.json"})) << "no temporary left";
  EXPECT_EQ(read_file(work("state.csv")), "the old dump\n");
}

INSTANTIATE_TEST_SUITE_P(TermIntHup, StopSignal, testing::Values(SIGTERM, SIGINT, SIGHUP),
                         [](const testing::TestParamInfo<int>& info) {
                           return info.param == SIGTERM ? "SIGTERM" : info.param == SIGINT ? "SIGINT" : "SIGHUP";
                         });

TEST_F(InterruptedRun, TheRunAfterAKilledRenderRemovesItsDebrisAndSucceeds) {
  const pid_t pid = start(render_all("clip") + kEndless);
  // Killed with frames staged: the debris a scheduler's SIGKILL leaves.
  ASSERT_TRUE(wait_until([&] {
    const std::vector<std::string> staging = names_in("clip", ".plume-staging.");
    return !staging.empty() && names_in("clip/" + staging.front(), "frame_").size() >= 2;
  }));
  kill(pid, SIGKILL);
  EXPECT_EQ(finish(pid).status, -1);
  EXPECT_EQ(names_in("clip", ".plume-staging.").size(), 1u);
  EXPECT_EQ(names_in("", ".clip.mp4.plume-").size(), 1u);
  EXPECT_EQ(names_in("", ".sheet.png.plume-").size(), 1u);

  const ProgramRun rerun = plume(render_all("clip") + " --size 32x18 --frames 3");
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_EQ(names_in("clip"), (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png"}))
      << "the dead run's staging removed";
  EXPECT_EQ(names_in(""), (std::vector<std::string>{"clip", "clip.mp4", "sheet.png", "tiny.json"}))
      << "the dead run's temporaries removed";
}

// Under nohup SIGHUP is ignored, and stays so: the run goes on, and stops on SIGTERM.
TEST_F(InterruptedRun, AHangupIgnoredWhenTheRunStartsStaysIgnored) {
  const pid_t pid = start("simulate '" + scene_path("rain.json") + "' --dump " + q("state.csv") + kEndlessSteps,
                          "trap '' HUP;");
  ASSERT_TRUE(wait_until([&] { return !names_in("", ".state.csv.plume-").empty(); }));
  kill(-pid, SIGHUP);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  int raw = 0;
  EXPECT_EQ(waitpid(pid, &raw, WNOHANG), 0) << "still running after SIGHUP";
  kill(-pid, SIGTERM);
  const ProgramRun run = finish(pid);
  EXPECT_EQ(run.status, 128 + SIGTERM);
  EXPECT_EQ(run.err, stop_line(SIGTERM));
}

// Ctrl-C reaches the job's process group: ffmpeg is outside it, so only plume hears it and
// plume stops the encoder; and ffmpeg dies with plume, so a killed run leaves no encoder
// that could write the video's file after the next run has cleared the debris.
TEST_F(InterruptedRun, TheEncoderHasAProcessGroupOfItsOwnAndDiesWithThePlumeThatStartedIt) {
  const pid_t pid = start(render_all("clip") + kEndless);
  std::vector<pid_t> children;
  ASSERT_TRUE(wait_until([&] { return !(children = children_of(pid)).empty(); }));
  ASSERT_EQ(children.size(), 1u);
  const pid_t encoder = children.front();
  EXPECT_EQ(process_stat(pid).group, pid);
  ASSERT_TRUE(wait_until([&] { return process_stat(encoder).group == encoder; })) << "a group of its own";
  kill(pid, SIGKILL);
  EXPECT_EQ(finish(pid).status, -1);
  EXPECT_TRUE(wait_until([&] {
    const char state = process_stat(encoder).state;
    return state == 0 || state == 'Z';
  })) << "the encoder outlived the plume that started it";
}

TEST_F(InterruptedRun, TheRunAfterAKilledSimulationRemovesItsDebrisAndSucceeds) {
  const pid_t pid = start("simulate '" + scene_path("rain.json") + "' --dump " + q("state.csv") + kEndlessSteps);
  ASSERT_TRUE(wait_until([&] { return !names_in("", ".state.csv.plume-").empty(); }));
  kill(pid, SIGKILL);
  EXPECT_EQ(finish(pid).status, -1);
  EXPECT_EQ(names_in("", ".state.csv.plume-").size(), 1u);

  const ProgramRun rerun = plume("simulate '" + scene_path("rain.json") + "' --steps 2 --dump " + q("state.csv"));
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_EQ(names_in(""), (std::vector<std::string>{"state.csv", "tiny.json"}));
}

TEST_F(InterruptedRun, ARunningRendersStagingIsLeftAloneAndASecondRunIntoItsOutputsIsRefused) {
  const pid_t pid = start(render_all("clip") + kEndless);
  ASSERT_TRUE(wait_until([&] { return !names_in("clip", ".plume-staging.").empty(); }));
  const std::vector<std::string> staging = names_in("clip", ".plume-staging.");
  const std::vector<std::string> temporaries = names_in("", ".");
  const std::string owner = "is being written by another plume run (process " + std::to_string(pid) + " on host ";

  const ProgramRun same_folder = plume("render " + q("tiny.json") + " --out " + q("clip") + " --size 32x18 --frames 3");
  EXPECT_EQ(same_folder.status, 1);
  EXPECT_EQ(same_folder.err.rfind("plume: folder \"" + work("clip") + "\" " + owner, 0), 0u) << same_folder.err;
  EXPECT_NE(same_folder.err.find("): two runs into one output are refused\n"), std::string::npos) << same_folder.err;

  const ProgramRun same_video =
      plume("render " + q("tiny.json") + " --out " + q("other") + " --size 32x18 --frames 3 --video " + q("clip.mp4"));
  EXPECT_EQ(same_video.status, 1);
  EXPECT_EQ(same_video.err.rfind("plume: \"" + work("clip.mp4") + "\" " + owner, 0), 0u) << same_video.err;

  EXPECT_EQ(names_in("clip", ".plume-staging."), staging) << "the running render's staging untouched";
  EXPECT_EQ(names_in("", "."), temporaries) << "its temporaries untouched";
  EXPECT_FALSE(fs::exists(work("other"))) << "the refused run created nothing";
  kill(-pid, SIGTERM);
  EXPECT_EQ(finish(pid).status, 128 + SIGTERM);
  EXPECT_EQ(names_in(""), (std::vector<std::string>{"clip", "tiny.json"}));
  EXPECT_TRUE(names_in("clip").empty());
}

TEST_F(InterruptedRun, ASecondSimulationIntoARunningOnesDumpIsRefused) {
  const std::string dump = "simulate '" + scene_path("rain.json") + "' --dump " + q("state.csv");
  const pid_t pid = start(dump + kEndlessSteps);
  ASSERT_TRUE(wait_until([&] { return !names_in("", ".state.csv.plume-").empty(); }));
  const std::vector<std::string> temporary = names_in("", ".state.csv.plume-");

  const ProgramRun second = plume(dump + " --steps 2");
  EXPECT_EQ(second.status, 1);
  EXPECT_NE(second.err.find("\"" + work("state.csv") + "\" is being written by another plume run (process " +
                            std::to_string(pid)),
            std::string::npos)
      << second.err;
  EXPECT_EQ(names_in("", ".state.csv.plume-"), temporary);
  kill(-pid, SIGTERM);
  EXPECT_EQ(finish(pid).status, 128 + SIGTERM);
  EXPECT_EQ(names_in(""), (std::vector<std::string>{"tiny.json"}));
}

}  // namespace
}  // namespace plume
