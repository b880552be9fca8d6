#pragma once
// Runs the plume program as a user would, from a scratch folder of the test's own, and
// collects its exit status and output: the shared ground of the end-to-end CLI tests.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace plume::testing_support {

namespace fs = std::filesystem;

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A path under the scenes folder that ships with Plume.
inline std::string scene_path(const std::string& name) { return std::string(PLUME_SCENES_DIR) + "/" + name; }

struct ProgramRun {
  int status = -1;
  std::string out;
  std::string err;
};

// Each test gets an empty folder, named after the suite, the test and the process, with a
// work/ folder inside for the files the program writes.
class PlumeProgram : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("plume-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "work");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs plume with `args` (shell words), after `environment` (shell assignments).
  ProgramRun plume(const std::string& args, const std::string& environment = "") const {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string command = environment + " '" + PLUME_EXECUTABLE + "' " + args + " >'" + out.string() +
                                "' 2>'" + err.string() + "'";
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(out), read_file(err)};
  }

  std::string work(const std::string& name) const { return (dir_ / "work" / name).string(); }

  void write(const std::string& name, const std::string& text) const { std::ofstream(work(name)) << text; }

  // The files in the work folder, by name.
  std::vector<std::string> work_files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_ / "work")) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

}  // namespace plume::testing_support
