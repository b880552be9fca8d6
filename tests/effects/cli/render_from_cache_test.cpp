// End-to-end checks of `plume render --from-cache DIR`: frames drawn from a `plume simulate
// --cache DIR --cache-format ply` run alone are the same PNG files byte for byte as those of
// one full render, for emitter effects (sub-emitter bursts, additive and alpha layers) and
// for a cloth, at the default (final) quality; a cache missing a frame, truncated, damaged,
// of another scene or seed, or spaced otherwise than the render's frames is refused with
// status 2, a message naming the file and no frame written. Also: a render with
// --checkpoint stopped by SIGTERM keeps the frames drawn, writes the checkpoint at the
// frame boundary and exits with status 4, and resuming draws the rest. (A resumed
// `plume simulate --cache` keeping its frames is checkpoint_cli_test.cpp's.)
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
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

// Fire (alpha) beside fireworks, whose rockets burst into additive sparks.
constexpr const char* kEmitters = R"({
  "fps": 30, "duration": 0.5, "seed": 3,
  "camera": {"eye": [0, 1, 4], "target": [0, 0.8, 0], "fov": 50},
  "effects": [{"type": "fire", "name": "campfire", "position": [0, 0.1, 0]},
              {"type": "fireworks", "name": "show", "position": [0, 0, 0]}]
})";

// A small cloth under implicit Euler in a breeze, drawn as its lit surface, and smoke.
constexpr const char* kCloth = R"({
  "fps": 30, "substeps": 2, "duration": 0.4, "integrator": "implicit_euler",
  "camera": {"eye": [0, 2, 7], "target": [0, 2, 0], "fov": 45},
  "forces": [{"type": "wind", "velocity": [0, 0, 3], "coefficient": 0.01}],
  "planes": [{"point": [0, 0, 0], "normal": [0, 1, 0]}],
  "effects": [{"type": "cloth", "name": "banner", "position": [-1.15, 3, 0], "width": 8, "height": 6,
               "spacing": 0.3, "pinned_corners": ["top_left", "top_right"]},
              {"type": "smoke", "name": "puff", "position": [1, 0, 0]}]
})";

// Fireworks whose rockets and sparks leave trails 3 frames long, and fire with shorter ones.
constexpr const char* kTrails = R"({
  "fps": 30, "duration": 0.6, "seed": 5,
  "camera": {"eye": [0, 1, 4], "target": [0, 0.8, 0], "fov": 50},
  "effects": [{"type": "fire", "name": "campfire", "position": [0, 0.1, 0], "trail": {"length": 3, "width": 0.05}},
              {"type": "fireworks", "name": "show", "position": [0, 0, 0],
               "rocket_trail": {"length": 4, "width": 0.1}, "spark_trail": {"length": 4, "width": 0.05}}]
})";

class RenderFromCache : public testing_support::PlumeProgram {
 protected:
  void SetUp() override {
    PlumeProgram::SetUp();
    write("emitters.json", kEmitters);
    write("cloth.json", kCloth);
    write("trails.json", kTrails);
  }
  ProgramRun render(const std::string& scene, const std::string& folder, const std::string& args) const {
    return plume("render " + q(scene) + " --size 64x48 --threads 2 --out " + q(folder) + " " + args);
  }
  ProgramRun cache(const std::string& scene, const std::string& folder, const std::string& args = "") const {
    return plume("simulate " + q(scene) + " --cache " + q(folder) + " --cache-format ply " + args);
  }
  std::vector<std::string> files_in(const std::string& folder) const {
    std::vector<std::string> names;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(work(folder), error)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  void expect_frames_of(const std::string& whole, const std::string& folder) const {
    for (const std::string& name : files_in(folder)) {
      EXPECT_EQ(read_file(work(folder + "/" + name)), read_file(work(whole + "/" + name))) << folder << "/" << name;
    }
  }
  // A refused render: status 2, one line naming `file` and saying `what`, no frame written.
  void expect_refused(const std::string& scene, const std::string& cache_folder, const std::string& file,
                      const std::string& what) const {
    const ProgramRun run = render(scene, "refused", "--from-cache " + q(cache_folder) + " --frame-range 3-9");
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_NE(run.err.find(file), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(what), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    for (const std::string& name : files_in("refused")) EXPECT_EQ(name.rfind("frame_", 0), std::string::npos) << name;
  }
};

TEST_F(RenderFromCache, EmitterFramesFromTheCacheAreTheFullRendersBytes) {
  ASSERT_EQ(render("emitters.json", "whole", "").status, 0);
  ASSERT_EQ(cache("emitters.json", "cache").status, 0);
  const ProgramRun range = render("emitters.json", "range", "--from-cache " + q("cache") + " --frame-range 4-14x2");
  ASSERT_EQ(range.status, 0) << range.err;
  EXPECT_EQ(files_in("range"), (std::vector<std::string>{"frame_0004.png", "frame_0006.png", "frame_0008.png",
                                                         "frame_0010.png", "frame_0012.png", "frame_0014.png"}));
  expect_frames_of("whole", "range");
  // The whole clip from the cache, too: frame 0 is the cache's frame 1 (the render draws after each frame's steps).
  ASSERT_EQ(render("emitters.json", "all", "--from-cache " + q("cache")).status, 0);
  EXPECT_EQ(files_in("all"), files_in("whole"));
  expect_frames_of("whole", "all");
}

TEST_F(RenderFromCache, ClothFramesFromTheCacheAreTheFullRendersBytes) {
  ASSERT_EQ(render("cloth.json", "whole", "").status, 0);
  ASSERT_EQ(cache("cloth.json", "cache").status, 0);
  const ProgramRun range = render("cloth.json", "range", "--from-cache " + q("cache") + " --frame-range 5-11");
  ASSERT_EQ(range.status, 0) << range.err;
  EXPECT_EQ(files_in("range").size(), 7u);
  expect_frames_of("whole", "range");
}

// A trail holds positions of frames before the one drawn: those are read from the cache
// and sampled, so frames drawn from it have the full render's trails, whether the frames
// between drawn ones are all within a trail's reach (x3) or some are not (x5).
TEST_F(RenderFromCache, TrailedFramesFromTheCacheAreTheFullRendersBytes) {
  ASSERT_EQ(render("trails.json", "whole", "").status, 0);
  ASSERT_EQ(cache("trails.json", "cache").status, 0);
  for (const std::string range : {"6-15x3", "5-17x5"}) {
    const std::string folder = "range" + range;
    const ProgramRun run = render("trails.json", folder, "--from-cache " + q("cache") + " --frame-range " + range);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(files_in(folder).size(), range == "6-15x3" ? 4u : 3u);
    expect_frames_of("whole", folder);
  }
}

TEST_F(RenderFromCache, MotionBlurNeedsTheSimulation) {
  ASSERT_EQ(cache("trails.json", "cache").status, 0);
  const ProgramRun run = render("trails.json", "blurred", "--from-cache " + q("cache") + " --motion-blur 2");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("--motion-blur"), std::string::npos) << run.err;
}

TEST_F(RenderFromCache, MissingTruncatedDamagedAndForeignCachesAreRefused) {
  ASSERT_EQ(cache("cloth.json", "good").status, 0);
  const auto copy = [&](const std::string& name) {
    fs::copy(work("good"), work(name), fs::copy_options::recursive);
    return name;
  };
  fs::remove(work(copy("missing") + "/puff.0007.ply"));
  expect_refused("cloth.json", "missing", "missing/puff.0007.ply\" is missing", "frame 6 of this render");

  const std::string frame = copy("truncated") + "/banner.0005.ply";
  const std::string bytes = read_file(work(frame));
  std::ofstream(work(frame), std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 7);
  expect_refused("cloth.json", "truncated", "truncated/banner.0005.ply", "truncated");

  const std::string damaged = copy("damaged") + "/banner.0006.ply";
  std::string flipped = read_file(work(damaged));
  flipped[flipped.size() - 40] ^= 0x10;
  std::ofstream(work(damaged), std::ios::binary | std::ios::trunc) << flipped;
  expect_refused("cloth.json", "damaged", "damaged/banner.0006.ply", "do not match the header's checksum");

  // The same scene with another seed, and another scene with the same effect names.
  const ProgramRun seeded = render("cloth.json", "seeded", "--from-cache " + q("good") + " --seed 9");
  EXPECT_EQ(seeded.status, 2);
  EXPECT_NE(seeded.err.find("is of another run"), std::string::npos) << seeded.err;
  write("other.json", std::string(kCloth).replace(std::string(kCloth).find("\"width\": 8"), 10, "\"width\": 9"));
  expect_refused("other.json", "good", "good/banner.0000.ply", "is of another run");
  expect_refused("emitters.json", "good", "good/campfire.0000.ply\" is missing", "not a PLY cache of this scene");
}

TEST_F(RenderFromCache, ACacheSpacedOtherwiseThanTheFramesIsRefused) {
  // 30 fps at 60 steps a second: a frame every 2 steps; a cache every 3 misses frames.
  ASSERT_EQ(cache("cloth.json", "every3", "--cache-every 3").status, 0);
  expect_refused("cloth.json", "every3", "every3", "a frame every 3 steps (0.05 s), but frames at 30 fps end on step");
  const ProgramRun run = render("cloth.json", "x", "--from-cache " + q("every3") + " --frame-range 2-8x3");
  EXPECT_EQ(run.status, 0) << "frames 2, 5, 8 end on steps 6, 12, 18, all cached: " << run.err;
}

TEST_F(RenderFromCache, ARenderStoppedWithACheckpointKeepsItsFramesAndResumes) {
  const pid_t pid = start("render " + q("emitters.json") + " --size 64x48 --threads 2 --frames 5000 --out " +
                          q("stopped") + " --checkpoint " + q("run.ckpt"));
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::error_code error;
  while (!fs::exists(work("stopped"), error) && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(-pid, SIGTERM);
  const ProgramRun run = finish(pid);
  ASSERT_EQ(run.status, 4) << run.err;
  std::smatch at;
  ASSERT_TRUE(std::regex_search(run.err, at, std::regex("stopped by SIGTERM at frame ([0-9]+); checkpoint")))
      << run.err;
  const std::size_t frame = std::stoul(at[1]);
  EXPECT_EQ(files_in("stopped").size(), frame) << "the frames before the stop appear";

  const std::string rest = "--frames 5000 --frame-range " + std::to_string(frame) + "-" + std::to_string(frame + 2);
  const ProgramRun resumed = render("emitters.json", "stopped", rest + " --resume " + q("run.ckpt"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  ASSERT_EQ(render("emitters.json", "simulated", rest).status, 0);
  EXPECT_EQ(files_in("simulated").size(), 3u);
  for (const std::string& name : files_in("simulated")) {
    EXPECT_EQ(read_file(work("stopped/" + name)), read_file(work("simulated/" + name))) << name;
  }
}

}  // namespace
}  // namespace plume
