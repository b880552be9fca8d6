#include "effects/cli/stop_request.hpp"

#include <signal.h>

#include <atomic>
#include <string>

namespace plume::cli {
namespace {

constexpr int kStopSignals[] = {SIGTERM, SIGINT, SIGHUP};

// Written only by the handler: a lock-free atomic is async-signal-safe (and race-free to
// ThreadSanitizer). The first signal wins, so a second one while cleaning up does not
// change the status.
std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signal) {
  int none = 0;
  requested.compare_exchange_strong(none, signal);
}

}  // namespace

std::string signal_name(int signal) {
  switch (signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(signal);
  }
}

void install_stop_handlers() {
  for (const int signal : kStopSignals) {
    struct sigaction old {};
    if (sigaction(signal, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    // Restarted, not interrupted: a write cut short by the signal would fail as EINTR
    // inside stdio, and the run is to stop at a boundary, not mid-write.
    action.sa_flags = SA_RESTART;
    sigaction(signal, &action, nullptr);
  }
}

int stop_signal() noexcept { return requested; }

StopRequested::StopRequested(int signal)
    : std::runtime_error("stopped by " + signal_name(signal) + "; outputs left as they were"), signal_(signal) {}

void stop_if_requested() {
  if (const int signal = requested; signal != 0) throw StopRequested(signal);
}

}  // namespace plume::cli
