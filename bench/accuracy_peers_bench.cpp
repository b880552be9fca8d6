// Plume's solvers beside Boost.Odeint's on the same reference problems, through the same
// runner as `plume accuracy` (so the same system, the same interface and the same cost per
// derivative evaluation): classic RK4 at a fixed step against Odeint's runge_kutta4, and
// Dormand-Prince 5(4) at a tolerance against Odeint's controlled runge_kutta_dopri5.
// Accuracy/<problem>/<method> times one integration from 0 to the problem's t_end and
// reports its error and derivative evaluations as counters.
#include <benchmark/benchmark.h>

#include <string>

#include "systems/reference/accuracy_study.hpp"

namespace plume::bench {
namespace {

constexpr double kStep = 0.01;        // the fixed-step methods
constexpr double kTolerance = 1e-8;   // the adaptive ones, absolute and relative

void accuracy_run(benchmark::State& state, const ReferenceProblem* problem, const AccuracyMethod* method) {
  const RunSettings settings{.t_end = problem->t_end,
                             .steps = steps_for(problem->t_end, kStep),
                             .tolerance = kTolerance};
  RunOutcome outcome;
  for (auto _ : state) {
    outcome = problem->run(*method, settings);
    benchmark::DoNotOptimize(outcome);
  }
  state.counters["error"] = outcome.error;
  state.counters["f_evals"] = static_cast<double>(outcome.derivative_evaluations);
  state.counters["steps"] = static_cast<double>(outcome.steps);
  state.counters["rejected"] = static_cast<double>(outcome.rejected);
}

void register_accuracy() {
  for (const char* problem : {"kepler", "circle"}) {
    for (const char* method : {"rk4", "odeint_rk4", "dopri54", "odeint_dopri5"}) {
      benchmark::RegisterBenchmark((std::string("Accuracy/") + problem + "/" + method).c_str(), accuracy_run,
                                   find_reference_problem(problem), find_accuracy_method(method))
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

const int registered = (register_accuracy(), 0);

}  // namespace
}  // namespace plume::bench
