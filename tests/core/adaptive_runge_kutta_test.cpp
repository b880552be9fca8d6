// Adaptive steps with the embedded pairs: tolerances met on the Kepler orbit, the work they
// take, the controller's limits, and determinism on pool columns.
#include "core/integrators/adaptive_runge_kutta.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/counting_system.hpp"
#include "core/integrators/explicit_runge_kutta.hpp"
#include "systems/reference/kepler.hpp"
#include "tests/core/allocation_counter.hpp"
#include "tests/core/column_oscillators.hpp"

namespace plume {
namespace {

using State = KeplerProblem::State;

AdaptiveOptions tolerance(double tol) {
  AdaptiveOptions o;
  o.absolute_tolerance = o.relative_tolerance = tol;
  return o;
}

struct PairCase {
  const ButcherTableau* pair;
  double tolerance;
};

std::string case_name(const ::testing::TestParamInfo<PairCase>& info) {
  const int exponent = static_cast<int>(std::lround(-std::log10(info.param.tolerance)));
  return info.param.pair->name + "_tol1em" + std::to_string(exponent);
}

class KeplerPeriod : public ::testing::TestWithParam<PairCase> {};

// The orbit conserves energy and angular momentum; what the steps lose of them over a
// period is their accumulated error, free of the phase error that the orbit's shear
// amplifies in the position.
TEST_P(KeplerPeriod, KeepsEnergyAndAngularMomentumWithinTenTimesTheTolerance) {
  const auto [pair, tol] = GetParam();
  KeplerProblem problem;
  SolverWorkspace<State> workspace;
  const AdaptiveResult r = integrate_adaptive(*pair, problem, problem.period(), tolerance(tol), workspace);
  ASSERT_EQ(r.status, AdaptiveStatus::reached_end);
  EXPECT_DOUBLE_EQ(problem.time(), problem.period());
  EXPECT_LE(std::abs(problem.energy() + 0.5), 10 * tol);
  EXPECT_LE(std::abs(problem.angular_momentum() - 0.8), 10 * tol);
}

TEST_P(KeplerPeriod, ClosesTheOrbit) {
  const auto [pair, tol] = GetParam();
  KeplerProblem problem;
  SolverWorkspace<State> workspace;
  integrate_adaptive(*pair, problem, problem.period(), tolerance(tol), workspace);
  State x;
  problem.get_state(x);
  const State start = problem.exact(0.0);
  // Back at perihelion, (0.4, 0) at speed 2: a phase error dt shows as 2 dt in the
  // velocity and position, so the global error is a few hundred local tolerances.
  EXPECT_LE((x - start).lpNorm<Eigen::Infinity>(), 1000 * tol);
}

// Each accepted step's own error, against a reference step of 64 fixed Dormand-Prince
// substeps from the same start (error ~ (h/64)^5, far below the tolerance): the error
// estimate and the controller keep it within the tolerance's scale.
TEST_P(KeplerPeriod, KeepsEveryStepsLocalErrorWithinTenTimesTheTolerance) {
  const auto [pair, tol] = GetParam();
  KeplerProblem problem;
  SolverWorkspace<State> workspace;
  std::vector<std::pair<double, State>> ends{{0.0, problem.exact(0.0)}};
  integrate_adaptive(*pair, problem, problem.period(), tolerance(tol), workspace,
                     [&](double t, const State& x) { ends.emplace_back(t, x); });
  ASSERT_GT(ends.size(), 10u);
  double worst = 0.0;
  for (std::size_t i = 1; i < ends.size(); ++i) {
    KeplerProblem reference;
    reference.set_state(ends[i - 1].second);
    reference.set_time(ends[i - 1].first);
    SolverWorkspace<State> w;
    const double h = (ends[i].first - ends[i - 1].first) / 64;
    for (int s = 0; s < 64; ++s) explicit_runge_kutta_step(tableaux::dormand_prince54(), reference, h, w);
    State exact_step;
    reference.get_state(exact_step);
    const State& x0 = ends[i - 1].second;
    const State& x1 = ends[i].second;
    for (Eigen::Index j = 0; j < x1.size(); ++j) {
      const double scale = tol + tol * std::max(std::abs(x0[j]), std::abs(x1[j]));
      worst = std::max(worst, std::abs(x1[j] - exact_step[j]) / scale);
    }
  }
  EXPECT_LE(worst, 10.0);
}

TEST_P(KeplerPeriod, CountsItsWork) {
  const auto [pair, tol] = GetParam();
  KeplerProblem problem;
  CountingSystem counted(problem);
  SolverWorkspace<State> workspace;
  const AdaptiveResult r = integrate_adaptive(*pair, counted, problem.period(), tolerance(tol), workspace);
  EXPECT_EQ(r.derivative_evaluations, counted.evaluations());
  // FSAL: the slope at the start, one for the starting step, then every tried step costs
  // one stage fewer than the pair has.
  EXPECT_EQ(r.derivative_evaluations, 2 + (pair->stages() - 1) * (r.accepted + r.rejected));
}

INSTANTIATE_TEST_SUITE_P(EmbeddedPairs, KeplerPeriod,
                         ::testing::Values(PairCase{&tableaux::dormand_prince54(), 1e-6},
                                           PairCase{&tableaux::dormand_prince54(), 1e-8},
                                           PairCase{&tableaux::dormand_prince54(), 1e-10},
                                           PairCase{&tableaux::bogacki_shampine32(), 1e-6},
                                           PairCase{&tableaux::bogacki_shampine32(), 1e-8}),
                         case_name);

TEST(AdaptiveRungeKutta, ErrorFollowsTheTolerance) {
  // Tolerance proportionality: a hundred times tighter gives roughly a hundred times less.
  const auto error_at = [](double tol) {
    KeplerProblem problem;
    SolverWorkspace<State> workspace;
    integrate_adaptive(tableaux::dormand_prince54(), problem, problem.period(), tolerance(tol), workspace);
    State x;
    problem.get_state(x);
    return (x - problem.exact(problem.period())).lpNorm<Eigen::Infinity>();
  };
  const double ratio = error_at(1e-6) / error_at(1e-8);
  EXPECT_GT(ratio, 30.0);
  EXPECT_LT(ratio, 300.0);
}

TEST(AdaptiveRungeKutta, RejectsTooLargeAStepAndRecovers) {
  KeplerProblem problem;
  SolverWorkspace<State> workspace;
  AdaptiveOptions o = tolerance(1e-9);
  o.initial_step = 1.0;
  const AdaptiveResult r = integrate_adaptive(tableaux::dormand_prince54(), problem, problem.period(), o, workspace);
  EXPECT_EQ(r.status, AdaptiveStatus::reached_end);
  EXPECT_GE(r.rejected, 3u);  // 1.0 shrinks by at most 5x a try, to about 0.02 at perihelion
  EXPECT_LE(std::abs(problem.energy() + 0.5), 1e-8);
}

TEST(AdaptiveRungeKutta, HonoursTheMaximumStep) {
  KeplerProblem problem;
  SolverWorkspace<State> workspace;
  AdaptiveOptions o = tolerance(1e-3);
  o.max_step = 0.01;
  const AdaptiveResult r = integrate_adaptive(tableaux::bogacki_shampine32(), problem, problem.period(), o, workspace);
  EXPECT_EQ(r.status, AdaptiveStatus::reached_end);
  EXPECT_GE(r.accepted, 629u);  // 2 pi / 0.01
}

TEST(AdaptiveRungeKutta, StopsWhereTheStepWouldFallBelowTheMinimum) {
  KeplerProblem problem;
  SolverWorkspace<State> workspace;
  AdaptiveOptions o = tolerance(1e-10);
  o.min_step = 0.1;
  const AdaptiveResult r = integrate_adaptive(tableaux::dormand_prince54(), problem, problem.period(), o, workspace);
  EXPECT_EQ(r.status, AdaptiveStatus::step_too_small);
  EXPECT_LT(problem.time(), problem.period());
  EXPECT_EQ(problem.energy(), KeplerProblem().energy()) << "left at the last accepted step: here the start";
}

TEST(AdaptiveRungeKutta, StopsAfterTheMostStepsAllowed) {
  KeplerProblem problem;
  SolverWorkspace<State> workspace;
  AdaptiveOptions o = tolerance(1e-10);
  o.max_steps = 5;
  const AdaptiveResult r = integrate_adaptive(tableaux::dormand_prince54(), problem, problem.period(), o, workspace);
  EXPECT_EQ(r.status, AdaptiveStatus::too_many_steps);
  EXPECT_EQ(r.accepted + r.rejected, 5u);
}

TEST(AdaptiveRungeKutta, NeedsAnEmbeddedPairAndSaneOptions) {
  KeplerProblem problem;
  SolverWorkspace<State> workspace;
  EXPECT_THROW(integrate_adaptive(tableaux::rk4(), problem, 1.0, {}, workspace), std::invalid_argument);
  AdaptiveOptions o;
  o.absolute_tolerance = o.relative_tolerance = 0.0;
  EXPECT_THROW(integrate_adaptive(tableaux::dormand_prince54(), problem, 1.0, o, workspace), std::invalid_argument);
  o = AdaptiveOptions{};
  o.max_step = -1.0;
  EXPECT_THROW(integrate_adaptive(tableaux::dormand_prince54(), problem, 1.0, o, workspace), std::invalid_argument);
}

TEST(AdaptiveRungeKutta, AllocatesNothingOnceTheWorkspaceIsSized) {
  KeplerProblem problem;
  SolverWorkspace<State> workspace;
  integrate_adaptive(tableaux::dormand_prince54(), problem, 1.0, tolerance(1e-8), workspace);
  const std::size_t before = test_support::heap_allocations();
  const AdaptiveResult r = integrate_adaptive(tableaux::dormand_prince54(), problem, 6.0, tolerance(1e-8), workspace);
  EXPECT_EQ(test_support::heap_allocations(), before);
  EXPECT_GT(r.accepted, 20u);
}

TEST(AdaptiveRungeKutta, PoolColumnsTakeTheSameStepsOnAnyThreadCount) {
  const std::size_t n = 20'011;
  ColumnOscillators<SerialExecutor> serial(n);
  ColumnOscillators<ParallelExecutor> parallel(n);
  SolverWorkspace<ColumnState<float>> ws, wp;
  AdaptiveOptions o = tolerance(1e-4);
  const AdaptiveResult a = integrate_adaptive(tableaux::bogacki_shampine32(), serial, 3.0, o, ws);
  AdaptiveResult b;
  tbb::task_arena arena(4);
  arena.execute([&] { b = integrate_adaptive(tableaux::bogacki_shampine32(), parallel, 3.0, o, wp); });
  EXPECT_EQ(a.accepted, b.accepted);
  EXPECT_EQ(a.rejected, b.rejected);
  EXPECT_GT(a.accepted, 10u);
  for (std::size_t c = 0; c < 6; ++c) {
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(serial.state().column(c)[i], parallel.state().column(c)[i]);
  }
}

}  // namespace
}  // namespace plume
