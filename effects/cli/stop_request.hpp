#pragma once
// A request to stop, from SIGTERM (a scheduler ending a job), SIGINT (Ctrl-C) or SIGHUP
// (the terminal gone). The handler only records the signal (async-signal-safe); the
// commands poll it at frame and step boundaries and unwind from there, so the same
// destructors that clean up after an error remove staging folders and temporary files,
// stop ffmpeg and leave earlier outputs as they were. main() turns the unwinding into one
// line and exit status 128 + the signal number.
#include <stdexcept>
#include <string>

namespace plume::cli {

// Installs the handlers, once, before a command that polls starts. A signal the parent set
// to be ignored (nohup ignores SIGHUP) stays ignored.
void install_stop_handlers();

// The signal that asked the run to stop, or 0: for a command that does something of its
// own on a stop (writes a checkpoint) before it unwinds.
[[nodiscard]] int stop_signal() noexcept;

// Thrown by stop_if_requested(): "stopped by SIGTERM".
class StopRequested : public std::runtime_error {
 public:
  explicit StopRequested(int signal);
  [[nodiscard]] int signal() const noexcept { return signal_; }

 private:
  int signal_;
};

// Thrown by a run that, asked to stop, saved its checkpoint first (status 4): "stopped by
// SIGTERM at step 120; checkpoint "run.ckpt" holds it (resume with --resume run.ckpt)".
class StopCheckpointed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "SIGTERM", "SIGINT", "SIGHUP".
[[nodiscard]] std::string signal_name(int signal);

// Throws StopRequested when a signal has asked to stop; called between frames and steps.
void stop_if_requested();

}  // namespace plume::cli
