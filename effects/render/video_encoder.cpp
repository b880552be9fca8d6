#include "effects/render/video_encoder.hpp"

#include <signal.h>
#include <spawn.h>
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

extern char** environ;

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
  std::vector<std::string> words = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                    "-pix_fmt", "rgb24", "-video_size", size, "-framerate", rate, "-i", "pipe:0",
                                    "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "veryfast",
                                    "-pix_fmt", "yuv420p", "-crf", "20", "-movflags", "+faststart", "-f", "mp4",
                                    output.string()};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // The child's standard input is its end of the pair (dup2 clears close-on-exec).
  posix_spawn_file_actions_adddup2(&actions, ends[1], STDIN_FILENO);
  const int error = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(ends[1]);
  if (error != 0) {
    close(ends[0]);
    pid_ = -1;
    throw RenderError(std::string("cannot start ffmpeg: ") + std::strerror(error));
  }
  socket_ = ends[0];
}

VideoEncoder::~VideoEncoder() {
  if (socket_ >= 0) close(socket_);
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    wait_for(pid_);
  }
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
      throw RenderError(std::string("ffmpeg stopped taking frames: ") + std::strerror(errno));
    }
    data += sent;
    left -= static_cast<std::size_t>(sent);
  }
}

void VideoEncoder::finish() {
  close(socket_);
  socket_ = -1;
  const int status = wait_for(pid_);
  pid_ = -1;
  if (status != 0) throw RenderError("ffmpeg failed to encode the video (exit status " + std::to_string(status) + ")");
}

}  // namespace plume
