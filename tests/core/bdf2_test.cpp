// BDF2 on Eigen-vector systems: second order on an oscillator with an analytic solution,
// far less numerical damping than implicit Euler at the same large step, exact on a linear
// decay's recurrence, and a bootstrap with implicit Euler whenever its history does not hold.
#include "core/integrators/bdf2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/integrator.hpp"
#include "systems/reference/damped_spring.hpp"
#include "systems/reference/decay.hpp"

namespace plume {
namespace {

using Vector = Eigen::VectorXd;

// |x - exact| at t = 1 on x'' = -100 x - 0.2 x' (w ~ 10 rad/s) in `steps` steps.
double spring_error(Integrator method, int steps) {
  DampedSpringProblem problem(100.0, 0.2);
  SolverWorkspace<Vector> workspace;
  for (int i = 0; i < steps; ++i) step(method, problem, 1.0 / steps, workspace);
  Vector x;
  problem.get_state(x);
  return (x - problem.exact(problem.time())).lpNorm<Eigen::Infinity>();
}

TEST(Bdf2, ConvergesAtSecondOrderOnADampedSpring) {
  // Halving h from 1/200 to 1/400 quarters BDF2's error and halves implicit Euler's.
  const double bdf2_order = std::log2(spring_error(Integrator::bdf2, 200) / spring_error(Integrator::bdf2, 400));
  const double euler_order =
      std::log2(spring_error(Integrator::implicit_euler, 200) / spring_error(Integrator::implicit_euler, 400));
  EXPECT_NEAR(bdf2_order, 2.0, 0.1);
  EXPECT_NEAR(euler_order, 1.0, 0.1);
}

TEST(Bdf2, KeepsAnUndampedOscillatorsEnergyWhereImplicitEulerLosesIt) {
  // w = 10 rad/s at h = 1/60 (wh = 1/6), five periods: implicit Euler multiplies the energy
  // by 1/(1 + (wh)^2) a step (0.6% left after 188 steps); BDF2 by ~1 - (wh)^4/2 after its
  // implicit Euler first step's 1/(1 + (wh)^2) (~90% left).
  const double w = 10.0, h = 1.0 / 60;
  const int steps = static_cast<int>(std::round(5 * 2 * std::numbers::pi / w / h));
  const auto energy_left = [&](Integrator method) {
    DampedSpringProblem problem(w * w, 0.0);
    const double start = problem.energy();
    SolverWorkspace<Vector> workspace;
    for (int i = 0; i < steps; ++i) step(method, problem, h, workspace);
    return problem.energy() / start;
  };
  const double bdf2 = energy_left(Integrator::bdf2), euler = energy_left(Integrator::implicit_euler);
  EXPECT_NEAR(euler, std::pow(1.0 + w * w * h * h, -steps), 1e-9);
  EXPECT_GT(bdf2, 0.85);
  EXPECT_LE(bdf2, 1.0) << "A-stable: it never gains energy";
}

TEST(Bdf2, FollowsTheBackwardDifferenceRecurrenceOnADecay) {
  // On x' = -k x the first step is implicit Euler's, x1 = x0 / (1 + hk); then
  // (3/2 + hk) x_{n+1} = 2 x_n - x_{n-1}/2, exactly.
  const double k = 3.0, h = 0.1;
  DecayProblem problem(k);
  SolverWorkspace<Vector> workspace;
  double previous = problem.value();
  step(Integrator::bdf2, problem, h, workspace);
  double current = problem.value();
  EXPECT_NEAR(current, previous / (1.0 + h * k), 1e-14);
  for (int i = 0; i < 10; ++i) {
    step(Integrator::bdf2, problem, h, workspace);
    const double expected = (2.0 * current - 0.5 * previous) / (1.5 + h * k);
    EXPECT_NEAR(problem.value(), expected, 1e-14) << "step " << i;
    previous = current;
    current = problem.value();
  }
  EXPECT_NEAR(problem.time(), 1.1, 1e-12);
}

TEST(Bdf2, BootstrapsAgainWhenTheStepChanges) {
  // A step of another h is implicit Euler's: the history belongs to the old h.
  const double k = 3.0;
  DecayProblem problem(k);
  SolverWorkspace<Vector> workspace;
  step(Integrator::bdf2, problem, 0.1, workspace);
  step(Integrator::bdf2, problem, 0.1, workspace);
  const double before = problem.value();
  step(Integrator::bdf2, problem, 0.05, workspace);
  EXPECT_NEAR(problem.value(), before / (1.0 + 0.05 * k), 1e-14);
}

}  // namespace
}  // namespace plume
