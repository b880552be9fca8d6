// The plume program: parses the command line, runs the command, and turns every failure
// into one line on stderr and an exit status (0 success, 1 runtime failure, 2 bad usage
// or bad input, 3 a simulation the numerical guard stopped, 4 a simulation stopped by a
// signal once it had written its checkpoint, 128 + n stopped by signal n: SIGTERM, SIGINT
// or SIGHUP).
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <plume/scene_error.hpp>

#include "effects/cache/cache_error.hpp"
#include "effects/checkpoint/checkpoint_error.hpp"
#include "effects/cli/accuracy_command.hpp"
#include "effects/cli/arguments.hpp"
#include "effects/cli/atomic_output_file.hpp"
#include "effects/cli/check_command.hpp"
#include "effects/cli/effects_command.hpp"
#include "effects/cli/render_command.hpp"
#include "effects/cli/simulate_command.hpp"
#include "effects/cli/simulation_fault.hpp"
#include "effects/cli/stop_request.hpp"
#include "effects/cli/usage.hpp"
#include "effects/cli/usage_error.hpp"

namespace {

constexpr int kSuccess = 0;
constexpr int kRuntimeFailure = 1;
constexpr int kBadInput = 2;
constexpr int kSimulationFault = 3;
constexpr int kStoppedAtCheckpoint = 4;
constexpr int kStoppedBySignal = 128;

// "plume: <message>" on one line: control characters from file or option text are
// shown escaped rather than breaking the line.
int report(std::string_view message, int status) {
  std::string line = "plume: ";
  for (char c : message) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      line += escaped;
    } else {
      line += c;
    }
  }
  std::fprintf(stderr, "%s\n", line.c_str());
  return status;
}

// A failure while a stop was pending (ffmpeg, killed by the same signal, stopped taking
// frames) is the stop: the run was ending anyway, and has cleaned up the same way.
int report_failure(std::string_view message, int status) {
  if (const int signal = plume::cli::stop_signal(); signal != 0) {
    return report(plume::cli::StopRequested(signal).what(), kStoppedBySignal + signal);
  }
  return report(message, status);
}

struct Dispatch {
  int operator()(const plume::cli::HelpRequest&) const {
    std::fputs(plume::cli::usage_text().c_str(), stdout);
    return kSuccess;
  }
  int operator()(const plume::cli::VersionRequest&) const {
    std::fputs(plume::cli::version_text().c_str(), stdout);
    return kSuccess;
  }
  // The commands that write outputs stop between steps or frames on a signal; the others
  // keep the signals' default actions.
  int operator()(const plume::cli::SimulateOptions& options) const {
    plume::cli::install_stop_handlers();
    plume::cli::simulate(options, stdout);
    return kSuccess;
  }
  int operator()(const plume::cli::EffectsRequest&) const {
    plume::cli::list_effects(stdout);
    return kSuccess;
  }
  int operator()(const plume::cli::AccuracyOptions& options) const {
    plume::cli::accuracy(options, stdout);
    return kSuccess;
  }
  int operator()(const plume::cli::CheckOptions& options) const {
    plume::cli::check(options, stdout);
    return kSuccess;
  }
  int operator()(const plume::cli::RenderOptions& options) const {
    plume::cli::install_stop_handlers();
    plume::cli::render(options, stdout);
    return kSuccess;
  }
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string_view> args(argv + 1, argv + argc);
    const int status = std::visit(Dispatch{}, plume::cli::parse_arguments(args));
    if (std::fflush(stdout) != 0) return report("cannot write to standard output", kRuntimeFailure);
    return status;
  } catch (const plume::cli::UsageError& e) {
    return report(e.what(), kBadInput);
  } catch (const plume::SceneError& e) {
    return report(e.what(), kBadInput);
  } catch (const plume::CheckpointError& e) {
    return report(e.what(), kBadInput);
  } catch (const plume::CacheError& e) {
    return report(e.what(), kBadInput);
  } catch (const plume::cli::StopCheckpointed& e) {
    return report(e.what(), kStoppedAtCheckpoint);
  } catch (const plume::cli::StopRequested& e) {
    return report(e.what(), kStoppedBySignal + e.signal());
  } catch (const plume::cli::SimulationFault& e) {
    return report_failure(e.what(), kSimulationFault);
  } catch (const plume::cli::OutputError& e) {
    return report_failure(e.what(), kRuntimeFailure);
  } catch (const std::bad_alloc&) {
    return report_failure("out of memory", kRuntimeFailure);
  } catch (const std::exception& e) {
    return report_failure(e.what(), kRuntimeFailure);
  }
}
