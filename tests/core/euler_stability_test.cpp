// The lecture's speed limit of Euler on x' = -kx: each step multiplies x by (1 - hk), so the
// solution decays smoothly for h < 1/k, oscillates with shrinking amplitude for
// 1/k < h < 2/k, and oscillates with growing amplitude (explodes) for h > 2/k.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/integrator.hpp"
#include "systems/reference/decay.hpp"

namespace plume {
namespace {

std::vector<double> euler_trajectory(double k, double h, int steps) {
  DecayProblem problem(k);
  SolverWorkspace<DecayProblem::State> workspace;
  std::vector<double> xs{problem.value()};
  for (int i = 0; i < steps; ++i) {
    step(Integrator::euler, problem, h, workspace);
    xs.push_back(problem.value());
  }
  return xs;
}

int sign_changes(const std::vector<double>& xs) {
  int changes = 0;
  for (std::size_t i = 1; i < xs.size(); ++i) changes += (xs[i] < 0) != (xs[i - 1] < 0);
  return changes;
}

constexpr double kStiffness = 50.0;

TEST(EulerSpeedLimit, BelowOneOverKItDecaysWithoutOscillating) {
  const auto xs = euler_trajectory(kStiffness, 0.9 / kStiffness, 200);
  EXPECT_EQ(sign_changes(xs), 0);
  for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_LT(xs[i], xs[i - 1]);
  EXPECT_LT(std::abs(xs.back()), 1e-6);
}

TEST(EulerSpeedLimit, BetweenOneAndTwoOverKItOscillatesButDecays) {
  const auto xs = euler_trajectory(kStiffness, 1.5 / kStiffness, 200);
  EXPECT_EQ(sign_changes(xs), 200) << "every step flips the sign";
  for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_LT(std::abs(xs[i]), std::abs(xs[i - 1]));
}

TEST(EulerSpeedLimit, AboveTwoOverKItExplodes) {
  const auto xs = euler_trajectory(kStiffness, 2.1 / kStiffness, 200);
  EXPECT_EQ(sign_changes(xs), 200);
  for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_GT(std::abs(xs[i]), std::abs(xs[i - 1]));
  EXPECT_GT(std::abs(xs.back()), 1e8);  // |1 - 2.1|^200 = 1.1^200 ~ 2e8
}

TEST(EulerSpeedLimit, TheLimitIsSharpAtTwoOverK) {
  EXPECT_LT(std::abs(euler_trajectory(kStiffness, 1.99 / kStiffness, 2000).back()), 1.0);
  EXPECT_GT(std::abs(euler_trajectory(kStiffness, 2.01 / kStiffness, 2000).back()), 1.0);
}

TEST(EulerSpeedLimit, StepsFollowTheExactDecayWhenSmall) {
  DecayProblem problem(kStiffness);
  SolverWorkspace<DecayProblem::State> workspace;
  for (int i = 0; i < 1000; ++i) step(Integrator::rk4, problem, 1e-4, workspace);
  EXPECT_NEAR(problem.value(), problem.exact(0.1)[0], 1e-12);
}

}  // namespace
}  // namespace plume
