// End-to-end checks of `plume render --frame-range A-B[xS]`: the frames of a range, simulated
// up to A without drawing or resumed from a checkpoint at the end of a frame (written by the
// render of the range before, or by plume simulate at a step that ends a frame), are the
// same PNG files byte for byte as those of one render of the whole clip, and only those are
// written; malformed ranges, ranges past the clip, a checkpoint in the middle of a frame or
// past the range, and a range with a video are refused with status 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

using testing_support::ProgramRun;
using testing_support::read_file;

class FrameRangeCli : public testing_support::PlumeProgram {
 protected:
  void SetUp() override {
    PlumeProgram::SetUp();
    write("tiny.json", testing_support::kTinyCampfireScene);
  }
  ProgramRun render(const std::string& folder, const std::string& args) const {
    return plume("render " + q("tiny.json") + " --size 64x64 --threads 2 --out " + q(folder) + " " + args);
  }
  std::vector<std::string> files_in(const std::string& folder) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(work(folder))) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  // Each file of `folder` is the whole clip's frame of that name, byte for byte.
  void expect_frames_of_the_whole_clip(const std::string& folder) const {
    for (const std::string& name : files_in(folder)) {
      EXPECT_EQ(read_file(work(folder + "/" + name)), read_file(work("whole/" + name))) << folder << "/" << name;
    }
  }
};

TEST_F(FrameRangeCli, RangesSimulatedOrResumedDrawTheWholeClipsFrames) {
  ASSERT_EQ(render("whole", "").status, 0);
  ASSERT_EQ(files_in("whole").size(), 15u);

  const ProgramRun middle = render("middle", "--frame-range 6-10");
  ASSERT_EQ(middle.status, 0) << middle.err;
  EXPECT_EQ(files_in("middle"), (std::vector<std::string>{"frame_0006.png", "frame_0007.png", "frame_0008.png",
                                                          "frame_0009.png", "frame_0010.png"}));
  expect_frames_of_the_whole_clip("middle");

  // A farm's chunks: the first leaves a checkpoint, the next resumes from it, every 4th frame.
  ASSERT_EQ(render("chunks", "--frame-range 0-5 --checkpoint " + q("chunk.ckpt")).status, 0);
  const ProgramRun next = render("chunks", "--frame-range 6-14x4 --resume " + q("chunk.ckpt"));
  ASSERT_EQ(next.status, 0) << next.err;
  EXPECT_EQ(files_in("chunks"), (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png",
                                                          "frame_0003.png", "frame_0004.png", "frame_0005.png",
                                                          "frame_0006.png", "frame_0010.png", "frame_0014.png"}));
  expect_frames_of_the_whole_clip("chunks");
}

TEST_F(FrameRangeCli, ASimulationsCheckpointAtTheEndOfAFrameStartsARange) {
  ASSERT_EQ(render("whole", "").status, 0);
  // 30 fps at 240 steps a second: 8 steps a frame, so 48 steps end frame 5.
  ASSERT_EQ(plume("simulate " + q("tiny.json") + " --steps 48 --checkpoint " + q("s48.ckpt")).status, 0);
  const ProgramRun run = render("resumed", "--frame-range 6-9 --resume " + q("s48.ckpt"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(files_in("resumed").size(), 4u);
  expect_frames_of_the_whole_clip("resumed");

  ASSERT_EQ(plume("simulate " + q("tiny.json") + " --steps 50 --checkpoint " + q("s50.ckpt")).status, 0);
  const ProgramRun mid_frame = render("refused", "--frame-range 7-9 --resume " + q("s50.ckpt"));
  EXPECT_EQ(mid_frame.status, 2);
  EXPECT_NE(mid_frame.err.find("s50.ckpt\" is at frame 6.25 of this render, not at the end of a frame"),
            std::string::npos)
      << mid_frame.err;
  const ProgramRun past = render("refused", "--frame-range 2-9 --resume " + q("s48.ckpt"));
  EXPECT_EQ(past.status, 2);
  EXPECT_NE(past.err.find("s48.ckpt\" ends frame 5, past the first frame to render, 2"), std::string::npos) << past.err;
  EXPECT_FALSE(fs::exists(work("refused/frame_0007.png")));
}

// Trails sample every frame, drawn or not, so a range's first frames have the whole
// clip's trails; a motion-blurred clip simulates the frames before a range as it does the
// rest, and --motion-blur 1 is no blur at all.
TEST_F(FrameRangeCli, TrailsAndMotionBlurDrawTheWholeClipsFramesInARange) {
  write("trails.json", R"({
  "fps": 30, "duration": 0.5, "seed": 3,
  "camera": {"eye": [0, 1, 4], "target": [0, 0.8, 0], "fov": 50},
  "effects": [{"type": "fire", "name": "campfire", "position": [0, 0.1, 0],
               "trail": {"length": 6, "width": 0.05, "fade": 1}}]
})");
  const auto render_trails = [&](const std::string& folder, const std::string& args) {
    return plume("render " + q("trails.json") + " --size 64x64 --threads 2 --out " + q(folder) + " " + args);
  };
  ASSERT_EQ(render_trails("whole", "").status, 0);
  ASSERT_EQ(render_trails("middle", "--frame-range 6-10").status, 0);
  ASSERT_EQ(files_in("middle").size(), 5u);
  expect_frames_of_the_whole_clip("middle");
  ASSERT_EQ(render("plain", "").status, 0);
  EXPECT_NE(read_file(work("plain/frame_0008.png")), read_file(work("whole/frame_0008.png")));

  ASSERT_EQ(render("once", "--motion-blur 1").status, 0);
  for (const std::string& name : files_in("plain")) {
    EXPECT_EQ(read_file(work("once/" + name)), read_file(work("plain/" + name))) << name;
  }
  fs::remove_all(work("whole"));
  const ProgramRun blurred = render_trails("whole", "--motion-blur 3");
  ASSERT_EQ(blurred.status, 0) << blurred.err;
  EXPECT_NE(blurred.out.find("blur       3 samples a frame, averaged"), std::string::npos) << blurred.out;
  ASSERT_EQ(render_trails("blurred", "--motion-blur 3 --frame-range 9-12").status, 0);
  ASSERT_EQ(files_in("blurred").size(), 4u);
  expect_frames_of_the_whole_clip("blurred");

  const ProgramRun refused = render("out", "--motion-blur 0");
  EXPECT_EQ(refused.status, 2);
  EXPECT_EQ(refused.err, "plume: --motion-blur: expected a whole number of samples from 1 to 64, got \"0\"\n");
}

TEST_F(FrameRangeCli, BadRangesAreRefused) {
  const auto refused = [&](const std::string& args, const std::string& message) {
    const ProgramRun run = render("out", args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_EQ(run.err, "plume: " + message + "\n") << args;
  };
  refused("--frame-range 5-3", "--frame-range: the last frame comes before the first, got \"5-3\"");
  refused("--frame-range 3-5x0", "--frame-range: a step of 0 frames, got \"3-5x0\"");
  for (const std::string spec : {"abc", "3-", "3-5x2x1"}) {
    refused("--frame-range '" + spec + "'",
            "--frame-range: expected frames A-B or A-BxS (A to B, every S-th), got \"" + spec + "\"");
  }
  refused("--frame-range 3-20",
          "--frame-range: frame 20 is past the clip's last, frame 14 (--frames or --duration makes the clip longer)");
  refused("--frame-range 0-3 --video " + q("clip.mp4"),
          "--frame-range renders PNG frames only: --video and --contact-sheet need the whole clip");
  EXPECT_FALSE(fs::exists(work("out/frame_0003.png")));
}

}  // namespace
}  // namespace plume
