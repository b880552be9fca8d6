// End-to-end checks that an output folder that is missing or cannot be written is a clear
// error naming the path, with exit status 1, before any work: each run below would take
// hours if it started (a billion steps, 8192x8192 frames), so finishing at all shows the
// refusal came first. Permissions mean nothing to root, so as root (in CI) the read-only
// cases run the program as the unprivileged user nobody (plume_unprivileged()).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

using testing_support::ProgramRun;
using testing_support::scene_path;

const std::string kHours = " --size 8192x8192 --frames 100000";

class OutputFolders : public testing_support::PlumeProgram {
 protected:
  // A folder the program may read but not write into.
  std::string read_only_folder() const {
    const std::string folder = work("read-only");
    fs::create_directory(folder);
    chmod(folder.c_str(), 0555);
    return folder;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::permissions(work("read-only"), fs::perms::owner_all, ignored);
    PlumeProgram::TearDown();
  }
};

TEST_F(OutputFolders, SimulateDumpIntoAReadOnlyFolder) {
  const std::string target = read_only_folder() + "/state.csv";
  const std::string scene = scratch_copy(scene_path("rain.json"));
  const ProgramRun run = plume_unprivileged("simulate '" + scene + "' --steps 1000000000 --dump '" + target + "'");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "plume: cannot write \"" + target + "\": Permission denied\n");
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(fs::is_empty(work("read-only")));
}

TEST_F(OutputFolders, RenderIntoAReadOnlyFolder) {
  const std::string folder = read_only_folder();
  const ProgramRun run = plume_unprivileged("render --out '" + folder + "'" + kHours);
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "plume: cannot write into folder \"" + folder + "\": Permission denied\n");
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST_F(OutputFolders, RenderFramesFolderInsideAReadOnlyFolder) {
  const std::string folder = read_only_folder() + "/clip";
  const ProgramRun run = plume_unprivileged("render --out '" + folder + "'" + kHours);
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "plume: cannot create folder \"" + folder + "\": Permission denied\n");
  EXPECT_TRUE(fs::is_empty(work("read-only")));
}

TEST_F(OutputFolders, RenderVideoAndContactSheetIntoAReadOnlyFolder) {
  const std::string folder = read_only_folder();
  for (const std::string option : {"--video", "--contact-sheet"}) {
    const std::string target = folder + "/clip.out";
    const ProgramRun run =
        plume_unprivileged("render --out '" + work("clip") + "' " + option + " '" + target + "'" + kHours);
    EXPECT_EQ(run.status, 1) << option;
    EXPECT_EQ(run.err, "plume: cannot write \"" + target + "\": Permission denied\n") << option;
    EXPECT_TRUE(fs::is_empty(folder)) << option;
    EXPECT_FALSE(fs::exists(work("clip"))) << option << ": the frames folder is not even created";
  }
}

TEST_F(OutputFolders, RenderVideoAndContactSheetIntoAMissingFolder) {
  for (const std::string option : {"--video", "--contact-sheet"}) {
    const std::string target = work("missing/clip.out");
    const ProgramRun run = plume("render --out '" + work("clip") + "' " + option + " '" + target + "'" + kHours);
    EXPECT_EQ(run.status, 1) << option;
    EXPECT_EQ(run.err, "plume: cannot write \"" + target + "\": No such file or directory\n") << option;
    EXPECT_TRUE(work_files().empty()) << option << ": nothing created, the frames folder neither";
  }
}

}  // namespace
}  // namespace plume
