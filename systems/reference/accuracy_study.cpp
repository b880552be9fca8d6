#include "systems/reference/accuracy_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace plume {
namespace {

// Runs shorter than this are timed in batches this long, so that the clock's resolution
// and call overhead stay below a percent of what is measured.
constexpr double kMinBatchSeconds = 1e-3;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One run of the plan: what it integrates, how, what it measured and its timings.
struct TimedRun {
  const ReferenceProblem* problem = nullptr;
  const AccuracyMethod* method = nullptr;
  RunSettings settings{};
  double dt = 0.0;  // as StudyRun::dt: an adaptive run's is set once its outcome is known
  std::optional<double> tolerance{};
  RunOutcome outcome{};
  std::size_t batch = 1;          // runs timed together, so that a batch lasts kMinBatchSeconds
  std::vector<double> seconds{};  // one run's time: the calibration's, then each round's
};

// The outcome of the run and how many of it make a batch: it runs once to measure (which
// also warms the caches), then three times timed; the fastest sizes the batch, so that one
// run slowed by the machine does not leave the run timed one at a time.
void calibrate(TimedRun& r) {
  r.outcome = r.problem->run(*r.method, r.settings);
  double fastest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const auto start = std::chrono::steady_clock::now();
    r.problem->run(*r.method, r.settings);
    fastest = std::min(fastest, seconds_since(start));
  }
  r.batch = static_cast<std::size_t>(std::max(1.0, std::ceil(kMinBatchSeconds / std::max(fastest, 1e-9))));
  r.seconds.push_back(fastest);
}

// One batch of the run, timed, after one untimed run that warms the caches again for it
// (the other runs of the round have been through them since).
void time_batch(TimedRun& r) {
  r.problem->run(*r.method, r.settings);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < r.batch; ++i) r.problem->run(*r.method, r.settings);
  r.seconds.push_back(seconds_since(start) / static_cast<double>(r.batch));
}

// The median of the rounds' timings (the calibration's alone when there were no rounds).
double median_seconds(const TimedRun& r) {
  std::vector<double> times(r.seconds.size() > 1 ? r.seconds.begin() + 1 : r.seconds.begin(), r.seconds.end());
  std::sort(times.begin(), times.end());
  const std::size_t n = times.size();
  return n % 2 == 1 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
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

// Every run the plan asks for, in the order of the result, and the methods it skips.
std::vector<TimedRun> planned_runs(const StudyPlan& plan, std::vector<StudySkip>& skipped) {
  std::vector<TimedRun> runs;
  for (const ReferenceProblem* problem : plan.problems) {
    const double t_end = plan.t_end.value_or(problem->t_end);
    for (const AccuracyMethod& method : plan.methods) {
      if (method.needs_second_order() && !problem->second_order) {
        skipped.push_back({std::string(problem->name), method.name, "needs a second-order system"});
        continue;
      }
      if (method.adaptive()) {
        for (double tolerance : plan.tolerances) {
          runs.push_back({.problem = problem,
                          .method = &method,
                          .settings = {.t_end = t_end, .steps = 0, .tolerance = tolerance},
                          .tolerance = tolerance});
        }
      } else {
        for (double dt : plan.steps) {
          const std::size_t steps = steps_for(t_end, dt);
          runs.push_back({.problem = problem,
                          .method = &method,
                          .settings = {.t_end = t_end, .steps = steps, .tolerance = 0.0},
                          .dt = t_end / static_cast<double>(steps)});
        }
      }
    }
  }
  return runs;
}

}  // namespace

std::size_t steps_for(double t_end, double dt) {
  return static_cast<std::size_t>(std::max(1.0, std::round(t_end / dt)));
}

// The repeats are rounds over all the runs rather than one run's repeats back to back: on a
// shared, noisy machine a slow spell then slows every run's few rounds alike, so times that
// are compared (Plume against Odeint) are measured under the same conditions.
StudyResult run_study(const StudyPlan& plan) {
  StudyResult result;
  std::vector<TimedRun> runs = planned_runs(plan, result.skipped);
  for (TimedRun& r : runs) calibrate(r);
  for (int round = 0; round < plan.repeats; ++round) {
    for (TimedRun& r : runs) time_batch(r);
  }
  for (TimedRun& r : runs) {
    if (r.tolerance) r.dt = r.outcome.steps == 0 ? r.settings.t_end : r.settings.t_end / static_cast<double>(r.outcome.steps);
    result.runs.push_back(record(*r.problem, *r.method, r.outcome, median_seconds(r), r.dt, r.tolerance));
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
