// The reference problems' exact solutions, checked against their own equations: the
// derivative of exact(t) by central differences is f(exact(t)), exact(0) is the start, the
// analytic Jacobians match differences, and the invariants hold along the exact motion.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <initializer_list>
#include <set>
#include <string>

#include "systems/reference/circle.hpp"
#include "systems/reference/damped_spring.hpp"
#include "systems/reference/decay.hpp"
#include "systems/reference/kepler.hpp"
#include "systems/reference/projectile.hpp"
#include "systems/reference/reference_problems.hpp"
#include "systems/reference/stiff_pair.hpp"

namespace plume {
namespace {

using Vector = Eigen::VectorXd;

// f at a given state and time.
template <class Problem>
Vector slope_at(Problem problem, const Vector& x, double t) {
  problem.set_state(x);
  problem.set_time(t);
  Vector dx(x.size());
  problem.derivative(dx);
  return dx;
}

// d/dt exact(t) = f(exact(t)), by a fourth-order central difference (error ~ d^4 |x^(5)|).
// d must resolve the fastest time scale: 1e-3 for the slow problems, 1e-5 for the stiff pair's
// e^{-100 t}.
template <class Problem>
void expect_exact_solves_the_ode(const Problem& problem, std::initializer_list<double> times, double d = 1e-3) {
  Vector start;
  problem.get_state(start);
  EXPECT_LT((problem.exact(0.0) - start).template lpNorm<Eigen::Infinity>(), 1e-15);
  for (double t : times) {
    const Vector difference =
        (problem.exact(t - 2 * d) - 8 * problem.exact(t - d) + 8 * problem.exact(t + d) - problem.exact(t + 2 * d)) /
        (12 * d);
    const Vector f = slope_at(problem, problem.exact(t), t);
    EXPECT_LT((difference - f).template lpNorm<Eigen::Infinity>(), 1e-8 * std::max(1.0, f.template lpNorm<Eigen::Infinity>()))
        << "t = " << t;
  }
}

// The analytic Jacobian against central differences of f at the state x.
template <class Problem>
void expect_jacobian_matches_differences(const Problem& problem, const Vector& x) {
  Problem at = problem;
  at.set_state(x);
  Eigen::MatrixXd analytic;
  at.jacobian(analytic);
  const double d = 1e-6;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    Vector up = x, down = x;
    up[j] += d;
    down[j] -= d;
    const Vector column = (slope_at(problem, up, 0.0) - slope_at(problem, down, 0.0)) / (2 * d);
    EXPECT_LT((analytic.col(j) - column).lpNorm<Eigen::Infinity>(), 1e-6 * std::max(1.0, column.lpNorm<Eigen::Infinity>()))
        << "column " << j;
  }
}

TEST(ReferenceProblems, CircleExactSolvesItsOde) {
  const CircleProblem p(1.0, 0.5);
  expect_exact_solves_the_ode(p, {0.3, 1.0, 5.0});
  expect_jacobian_matches_differences(p, p.exact(1.0));
}

TEST(ReferenceProblems, DecayExactSolvesItsOde) {
  const DecayProblem p(10.0, 2.0);
  expect_exact_solves_the_ode(p, {0.01, 0.1, 0.5});
  expect_jacobian_matches_differences(p, p.exact(0.1));
}

TEST(ReferenceProblems, DampedSpringExactSolvesItsOdeAndLosesEnergy) {
  DampedSpringProblem p(4.0, 0.4, 1.0, -0.5);
  expect_exact_solves_the_ode(p, {0.5, 2.0, 7.0});
  expect_jacobian_matches_differences(p, p.exact(2.0));
  double previous = p.energy();
  for (double t = 0.25; t <= 10.0; t += 0.25) {
    p.set_state(p.exact(t));
    EXPECT_LE(p.energy(), previous);
    previous = p.energy();
  }
  EXPECT_THROW(DampedSpringProblem(1.0, 2.0), std::invalid_argument) << "critically damped";
}

TEST(ReferenceProblems, ProjectileExactSolvesItsOdeAndReachesTerminalVelocity) {
  const ProjectileProblem p({0.0, -9.81, 0.0}, 0.5, {1.0, 2.0, 3.0}, {4.0, 6.0, 2.0});
  expect_exact_solves_the_ode(p, {0.2, 1.0, 3.0});
  expect_jacobian_matches_differences(p, p.exact(1.0));
  const Vector late = p.exact(100.0);
  EXPECT_NEAR(late[3], 0.0, 1e-18);
  EXPECT_NEAR(late[4], -9.81 / 0.5, 1e-12);
}

TEST(ReferenceProblems, KeplerExactSolvesItsOdeAndConservesItsInvariants) {
  KeplerProblem p;
  expect_exact_solves_the_ode(p, {0.1, 1.0, 3.0, 5.5});
  expect_jacobian_matches_differences(p, p.exact(2.0));
  for (double t = 0.0; t < 7.0; t += 0.37) {
    p.set_state(p.exact(t));
    EXPECT_NEAR(p.energy(), -0.5, 1e-14) << "t = " << t;
    EXPECT_NEAR(p.angular_momentum(), 0.8, 1e-14) << "t = " << t;
  }
  // q0 = (0.4, 0), p0 = (0, 2); aphelion (-1.6, 0) half a period on; back at 2 pi.
  const Vector start = p.exact(0.0);
  EXPECT_NEAR(start[0], 0.4, 1e-15);
  EXPECT_NEAR(start[3], 2.0, 1e-15);
  EXPECT_NEAR(p.exact(std::numbers::pi)[0], -1.6, 1e-14);
  EXPECT_LT((p.exact(p.period()) - start).lpNorm<Eigen::Infinity>(), 1e-14);
}

TEST(ReferenceProblems, StiffPairExactSolvesItsOdeOnBothTimeScales) {
  const StiffPairProblem p(0.0, 1.0);
  expect_exact_solves_the_ode(p, {0.005, 0.02, 0.5, 2.0}, 1e-5);
  expect_jacobian_matches_differences(p, p.exact(0.01));
  // After the fast transient, x follows the slow eigenvector (-1, 1).
  const Vector late = p.exact(1.0);
  EXPECT_NEAR(late[0], -late[1], 1e-15);
  EXPECT_NEAR(late[1], 100.0 / 99.0 * std::exp(-1.0), 1e-15);
}

TEST(ReferenceProblems, RegistryNamesEveryProblemOnce) {
  std::set<std::string> names;
  for (const ReferenceProblem& p : reference_problems()) {
    EXPECT_TRUE(names.insert(std::string(p.name)).second) << p.name;
    EXPECT_EQ(find_reference_problem(p.name), &p);
    EXPECT_GT(p.t_end, 0.0);
  }
  EXPECT_EQ(names, (std::set<std::string>{"circle", "decay", "damped_spring", "projectile", "kepler", "stiff_pair"}));
  EXPECT_EQ(find_reference_problem("kepller"), nullptr);
}

TEST(ReferenceProblems, RunnersMeasureErrorAndWork) {
  const ReferenceProblem& kepler = *find_reference_problem("kepler");
  const RunOutcome rk4 = kepler.run(*find_accuracy_method("rk4"), {.t_end = kepler.t_end, .steps = 2000});
  EXPECT_EQ(rk4.steps, 2000u);
  EXPECT_EQ(rk4.derivative_evaluations, 8000u);
  EXPECT_LT(rk4.error, 1e-7);
  EXPECT_NEAR(rk4.solution_size, 2.0, 1e-12);
  const RunOutcome peer = kepler.run(*find_accuracy_method("odeint_rk4"), {.t_end = kepler.t_end, .steps = 2000});
  EXPECT_EQ(peer.derivative_evaluations, 8000u);
  EXPECT_NEAR(peer.error, rk4.error, 1e-3 * rk4.error) << "the same classic RK4";
  const RunOutcome adaptive = kepler.run(*find_accuracy_method("dopri54"), {.t_end = kepler.t_end, .tolerance = 1e-8});
  EXPECT_GT(adaptive.steps, 10u);
  EXPECT_LT(adaptive.error, 1e-5);
  const RunOutcome odeint = kepler.run(*find_accuracy_method("odeint_dopri5"), {.t_end = kepler.t_end, .tolerance = 1e-8});
  EXPECT_GT(odeint.steps, 10u);
  EXPECT_LT(odeint.error, 1e-5);
}

TEST(ReferenceProblems, FailedAndExplodedRunsReportTheirError) {
  // Implicit Euler spirals the planet into the sun, where Newton's method gives up.
  const ReferenceProblem& kepler = *find_reference_problem("kepler");
  const RunOutcome r = kepler.run(*find_accuracy_method("implicit_euler"), {.t_end = kepler.t_end, .steps = 64});
  EXPECT_TRUE(std::isinf(r.error));
  // Euler at h = 0.1 on the stiff pair: the fast mode grows by |1 - 100 h| = 9 a step.
  const ReferenceProblem& stiff = *find_reference_problem("stiff_pair");
  EXPECT_GT(stiff.run(*find_accuracy_method("euler"), {.t_end = 1.0, .steps = 10}).error, 1e6);
}

}  // namespace
}  // namespace plume
