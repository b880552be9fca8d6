// Measured convergence orders on the lecture's circle x' = [[0, 1], [-1, 0]] x: the error at
// a fixed time against the exact rotation, fitted over halving step sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/integrator.hpp"
#include "systems/reference/circle.hpp"

namespace plume {
namespace {

double circle_error(Integrator method, int steps, double t_end) {
  CircleProblem problem(1.0, 0.5);
  SolverWorkspace<CircleProblem::State> workspace;
  const double h = t_end / steps;
  for (int i = 0; i < steps; ++i) step(method, problem, h, workspace);
  CircleProblem::State x;
  problem.get_state(x);
  return (x - problem.exact(t_end)).lpNorm<Eigen::Infinity>();
}

// Least-squares slope of log(error) against log(h).
double fitted_order(Integrator method, const std::vector<int>& steps, double t_end) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int n : steps) {
    const double lx = std::log(t_end / n);
    const double ly = std::log(circle_error(method, n, t_end));
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double m = static_cast<double>(steps.size());
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

struct OrderCase {
  Integrator method;
  double order;
};

class CircleOrder : public ::testing::TestWithParam<OrderCase> {};

TEST_P(CircleOrder, MatchesTheoryWithinPointFifteen) {
  const auto [method, order] = GetParam();
  // Steps from 32 to 512 over t = 2: small enough to be asymptotic, large enough that RK4
  // stays far above round-off.
  const double measured = fitted_order(method, {32, 64, 128, 256, 512}, 2.0);
  EXPECT_NEAR(measured, order, 0.15) << name(method);
}

INSTANTIATE_TEST_SUITE_P(Integrators, CircleOrder,
                         ::testing::Values(OrderCase{Integrator::euler, 1.0}, OrderCase{Integrator::midpoint, 2.0},
                                           OrderCase{Integrator::rk4, 4.0},
                                           OrderCase{Integrator::symplectic_euler, 1.0},
                                           OrderCase{Integrator::verlet, 2.0}),
                         [](const auto& info) { return std::string(name(info.param.method)); });

TEST(CircleEnergy, EulerSpiralsOutSymplecticMethodsStayOnTheCircle) {
  for (Integrator method : kIntegrators) {
    CircleProblem problem(1.0, 0.0);
    SolverWorkspace<CircleProblem::State> workspace;
    for (int i = 0; i < 10000; ++i) step(method, problem, 0.05, workspace);
    const double drift = problem.energy() / 0.5;
    switch (method) {
      case Integrator::euler: EXPECT_GT(drift, 1e5) << "Euler gains (1 + h^2) per step"; break;
      case Integrator::symplectic_euler:
      case Integrator::verlet: EXPECT_NEAR(drift, 1.0, 0.03) << name(method); break;
      default: break;
    }
  }
}

TEST(Integrators, NamesRoundTrip) {
  for (Integrator m : kAllIntegrators) EXPECT_EQ(parse_integrator(name(m)), m);
  EXPECT_FALSE(parse_integrator("rk5").has_value());
}

}  // namespace
}  // namespace plume
