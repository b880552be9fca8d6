#pragma once
// Runs the plume program as a user would, from a scratch folder of the test's own, and
// collects its exit status and output: the shared ground of the end-to-end CLI tests.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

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

// Half a second of a campfire seen from close by: 15 frames at 30 fps, the clip the
// end-to-end render tests draw.
constexpr const char* kTinyCampfireScene = R"({
  "fps": 30, "duration": 0.5, "seed": 3,
  "camera": {"eye": [0, 1, 4], "target": [0, 0.8, 0], "fov": 50},
  "effects": [{"type": "fire", "name": "campfire", "position": [0, 0.1, 0]}]
})";

// Shell set-up that limits the files the program writes to `blocks` x 512 bytes, with
// SIGXFSZ ignored so that a write past the limit fails with EFBIG instead of killing it.
inline std::string size_limit(int blocks) { return "trap '' XFSZ; ulimit -f " + std::to_string(blocks) + ";"; }

// A path under the scenes folder that ships with Plume.
inline std::string scene_path(const std::string& name) { return std::string(PLUME_SCENES_DIR) + "/" + name; }

struct ProgramRun {
  int status = -1;  // the exit status, or -1 when the program died of a signal
  std::string out;
  std::string err;
};

// The unprivileged user the permission tests run the program as when they run as root,
// for whom a read-only folder is read-only (CI runs as root).
constexpr uid_t kNobody = 65534;
inline bool running_as_root() { return geteuid() == 0; }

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

  // Runs plume with `args` (shell words), after `environment` (shell assignments, or shell
  // commands ending in ';' that set up the process: "ulimit -f 4;").
  ProgramRun plume(const std::string& args, const std::string& environment = "") const {
    const int raw = std::system(command(args, environment).c_str());
    return collect(raw);
  }

  // plume as an unprivileged user: as root, under setpriv as nobody, who owns the scratch
  // folder, so that only the permissions a test sets decide what it may write. The program
  // runs from a copy in the scratch folder, so a checkout nobody may not read (under
  // /root, say) does not decide the test either; scenes it reads go through scratch_copy().
  ProgramRun plume_unprivileged(const std::string& args) const {
    if (!running_as_root()) return plume(args);
    const fs::path program = dir_ / "plume";
    fs::copy_file(PLUME_EXECUTABLE, program, fs::copy_options::overwrite_existing);
    fs::path folder = dir_ / "work";
    for (fs::path f = folder; f != dir_.parent_path(); f = f.parent_path()) {
      if (chown(f.c_str(), kNobody, kNobody) != 0) ADD_FAILURE() << "cannot hand " << f << " to nobody";
    }
    const std::string as_nobody =
        "setpriv --reuid=" + std::to_string(kNobody) + " --regid=" + std::to_string(kNobody) + " --clear-groups";
    return collect(std::system(command(args, as_nobody, program.string()).c_str()));
  }

  // `name` in the scratch folder, quoted for the shell; appended, as "'" + std::string trips a false -Wrestrict in GCC 12.
  std::string q(const std::string& name) const {
    std::string quoted = "'";
    quoted += work(name);
    quoted += '\'';
    return quoted;
  }

  // A copy of `file` in the scratch folder, readable by every user.
  std::string scratch_copy(const std::string& file) const {
    const fs::path copy = dir_ / fs::path(file).filename();
    fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
    fs::permissions(copy, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read, fs::perm_options::add);
    return copy.string();
  }

  // Starts plume with `args` and returns at once with its process id, for finish(): as the
  // leader of a process group of its own, as a shell starts a job (signal -pid to reach
  // the job, as Ctrl-C does), with the stop signals' default actions, whatever the test
  // runner's are, unless `setup` (shell commands ending in ';') changes them.
  pid_t start(const std::string& args, const std::string& setup = "") const {
    const std::string script = setup + " exec " + command(args, "");
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t signals;
    sigemptyset(&signals);
    posix_spawnattr_setsigmask(&attributes, &signals);
    for (const int signal : {SIGTERM, SIGINT, SIGHUP}) sigaddset(&signals, signal);
    posix_spawnattr_setsigdefault(&attributes, &signals);
    posix_spawnattr_setpgroup(&attributes, 0);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
    const char* argv[] = {"/bin/sh", "-c", script.c_str(), nullptr};
    pid_t pid = -1;
    const int error = posix_spawn(&pid, "/bin/sh", nullptr, &attributes, const_cast<char**>(argv), environ);
    posix_spawnattr_destroy(&attributes);
    if (error != 0) ADD_FAILURE() << "cannot start plume: " << error;
    return pid;
  }

  // Waits for a program start() began.
  ProgramRun finish(pid_t pid) const {
    int raw = 0;
    while (waitpid(pid, &raw, 0) < 0) {
      if (errno != EINTR) return {};
    }
    return collect(raw);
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

 private:
  std::string command(const std::string& args, const std::string& environment,
                      const std::string& program = PLUME_EXECUTABLE) const {
    return environment + " '" + program + "' " + args + " >'" + (dir_ / "stdout").string() + "' 2>'" +
           (dir_ / "stderr").string() + "'";
  }
  ProgramRun collect(int raw) const {
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(dir_ / "stdout"), read_file(dir_ / "stderr")};
  }
};

}  // namespace plume::testing_support
