// End-to-end checks that a write that fails part way names the file and the OS's reason,
// for each kind of output: PNG frames, the contact sheet, the video (written by ffmpeg) and
// the CSV dump, with exit status 1 and nothing left behind. The failure is a file size
// limit (RLIMIT_FSIZE, set by the shell's ulimit in the child that becomes the program,
// with SIGXFSZ ignored so the write fails with EFBIG instead of killing it): "File too
// large", as a full disk gives "No space left on device" (png_file_test writes to /dev/full).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

using testing_support::ProgramRun;
using testing_support::scene_path;

constexpr const char* kScene = testing_support::kTinyCampfireScene;

using testing_support::size_limit;

class WriteFailures : public testing_support::PlumeProgram {
 protected:
  void SetUp() override {
    PlumeProgram::SetUp();
    write("tiny.json", kScene);
  }
  std::string render(const std::string& options) const {
    return "render '" + work("tiny.json") + "' --out '" + work("clip") + "' " + options;
  }
};

// A 128x128 frame of the fire is over 512 bytes as PNG.
TEST_F(WriteFailures, AFrameBeyondTheFileSizeLimit) {
  const ProgramRun run = plume(render("--size 128x128 --frames 1"), size_limit(1));
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "plume: cannot write PNG \"" + work("clip/frame_0000.png") + "\": File too large\n");
  EXPECT_EQ(work_files(), (std::vector<std::string>{"clip", "tiny.json"}));
  EXPECT_TRUE(fs::is_empty(work("clip"))) << "no staging left";
}

// 64x64 draft frames of ~550 bytes fit under 1 KiB (final ones, their glow smoother, may
// not), a sheet of three tiles (~1.4 KiB) does not.
TEST_F(WriteFailures, AContactSheetBeyondTheFileSizeLimit) {
  const ProgramRun run = plume(render("--size 64x64 --frames 3 --quality draft --contact-sheet '" + work("sheet.png") + "'"),
                               size_limit(2));
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "plume: cannot write PNG \"" + work("sheet.png") + "\": File too large\n");
  EXPECT_EQ(work_files(), (std::vector<std::string>{"clip", "tiny.json"}));
  EXPECT_TRUE(fs::is_empty(work("clip")));
}

// 32x18 frames are ~150 bytes; ten of them as H.264 in MP4 are over 1 KiB.
TEST_F(WriteFailures, AVideoBeyondTheFileSizeLimit) {
  const ProgramRun run = plume(render("--size 32x18 --frames 10 --video '" + work("clip.mp4") + "'"), size_limit(2));
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err.rfind("plume: ffmpeg failed to encode the video (exit status 1): ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("File too large\n"), std::string::npos) << run.err;
  EXPECT_EQ(work_files(), (std::vector<std::string>{"clip", "tiny.json"}));
  EXPECT_TRUE(fs::is_empty(work("clip")));
}

// Ten steps of rain are over 512 bytes of CSV.
TEST_F(WriteFailures, ADumpBeyondTheFileSizeLimit) {
  const ProgramRun run =
      plume("simulate '" + scene_path("rain.json") + "' --steps 10 --dump '" + work("state.csv") + "'", size_limit(1));
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "plume: cannot write \"" + work("state.csv") + "\": File too large\n");
  EXPECT_EQ(work_files(), (std::vector<std::string>{"tiny.json"}));
}

}  // namespace
}  // namespace plume
