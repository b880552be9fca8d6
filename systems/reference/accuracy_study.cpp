#include "systems/reference/accuracy_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

namespace plume {
namespace {

// Runs shorter than this are timed in batches this long, so that the clock's resolution
// and call overhead stay below a percent of what is measured.
constexpr double kMinBatchSeconds = 1e-3;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The outcome of one run and its time, the median over `repeats` batches.
std::pair<RunOutcome, double> measure(const ReferenceProblem& problem, const AccuracyMethod& method,
                                      const RunSettings& settings, int repeats) {
  const RunOutcome outcome = problem.run(method, settings);  // also warms the caches
  auto start = std::chrono::steady_clock::now();
  problem.run(method, settings);
  const double first = seconds_since(start);
  const auto batch = static_cast<std::size_t>(std::max(1.0, std::ceil(kMinBatchSeconds / std::max(first, 1e-9))));
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < batch; ++i) problem.run(method, settings);
    times.push_back(seconds_since(start) / static_cast<double>(batch));
  }
  std::sort(times.begin(), times.end());
  const std::size_t n = times.size();
  const double median = n == 0 ? first : n % 2 == 1 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
  return {outcome, median};
}

StudyRun record(const ReferenceProblem& problem, const AccuracyMethod& method, const RunOutcome& outcome,
                double seconds, double dt, std::optional<double> tolerance) {
  StudyRun run;
  run.problem = std::string(problem.name);
  run.method = method.name;
  run.dt = dt;
  run.tolerance = tolerance;
  run.steps = outcome.steps;
  run.rejected = outcome.rejected;
  run.derivative_evaluations = outcome.derivative_evaluations;
  run.error = outcome.error;
  run.seconds = seconds;
  run.stable = std::isfinite(outcome.error) && outcome.error <= kBlowUpError;
  run.round_off = outcome.error < kRoundOffError * std::max(1.0, outcome.solution_size);
  run.energy_kept = outcome.energy_kept;
  return run;
}

}  // namespace

std::size_t steps_for(double t_end, double dt) {
  return static_cast<std::size_t>(std::max(1.0, std::round(t_end / dt)));
}

StudyResult run_study(const StudyPlan& plan) {
  StudyResult result;
  for (const ReferenceProblem* problem : plan.problems) {
    const double t_end = plan.t_end.value_or(problem->t_end);
    for (const AccuracyMethod& method : plan.methods) {
      if (method.needs_second_order() && !problem->second_order) {
        result.skipped.push_back({std::string(problem->name), method.name, "needs a second-order system"});
        continue;
      }
      if (method.adaptive()) {
        for (double tolerance : plan.tolerances) {
          const RunSettings settings{.t_end = t_end, .steps = 0, .tolerance = tolerance};
          const auto [outcome, seconds] = measure(*problem, method, settings, plan.repeats);
          const double mean_step = outcome.steps == 0 ? t_end : t_end / static_cast<double>(outcome.steps);
          result.runs.push_back(record(*problem, method, outcome, seconds, mean_step, tolerance));
        }
      } else {
        for (double dt : plan.steps) {
          const std::size_t steps = steps_for(t_end, dt);
          const RunSettings settings{.t_end = t_end, .steps = steps, .tolerance = 0.0};
          const auto [outcome, seconds] = measure(*problem, method, settings, plan.repeats);
          result.runs.push_back(record(*problem, method, outcome, seconds, t_end / static_cast<double>(steps),
                                       std::nullopt));
        }
      }
    }
  }
  return result;
}

std::optional<double> fitted_order(std::span<const StudyRun> runs) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t m = 0;
  double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
  for (const StudyRun& run : runs) {
    if (!run.stable || run.round_off) continue;
    const double lx = std::log(run.dt), ly = std::log(run.error);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++m;
    smallest = std::min(smallest, run.dt);
    largest = std::max(largest, run.dt);
  }
  if (m < 2 || !(largest > smallest)) return std::nullopt;
  const double n = static_cast<double>(m);
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace plume
