// The tableau step: every preset's measured order of convergence against its theory on
// three reference problems, and the same step on particle-pool columns.
#include "core/integrators/explicit_runge_kutta.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/counting_system.hpp"
#include "core/integrators/runge_kutta4.hpp"
#include "systems/reference/circle.hpp"
#include "systems/reference/damped_spring.hpp"
#include "systems/reference/projectile.hpp"
#include "systems/reference/kepler.hpp"
#include "tests/core/allocation_counter.hpp"
#include "tests/core/column_oscillators.hpp"

namespace plume {
namespace {

// Errors inside this window are asymptotic (small enough that the leading error term
// rules) and above round-off (large enough that rounding does not blur them).
constexpr double kLargestAsymptoticError = 1e-2;
constexpr double kSmallestMeasurableError = 1e-11;

template <class Problem>
double error_after(Problem problem, const ButcherTableau& tableau, double t_end, std::size_t steps) {
  SolverWorkspace<typename Problem::State> workspace;
  const double h = t_end / static_cast<double>(steps);
  for (std::size_t i = 0; i < steps; ++i) explicit_runge_kutta_step(tableau, problem, h, workspace);
  typename Problem::State x;
  problem.get_state(x);
  return (x - problem.exact(problem.time())).template lpNorm<Eigen::Infinity>();
}

// Least-squares slope of log(error) against log(h) over step counts 4, 8, 16, ... whose
// errors fall in the window; needs three of them.
template <class Problem>
double measured_order(const Problem& problem, const ButcherTableau& tableau, double t_end) {
  std::vector<double> log_h, log_error;
  for (std::size_t steps = 4; steps <= (1u << 17); steps *= 2) {
    const double error = error_after(problem, tableau, t_end, steps);
    if (error < kSmallestMeasurableError) break;
    if (error > kLargestAsymptoticError) continue;
    log_h.push_back(std::log(t_end / static_cast<double>(steps)));
    log_error.push_back(std::log(error));
  }
  if (log_h.size() < 3) return NAN;
  const double n = static_cast<double>(log_h.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < log_h.size(); ++i) {
    sx += log_h[i];
    sy += log_error[i];
    sxx += log_h[i] * log_h[i];
    sxy += log_h[i] * log_error[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

struct OrderCase {
  const ButcherTableau* tableau;
  double order;  // of the b solution; the embedded pairs at fixed steps give their higher order
};

class TableauOrder : public ::testing::TestWithParam<OrderCase> {};

TEST_P(TableauOrder, MatchesTheoryWithinPointFifteenOnThreeProblems) {
  const auto [tableau, order] = GetParam();
  EXPECT_NEAR(measured_order(CircleProblem(1.0, 0.0), *tableau, 2.0 * std::numbers::pi), order, 0.15) << "circle";
  EXPECT_NEAR(measured_order(DampedSpringProblem(4.0, 0.4), *tableau, 10.0), order, 0.15) << "damped spring";
  const ProjectileProblem projectile({0.0, -9.81, 0.0}, 0.5, Eigen::Vector3d::Zero(), {4.0, 6.0, 2.0});
  EXPECT_NEAR(measured_order(projectile, *tableau, 1.0), order, 0.15) << "projectile";
}

INSTANTIATE_TEST_SUITE_P(
    Presets, TableauOrder,
    ::testing::Values(OrderCase{&tableaux::euler(), 1}, OrderCase{&tableaux::midpoint(), 2},
                      OrderCase{&tableaux::heun(), 2}, OrderCase{&tableaux::ralston(), 2},
                      OrderCase{&tableaux::kutta3(), 3}, OrderCase{&tableaux::rk4(), 4},
                      OrderCase{&tableaux::rk38(), 4}, OrderCase{&tableaux::dormand_prince54(), 5},
                      OrderCase{&tableaux::bogacki_shampine32(), 3}),
    [](const auto& info) { return info.param.tableau->name; });

TEST(ExplicitRungeKutta, DormandPrinceAtFixedStepsEvaluatesSixStages) {
  CircleProblem problem;
  CountingSystem counting(problem);
  SolverWorkspace<CircleProblem::State> workspace;
  explicit_runge_kutta_step(tableaux::dormand_prince54(), counting, 0.1, workspace);
  EXPECT_EQ(counting.evaluations(), 6u);
  EXPECT_DOUBLE_EQ(problem.time(), 0.1);
}

TEST(ExplicitRungeKutta, AllocatesNothingOnceTheWorkspaceIsSized) {
  KeplerProblem problem;
  SolverWorkspace<KeplerProblem::State> workspace;
  ColumnOscillators<SerialExecutor> pool(5000);
  SolverWorkspace<ColumnState<float>> pool_workspace;
  explicit_runge_kutta_step(tableaux::dormand_prince54(), problem, 0.01, workspace);
  explicit_runge_kutta_step(tableaux::dormand_prince54(), pool, 0.01, pool_workspace);
  const std::size_t before = test_support::heap_allocations();
  for (int i = 0; i < 100; ++i) {
    explicit_runge_kutta_step(tableaux::dormand_prince54(), problem, 0.01, workspace);
    explicit_runge_kutta_step(tableaux::rk38(), problem, 0.01, workspace);
    explicit_runge_kutta_step(tableaux::dormand_prince54(), pool, 0.01, pool_workspace);
  }
  EXPECT_EQ(test_support::heap_allocations(), before);
}

TEST(ExplicitRungeKutta, TheRk4TableauStepsPoolColumnsLikeTheHandWrittenRk4) {
  const std::size_t n = 3000;
  ColumnOscillators<SerialExecutor> by_tableau(n), by_hand(n);
  SolverWorkspace<ColumnState<float>> w1, w2;
  for (int i = 0; i < 50; ++i) {
    explicit_runge_kutta_step(tableaux::rk4(), by_tableau, 0.02, w1);
    runge_kutta4_step(by_hand, 0.02, w2);
  }
  for (std::size_t c = 0; c < 6; ++c) {
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_NEAR(by_tableau.state().column(c)[i], by_hand.state().column(c)[i], 1e-5f);
    }
  }
}

TEST(ExplicitRungeKutta, PoolColumnsStepBitIdenticallyOnAnyThreadCount) {
  const std::size_t n = 20'011;  // several blocks, the last one short
  ColumnOscillators<SerialExecutor> serial(n);
  ColumnOscillators<ParallelExecutor> parallel(n);
  SolverWorkspace<ColumnState<float>> ws, wp;
  tbb::task_arena arena(4);
  for (int i = 0; i < 10; ++i) {
    explicit_runge_kutta_step(tableaux::dormand_prince54(), serial, 0.05, ws);
    arena.execute([&] { explicit_runge_kutta_step(tableaux::dormand_prince54(), parallel, 0.05, wp); });
  }
  for (std::size_t c = 0; c < 6; ++c) {
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(serial.state().column(c)[i], parallel.state().column(c)[i]);
  }
}

}  // namespace
}  // namespace plume
