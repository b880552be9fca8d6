// End-to-end checks of `plume render`: frames of the requested size and count, the same
// frames for the same scene and seed, the no-overwrite rule and --force, the video and the
// contact sheet, the showcase, progress and summary, and clear errors that leave nothing
// half-written: a missing or bad scene, an impossible size, a missing or failing ffmpeg.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "effects/render/png_file.hpp"
#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

using testing_support::lines_of;
using testing_support::ProgramRun;
using testing_support::read_file;

constexpr const char* kTinyScene = testing_support::kTinyCampfireScene;

class RenderCli : public testing_support::PlumeProgram {
 protected:
  void SetUp() override {
    PlumeProgram::SetUp();
    write("tiny.json", kTinyScene);
  }
  std::string tiny() const { return "'" + work("tiny.json") + "'"; }
  std::string out(const std::string& name) const { return "'" + work(name) + "'"; }

  std::vector<std::string> files_in(const std::string& folder) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(work(folder))) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(RenderCli, ATinySceneRendersOneFramePerStepOfItsDurationAtTheRequestedSize) {
  const ProgramRun run = plume("render " + tiny() + " --out " + out("clip") + " --size 96x54");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const std::vector<std::string> frames = files_in("clip");
  ASSERT_EQ(frames.size(), 15u);
  EXPECT_EQ(frames.front(), "frame_0000.png");
  EXPECT_EQ(frames.back(), "frame_0014.png");
  const Image last = read_png(work("clip/frame_0014.png"));
  EXPECT_EQ(last.width, 96);
  EXPECT_EQ(last.height, 54);
  // The fire is lit, the sky above it dark.
  int brightest = 0;
  for (std::size_t i = 0; i < last.rgb.size(); ++i) brightest = std::max<int>(brightest, last.rgb[i]);
  EXPECT_GT(brightest, 200);
  EXPECT_LT(last.pixel(2, 2)[0], 30);
  // The summary names frames, particles, times and where the frames went.
  EXPECT_NE(run.out.find("frames     15 of 96x54 at 30 fps"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("quality    final (float target, bloom, filmic tone map)"), std::string::npos);
  EXPECT_NE(run.out.find("particles  "), std::string::npos);
  EXPECT_NE(run.out.find("simulate   "), std::string::npos);
  EXPECT_NE(run.out.find("ms per frame (draw and read back"), std::string::npos);
  EXPECT_NE(run.out.find("clip/frame_0000.png ... " + work("clip/frame_0014.png")), std::string::npos) << run.out;
}

TEST_F(RenderCli, DraftQualityDrawsTheSameClipWithoutTheFloatTarget) {
  const ProgramRun run = plume("render " + tiny() + " --out " + out("draft") + " --size 32x18 --frames 2 --quality draft");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("quality    draft (8-bit, no bloom)"), std::string::npos) << run.out;
  EXPECT_EQ(read_png(work("draft/frame_0001.png")).width, 32);
}

TEST_F(RenderCli, OffATerminalProgressIsAPlainLineAtEveryTenth) {
  const ProgramRun run = plume("render " + tiny() + " --out " + out("clip") + " --size 32x18 --frames 20");
  ASSERT_EQ(run.status, 0) << run.err;
  int lines = 0;
  for (const std::string& line : lines_of(run.out)) lines += line.rfind("render: ", 0) == 0 ? 1 : 0;
  EXPECT_EQ(lines, 10);
  EXPECT_NE(run.out.find("render: 2/20 frames (10%)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("render: 20/20 frames (100%)"), std::string::npos);
}

TEST_F(RenderCli, TheSameSceneAndSeedGiveTheSameFramesAtAnyThreadCount) {
  const std::string clip = " --size 64x36 --frames 6 --contact-sheet ";
  ASSERT_EQ(plume("render " + tiny() + " --out " + out("a") + clip + out("a.png") + " --threads 1").status, 0);
  ASSERT_EQ(plume("render " + tiny() + " --out " + out("b") + clip + out("b.png") + " --threads 2").status, 0);
  ASSERT_EQ(plume("render " + tiny() + " --out " + out("c") + " --size 64x36 --frames 6 --seed 99").status, 0);
  // Every frame, written by the frame pipeline's threads, and the contact sheet, fed in order.
  for (const std::string& frame : files_in("a")) {
    EXPECT_EQ(read_file(work("a/" + frame)), read_file(work("b/" + frame))) << frame;
  }
  EXPECT_EQ(files_in("a"), files_in("b"));
  EXPECT_EQ(read_file(work("a.png")), read_file(work("b.png")));
  EXPECT_NE(read_file(work("a/frame_0005.png")), read_file(work("c/frame_0005.png")));
}

TEST_F(RenderCli, ExistingFramesAreKeptUnlessForced) {
  ASSERT_EQ(plume("render " + tiny() + " --out " + out("clip") + " --size 32x18 --frames 3").status, 0);
  std::ofstream(work("clip/frame_0001.png")) << "keep me";
  const ProgramRun refused = plume("render " + tiny() + " --out " + out("clip") + " --size 32x18 --frames 3");
  EXPECT_EQ(refused.status, 2);
  EXPECT_EQ(refused.err, "plume: \"" + work("clip/frame_0000.png") + "\" exists: not overwritten without --force\n");
  EXPECT_EQ(read_file(work("clip/frame_0001.png")), "keep me");
  const ProgramRun forced = plume("render " + tiny() + " --out " + out("clip") + " --size 32x18 --frames 3 --force");
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_EQ(read_png(work("clip/frame_0001.png")).width, 32);
  EXPECT_EQ(files_in("clip").size(), 3u) << "no temporary files left behind";
}

TEST_F(RenderCli, AContactSheetTilesEvenlySpacedFrames) {
  const ProgramRun run = plume("render " + tiny() + " --out " + out("clip") + " --size 64x36 --contact-sheet " +
                               out("sheet.png"));
  ASSERT_EQ(run.status, 0) << run.err;
  const Image sheet = read_png(work("sheet.png"));
  // Twelve of the fifteen frames, full size (narrower than a tile), four to a row.
  EXPECT_EQ(sheet.width, 4 * 64 + 5 * 4);
  EXPECT_EQ(sheet.height, 3 * 36 + 4 * 4);
  EXPECT_NE(run.out.find("contact    " + work("sheet.png")), std::string::npos);
}

TEST_F(RenderCli, VideoIsAnMp4FromFfmpeg) {
  const ProgramRun run =
      plume("render " + tiny() + " --out " + out("clip") + " --size 65x37 --frames 8 --video " + out("clip.mp4"));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string video = read_file(work("clip.mp4"));
  ASSERT_GT(video.size(), 12u);
  EXPECT_EQ(video.substr(4, 4), "ftyp") << "an ISO media file";
  EXPECT_NE(run.out.find("video      " + work("clip.mp4")), std::string::npos);
}

TEST_F(RenderCli, WithoutFfmpegVideoIsAClearErrorBeforeAnyFrame) {
  // A PATH with nothing on it: no ffmpeg to be found.
  fs::create_directories(work("empty"));
  const ProgramRun run = plume("render " + tiny() + " --out " + out("clip") + " --size 32x18 --video " +
                                   out("clip.mp4"),
                               "PATH='" + work("empty") + "'");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("--video needs the ffmpeg program"), std::string::npos) << run.err;
  EXPECT_TRUE(files_in("clip").empty()) << "no frame drawn";
  EXPECT_FALSE(fs::exists(work("clip.mp4")));
  EXPECT_EQ(work_files(), (std::vector<std::string>{"clip", "empty", "tiny.json"})) << "no temporary left";
}

TEST_F(RenderCli, AnEncoderThatFailsLeavesNoVideoUnderItsName) {
  // An "ffmpeg" that reads nothing and fails.
  fs::create_directories(work("bin"));
  std::ofstream(work("bin/ffmpeg")) << "#!/bin/sh\nexit 3\n";
  chmod(work("bin/ffmpeg").c_str(), 0755);
  const ProgramRun run = plume("render " + tiny() + " --out " + out("clip") + " --size 32x18 --video " +
                                   out("clip.mp4"),
                               "PATH='" + work("bin") + ":/usr/bin:/bin'");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("ffmpeg"), std::string::npos) << run.err;
  EXPECT_EQ(work_files(), (std::vector<std::string>{"bin", "clip", "tiny.json"})) << "no video, no temporary";
  EXPECT_TRUE(files_in("clip").empty()) << "no partial clip";
}

TEST_F(RenderCli, AFailedRunOverAnOldClipKeepsTheOldClip) {
  ASSERT_EQ(plume("render " + tiny() + " --out " + out("clip") + " --size 32x18 --frames 3").status, 0);
  const std::string old_frame = read_file(work("clip/frame_0002.png"));
  fs::create_directories(work("bin"));
  std::ofstream(work("bin/ffmpeg")) << "#!/bin/sh\nexit 3\n";
  chmod(work("bin/ffmpeg").c_str(), 0755);
  const ProgramRun run = plume("render " + tiny() + " --out " + out("clip") + " --size 48x27 --frames 3 --force " +
                                   "--video " + out("clip.mp4"),
                               "PATH='" + work("bin") + ":/usr/bin:/bin'");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(files_in("clip"), (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png"}));
  EXPECT_EQ(read_file(work("clip/frame_0002.png")), old_frame) << "the old frame, not a new one";
}

TEST_F(RenderCli, TheShowcaseRendersWithNoSceneGiven) {
  const ProgramRun run = plume("render --out " + out("showcase") + " --size 80x45 --frames 3");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(files_in("showcase").size(), 3u);
  EXPECT_NE(run.out.find("scene      showcase (built in)"), std::string::npos);
}

TEST_F(RenderCli, BadInputIsAClearErrorAndWritesNothing) {
  struct Case {
    std::string args;
    std::string error;
  };
  write("bad.json", R"({"effects": [{"type": "fire", "rate": -5}]})");
  write("long.json", R"({"duration": 86400000, "effects": [{"type": "fire"}]})");
  const std::vector<Case> cases = {
      {"'" + work("missing.json") + "'", "plume: cannot read scene file \"" + work("missing.json") + "\""},
      {"'" + work("bad.json") + "'", "/effects/0/rate"},
      {tiny() + " --size 0x10", "plume: --size: expected WIDTHxHEIGHT, each from 1 to 8192 pixels, got \"0x10\""},
      {tiny() + " --size 100000x10", "got \"100000x10\""},
      {tiny() + " --size 64", "got \"64\""},
      {tiny() + " --frames 0", "plume: --frames: expected a whole number of frames"},
      {tiny() + " --quality best", "plume: --quality: expected draft or final, got \"best\""},
      {tiny() + " --size 8193x720", "plume: --size: expected WIDTHxHEIGHT, each from 1 to 8192 pixels, got \"8193x720\""},
      {tiny() + " --size 1280x8193", "got \"1280x8193\""},
      {tiny() + " --frames 5184001",
       "plume: --frames: expected a whole number of frames from 1 to 5184000, got \"5184001\""},
      {tiny() + " --duration 1e9",
       "plume: 1e+09 s at 30 fps is 3e+10 frames, beyond the limit of 5184000 frames (a day at 60 fps)"},
      {"'" + work("long.json") + "'", "plume: 8.64e+07 s at 60 fps is 5.184e+09 frames, beyond the limit of 5184000"},
      {tiny() + " --frames 3 --duration 1", "plume: give --frames or --duration, not both"},
      {tiny() + " --fps -2", "plume: --fps: expected a positive number"},
      {tiny() + " --frame 3", "unknown option \"--frame\" (did you mean \"--frames\"?)"},
      {tiny() + " " + tiny(), "render takes one scene file"},
  };
  for (const Case& c : cases) {
    const ProgramRun run = plume("render " + c.args + " --out " + out("clip"));
    EXPECT_EQ(run.status, 2) << c.args;
    EXPECT_NE(run.err.find(c.error), std::string::npos) << c.args << ": " << run.err;
    EXPECT_FALSE(fs::exists(work("clip"))) << c.args;
  }
}

}  // namespace
}  // namespace plume
