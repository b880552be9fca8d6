#include "effects/render/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include "effects/render/program_on_path.hpp"
#include "effects/render/render_error.hpp"

namespace plume {
namespace {

// Waits for the child; its exit status, or -1 when it died of a signal.
int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs ffmpeg with `input` as its standard input and `messages` as its standard error; its
// process id, or -1 with errno set. Forked by hand rather than posix_spawn() for two things
// only a child can do to itself before exec:
//  - a process group of its own, so Ctrl-C at the terminal reaches this program alone,
//    which then stops ffmpeg, rather than ffmpeg closing the video first;
//  - SIGKILL when this program dies (PR_SET_PDEATHSIG), so a killed run leaves no encoder
//    behind that would create the video's file after the next run has cleared the debris.
// Between fork and exec the child calls only async-signal-safe functions.
pid_t start_ffmpeg(char* const argv[], int input, int messages) {
  int report[2];  // the child's exec error, if any; closed unread by a successful exec
  if (pipe2(report, O_CLOEXEC) != 0) return -1;
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent died before the line above
    if (dup2(input, STDIN_FILENO) >= 0 && dup2(messages, STDERR_FILENO) >= 0) execvp(argv[0], argv);
    const int error = errno;
    (void)!write(report[1], &error, sizeof error);
    _exit(127);
  }
  const int fork_error = errno;
  close(report[1]);
  if (pid < 0) {
    close(report[0]);
    errno = fork_error;
    return -1;
  }
  setpgid(pid, 0);  // also here, so the group exists whichever of the two runs first
  int exec_error = 0;
  ssize_t got;
  while ((got = read(report[0], &exec_error, sizeof exec_error)) < 0 && errno == EINTR) {
  }
  close(report[0]);
  if (got <= 0) return pid;
  wait_for(pid);
  errno = exec_error;
  return -1;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::filesystem::path& output, int width, int height, double fps)
    : width_(width), height_(height) {
  if (!program_on_path("ffmpeg")) {
    throw RenderError("--video needs the ffmpeg program, and none is on PATH (install the Debian package ffmpeg)");
  }
  int ends[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) {
    throw RenderError(std::string("cannot start ffmpeg: ") + std::strerror(errno));
  }
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.9g", fps);
  std::vector<std::string> words = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-xerror", "-y", "-f", "rawvideo",
                                    "-pix_fmt", "rgb24", "-video_size", size, "-framerate", rate, "-i", "pipe:0",
                                    "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "ultrafast",
                                    "-pix_fmt", "yuv420p", "-crf", "21", "-movflags", "+faststart", "-f", "mp4",
                                    output.string()};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  // ffmpeg's messages go to a file of no name, read back for the reason when it fails.
  messages_ = std::tmpfile();
  if (messages_ == nullptr || fcntl(fileno(messages_), F_SETFD, FD_CLOEXEC) != 0) {
    const int error = errno;
    if (messages_ != nullptr) std::fclose(messages_);
    messages_ = nullptr;
    close(ends[0]);
    close(ends[1]);
    throw RenderError(std::string("cannot start ffmpeg: ") + std::strerror(error));
  }
  pid_ = start_ffmpeg(argv.data(), ends[1], fileno(messages_));
  const int error = errno;
  close(ends[1]);
  if (pid_ < 0) {
    close(ends[0]);
    std::fclose(messages_);
    messages_ = nullptr;
    throw RenderError(std::string("cannot start ffmpeg: ") + std::strerror(error));
  }
  socket_ = ends[0];
}

// An unfinished video is abandoned: ffmpeg is killed outright, not asked to close the file.
VideoEncoder::~VideoEncoder() {
  if (socket_ >= 0) close(socket_);
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    wait_for(pid_);
  }
  if (messages_ != nullptr) std::fclose(messages_);
}

std::string VideoEncoder::last_message() const {
  std::string text, line;
  std::rewind(messages_);
  for (int c; (c = std::fgetc(messages_)) != EOF;) {
    if (c == '\n') {
      if (!line.empty()) text = line;
      line.clear();
    } else {
      line += static_cast<char>(c);
    }
  }
  return line.empty() ? text : line;
}

void VideoEncoder::write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw RenderError("a video frame must be " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  const std::uint8_t* data = frame.rgb.data();
  std::size_t left = frame.rgb.size();
  while (left > 0) {
    const ssize_t sent = send(socket_, data, left, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      close(socket_);
      socket_ = -1;
      const int status = wait_for(pid_);
      pid_ = -1;
      throw RenderError("ffmpeg stopped taking frames: " + reason + failure(status));
    }
    data += sent;
    left -= static_cast<std::size_t>(sent);
  }
}

std::string VideoEncoder::failure(int status) const {
  std::string text = status < 0    ? " (killed by a signal)"
                     : status > 0 ? " (exit status " + std::to_string(status) + ")"
                                  : "";
  if (const std::string message = last_message(); !message.empty()) text += ": " + message;
  return text;
}

void VideoEncoder::finish() {
  close(socket_);
  socket_ = -1;
  const int status = wait_for(pid_);
  pid_ = -1;
  // -xerror makes a failed write of the file an exit status; at -loglevel error any
  // message is an error too, in case an ffmpeg still exits 0 after one.
  if (status != 0 || !last_message().empty()) {
    throw RenderError("ffmpeg failed to encode the video" + failure(status));
  }
}

}  // namespace plume
