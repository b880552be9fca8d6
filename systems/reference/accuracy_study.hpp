#pragma once
// The accuracy study behind `plume accuracy`: every chosen method on every chosen reference
// problem, at each step size (fixed-step methods) or tolerance (adaptive ones), measured for
// its error against the exact solution, its work (steps, rejections, derivative
// evaluations) and its time; and the convergence order fitted to the errors.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "systems/reference/accuracy_method.hpp"
#include "systems/reference/reference_problems.hpp"

namespace plume {

// A run whose error is above 1, or not finite, blew up.
inline constexpr double kBlowUpError = 1.0;
// Errors below this times max(1, |exact|) are at the round-off floor of double precision
// after thousands of steps: they no longer shrink with the step and say nothing of order.
inline constexpr double kRoundOffError = 1e-10;

struct StudyPlan {
  std::vector<const ReferenceProblem*> problems;
  std::vector<AccuracyMethod> methods;
  std::vector<double> steps{0.1, 0.05, 0.025, 0.0125};  // dt of the fixed-step methods
  std::vector<double> tolerances{1e-3, 1e-5, 1e-7, 1e-9};
  std::optional<double> t_end;  // else each problem's own
  int repeats = 5;              // timings are the median of this many
};

struct StudyRun {
  std::string problem;
  std::string method;
  // Fixed steps: the step taken, dt rounded so that a whole number of steps ends at t_end.
  // Adaptive: the mean accepted step, t_end / steps.
  double dt = 0.0;
  std::optional<double> tolerance;  // adaptive runs only
  std::size_t steps = 0;
  std::size_t rejected = 0;
  std::size_t derivative_evaluations = 0;
  double error = 0.0;
  double seconds = 0.0;  // one run, median of the repeats
  bool stable = false;   // error finite and at most kBlowUpError
  bool round_off = false;
  std::optional<double> energy_kept;  // RunOutcome's
};

// A method the study left out on a problem it cannot integrate.
struct StudySkip {
  std::string problem;
  std::string method;
  std::string reason;
};

struct StudyResult {
  std::vector<StudyRun> runs;  // by problem, then method, then step or tolerance, as planned
  std::vector<StudySkip> skipped;
};

StudyResult run_study(const StudyPlan& plan);

// The least-squares slope of log(error) against log(dt) over the stable runs above the
// round-off floor: the measured order of convergence. Empty with fewer than two such runs
// at distinct step sizes.
std::optional<double> fitted_order(std::span<const StudyRun> runs);

// Fixed-step runs take this many steps for a requested dt: the nearest whole number, at
// least 1. A run is allowed at most kMaxFixedSteps.
inline constexpr double kMaxFixedSteps = 1e8;
std::size_t steps_for(double t_end, double dt);

}  // namespace plume
