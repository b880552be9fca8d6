#pragma once
// The one way a phase of a step is timed: timed(sink, phase) runs the phase and, when
// sink is given, adds the seconds it took to *sink (a StepTimings field, say). Without a
// sink the clock is never read, so an unmeasured step pays one predictable branch a phase.
#include <chrono>

namespace plume {

// The phase is called from one place only, so the compiler inlines it as if written here.
template <class Phase>
inline void timed(double* sink, Phase&& phase) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point started = sink ? Clock::now() : Clock::time_point{};
  phase();
  if (sink) *sink += std::chrono::duration<double>(Clock::now() - started).count();
}

}  // namespace plume
