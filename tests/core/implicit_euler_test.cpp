// Implicit Euler: stable at any step on stiff problems, first order, the same answer from
// an analytic, a difference, a dense and a sparse Jacobian, and a clear refusal where it
// cannot step a system.
#include "core/integrators/implicit_euler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/counting_system.hpp"
#include "core/integrator.hpp"
#include "systems/reference/circle.hpp"
#include "systems/reference/decay.hpp"
#include "systems/reference/kepler.hpp"
#include "systems/reference/stiff_pair.hpp"
#include "tests/core/allocation_counter.hpp"
#include "tests/core/column_oscillators.hpp"

namespace plume {
namespace {

using Vector = Eigen::VectorXd;

TEST(ImplicitEuler, DecaysAtAThousandTimesEulersLimit) {
  const double k = 50.0;
  DecayProblem problem(k);
  SolverWorkspace<Vector> workspace;
  const double h = 1000.0 / k;
  double expected = 1.0;
  for (int i = 0; i < 20; ++i) {
    step(Integrator::implicit_euler, problem, h, workspace);
    expected /= 1.0 + h * k;  // x <- x / (1 + hk)
    EXPECT_GT(problem.value(), 0.0) << "no oscillation";
    EXPECT_NEAR(problem.value(), expected, 1e-12 * expected);
  }
}

TEST(ImplicitEuler, StaysBoundedOnTheStiffPairAtAStepOfOne) {
  StiffPairProblem problem(0.0, 1.0);
  SolverWorkspace<Vector> workspace;
  // Each step solves (I - hA) x1 = x0 exactly: the iteration of that matrix's inverse,
  // whose eigenvalues 1/(1 + h) and 1/(1 + 100 h) are both inside the unit circle.
  Eigen::Matrix2d a;
  a << -101.0, -100.0, 1.0, 0.0;
  const Eigen::Matrix2d inverse = (Eigen::Matrix2d::Identity() - a).inverse();
  Eigen::Vector2d expected(0.0, 1.0);
  double previous = 1.0;
  for (int i = 0; i < 30; ++i) {
    step(Integrator::implicit_euler, problem, 1.0, workspace);
    expected = inverse * expected;
    Vector x;
    problem.get_state(x);
    EXPECT_NEAR((x - Vector(expected)).lpNorm<Eigen::Infinity>(), 0.0, 1e-13);
    EXPECT_LT(x.lpNorm<Eigen::Infinity>(), previous);
    previous = x.lpNorm<Eigen::Infinity>();
  }
  EXPECT_LT(previous, 1e-8);  // ~2^-30: the slow mode's 1/(1 + h) a step
}

TEST(ImplicitEuler, ALinearStepTakesOneFactorisationAndTwoEvaluations) {
  StiffPairProblem problem;
  CountingSystem counted(problem);
  SolverWorkspace<Vector> workspace;
  implicit_euler_step(counted, 0.1, workspace);
  EXPECT_EQ(counted.evaluations(), 2u) << "one to solve, one to confirm";
  ImplicitEulerOptions differences;
  differences.finite_difference_jacobian = true;
  implicit_euler_step(counted, 0.1, workspace, differences);
  // Differences add one evaluation per unknown, and their Jacobian, good to ~1e-8, costs
  // the iteration a step more to converge.
  EXPECT_GE(counted.evaluations() - 2u, 2u + problem.dimension());
}

double circle_error(std::size_t steps) {
  CircleProblem problem(1.0, 0.5);
  SolverWorkspace<Vector> workspace;
  const double h = 2.0 / static_cast<double>(steps);
  for (std::size_t i = 0; i < steps; ++i) step(Integrator::implicit_euler, problem, h, workspace);
  Vector x;
  problem.get_state(x);
  return (x - problem.exact(problem.time())).lpNorm<Eigen::Infinity>();
}

TEST(ImplicitEuler, IsFirstOrder) {
  const double order = std::log2(circle_error(512) / circle_error(1024));
  EXPECT_NEAR(order, 1.0, 0.15);
}

TEST(ImplicitEuler, SpiralsInwardsOnTheCircle) {
  // |x1| = |x0| / sqrt(1 + h^2): the mirror image of explicit Euler's outward spiral.
  CircleProblem problem(1.0, 0.0);
  SolverWorkspace<Vector> workspace;
  const double h = 0.1;
  const int steps = static_cast<int>(std::round(2.0 * std::numbers::pi / h));
  for (int i = 0; i < steps; ++i) step(Integrator::implicit_euler, problem, h, workspace);
  EXPECT_NEAR(std::sqrt(2.0 * problem.energy()), std::pow(1.0 + h * h, -0.5 * steps), 1e-12);
}

TEST(ImplicitEuler, DifferenceAndAnalyticJacobiansAgreeOnKepler) {
  KeplerProblem analytic, differences;
  SolverWorkspace<Vector> wa, wd;
  ImplicitEulerOptions by_differences;
  by_differences.finite_difference_jacobian = true;
  for (int i = 0; i < 100; ++i) {
    implicit_euler_step(analytic, 0.01, wa);
    implicit_euler_step(differences, 0.01, wd, by_differences);
  }
  Vector a, d;
  analytic.get_state(a);
  differences.get_state(d);
  // Newton converges to the same root whichever Jacobian leads it there.
  EXPECT_LT((a - d).lpNorm<Eigen::Infinity>(), 1e-9);
}

// The heat equation on a rod of n cells with cold ends, u' = (u[i-1] - 2u[i] + u[i+1]) / dx^2:
// stiff (eigenvalues down to -4/dx^2) and tridiagonal.
template <bool kSparseJacobian>
class HeatRod {
 public:
  using Algebra = EigenAlgebra<double>;
  using State = Vector;
  static constexpr bool second_order = false;

  explicit HeatRod(Eigen::Index n) : u_(n), scale_(static_cast<double>((n + 1) * (n + 1))) {
    for (Eigen::Index i = 0; i < n; ++i) u_[i] = std::sin(std::numbers::pi * static_cast<double>(i + 1) / (n + 1));
  }
  [[nodiscard]] std::size_t dimension() const { return static_cast<std::size_t>(u_.size()); }
  [[nodiscard]] double time() const { return t_; }
  void set_time(double t) { t_ = t; }
  void get_state(State& x) const { x = u_; }
  void set_state(const State& x) { u_ = x; }
  void derivative(State& du) const {
    const Eigen::Index n = u_.size();
    for (Eigen::Index i = 0; i < n; ++i) {
      const double left = i > 0 ? u_[i - 1] : 0.0, right = i + 1 < n ? u_[i + 1] : 0.0;
      du[i] = scale_ * (left - 2.0 * u_[i] + right);
    }
  }
  void jacobian(Eigen::SparseMatrix<double>& j) const
    requires kSparseJacobian
  {
    const Eigen::Index n = u_.size();
    std::vector<Eigen::Triplet<double>> entries;
    for (Eigen::Index i = 0; i < n; ++i) {
      entries.emplace_back(i, i, -2.0 * scale_);
      if (i > 0) entries.emplace_back(i, i - 1, scale_);
      if (i + 1 < n) entries.emplace_back(i, i + 1, scale_);
    }
    j.resize(n, n);
    j.setFromTriplets(entries.begin(), entries.end());
  }

 private:
  State u_;
  double scale_;
  double t_ = 0.0;
};

static_assert(SparseJacobianSystem<HeatRod<true>>);
static_assert(!SparseJacobianSystem<HeatRod<false>> && !DenseJacobianSystem<HeatRod<false>>);

TEST(ImplicitEuler, SparseAndDifferenceJacobiansSolveTheSameStiffRod) {
  const Eigen::Index n = 150;  // beyond kDenseNewtonLimit: the difference Jacobian goes sparse too
  HeatRod<true> sparse(n);
  HeatRod<false> differences(n);
  SolverWorkspace<Vector> ws, wd;
  const double h = 0.01;  // h |lambda_max| ~ 900: explicit Euler would explode at once
  for (int i = 0; i < 10; ++i) {
    step(Integrator::implicit_euler, sparse, h, ws);
    step(Integrator::implicit_euler, differences, h, wd);
  }
  Vector a, d;
  sparse.get_state(a);
  differences.get_state(d);
  EXPECT_LT((a - d).lpNorm<Eigen::Infinity>(), 1e-8);
  // The sine is an eigenvector with lambda = -4 (n+1)^2 sin^2(pi / (2 (n+1))) ~ -pi^2, so
  // each step divides it by 1 - h lambda.
  const double lambda = -4.0 * (n + 1) * (n + 1) * std::pow(std::sin(std::numbers::pi / (2.0 * (n + 1))), 2);
  const double decay = std::pow(1.0 - h * lambda, -10);
  HeatRod<true> start(n);
  Vector u0;
  start.get_state(u0);
  EXPECT_LT((a - decay * u0).lpNorm<Eigen::Infinity>(), 1e-9);
}

// x' = x^2: from 1 it blows up at t = 1.
struct Blowup {
  using Algebra = EigenAlgebra<double>;
  using State = Vector;
  static constexpr bool second_order = false;
  Vector x = Vector::Constant(1, 1.0);
  double t = 0.0;
  std::size_t dimension() const { return 1; }
  double time() const { return t; }
  void set_time(double s) { t = s; }
  void get_state(State& y) const { y = x; }
  void set_state(const State& y) { x = y; }
  void derivative(State& dx) const { dx = x.cwiseProduct(x); }
};

TEST(ImplicitEuler, ADivergingNewtonIterationThrowsAndLeavesTheSystemAtItsStart) {
  // x' = x^2 from 1 with h = 10: x = 1 + 10 x^2 has no real root.
  Blowup problem;
  SolverWorkspace<Vector> workspace;
  EXPECT_THROW(step(Integrator::implicit_euler, problem, 10.0, workspace), std::runtime_error);
  EXPECT_EQ(problem.x[0], 1.0);
  EXPECT_EQ(problem.t, 0.0);
}

TEST(ImplicitEuler, ParticlePoolsAreRefusedWithTheReason) {
  ColumnOscillators<SerialExecutor> pool(10);
  SolverWorkspace<ColumnState<float>> workspace;
  try {
    step(Integrator::implicit_euler, pool, 0.01, workspace);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("implicit_euler needs a system whose state is an Eigen vector", 0), 0u)
        << e.what();
  }
}

TEST(ImplicitEuler, ADenseStepAllocatesNothingOnceTheWorkspaceIsSized) {
  KeplerProblem problem;
  SolverWorkspace<Vector> workspace;
  step(Integrator::implicit_euler, problem, 0.001, workspace);
  ImplicitEulerOptions differences;
  differences.finite_difference_jacobian = true;
  implicit_euler_step(problem, 0.001, workspace, differences);
  const std::size_t before = test_support::heap_allocations();
  for (int i = 0; i < 50; ++i) step(Integrator::implicit_euler, problem, 0.001, workspace);
  for (int i = 0; i < 50; ++i) implicit_euler_step(problem, 0.001, workspace, differences);
  EXPECT_EQ(test_support::heap_allocations(), before);
}

}  // namespace
}  // namespace plume
