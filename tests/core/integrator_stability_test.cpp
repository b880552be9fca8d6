// The stability suite's model problems, each case against its analytic bound.
//   Decay x' = -kx: explicit Euler multiplies x by (1 - hk) a step, so it diverges for
//   h > 2/k; implicit Euler multiplies it by 1 / (1 + hk), a monotone decay at every h.
//   Harmonic oscillator x'' = -w^2 x, 100,000 steps: explicit Euler multiplies the energy
//   by exactly 1 + h^2 w^2 a step, implicit Euler by 1 / (1 + h^2 w^2); symplectic Euler and
//   Verlet conserve a modified energy within O(h w) and O(h^2 w^2) of the true one, so the
//   true energy stays in a band around its start for ever.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/integrator.hpp"
#include "systems/reference/damped_spring.hpp"
#include "systems/reference/decay.hpp"

namespace plume {
namespace {

constexpr double kK = 10.0;

TEST(DecayStability, ExplicitEulerDivergesAboveTwoOverK) {
  for (double factor : {2.01, 2.5, 4.0, 10.0}) {
    const double h = factor / kK;
    DecayProblem problem(kK);
    SolverWorkspace<DecayProblem::State> workspace;
    constexpr int kSteps = 100;  // 9^100 ~ 3e95 at h = 10/k: still a double
    for (int i = 0; i < kSteps; ++i) step(Integrator::euler, problem, h, workspace);
    const double expected = std::pow(1.0 - h * kK, kSteps);  // |1 - hk| > 1
    EXPECT_GT(std::abs(problem.value()), 1.0) << "h = " << factor << "/k";
    EXPECT_NEAR(problem.value() / expected, 1.0, 1e-9) << "h = " << factor << "/k";
  }
}

TEST(DecayStability, ImplicitEulerDecaysMonotonicallyAtEveryStepUpToAThousandOverK) {
  // 61 steps sizes, geometric from 0.001/k to 1000/k, 1/k and 2/k among them.
  for (int e = -30; e <= 30; ++e) {
    const double h = std::pow(10.0, e / 10.0) / kK;
    DecayProblem problem(kK);
    SolverWorkspace<DecayProblem::State> workspace;
    double previous = problem.value();
    for (int i = 1; i <= 50; ++i) {
      step(Integrator::implicit_euler, problem, h, workspace);
      const double x = problem.value();
      ASSERT_GE(x, 0.0) << "no sign flip, h k = " << h * kK << ", step " << i;
      ASSERT_LT(x, previous) << "decays every step, h k = " << h * kK << ", step " << i;
      ASSERT_NEAR(x / std::pow(1.0 + h * kK, -i), 1.0, 1e-9) << "h k = " << h * kK;
      previous = x;
      if (x == 0.0) break;  // underflow at the largest steps: decayed all the way
    }
  }
}

constexpr double kOmega = 1.0;  // k = 1 on a unit mass
constexpr double kH = 0.01;
constexpr int kSteps = 100'000;  // 1000 s, about 159 periods

struct EnergyRecord {
  double first = 0.0, lowest = 0.0, highest = 0.0, last = 0.0;
  bool ever_grew = false, ever_shrank = false;
};

EnergyRecord oscillate(Integrator method) {
  DampedSpringProblem spring(kOmega * kOmega, 0.0);
  SolverWorkspace<DampedSpringProblem::State> workspace;
  EnergyRecord r;
  r.first = r.lowest = r.highest = r.last = spring.energy();
  for (int i = 0; i < kSteps; ++i) {
    step(method, spring, kH, workspace);
    const double e = spring.energy();
    r.ever_grew = r.ever_grew || e > r.last;
    r.ever_shrank = r.ever_shrank || e < r.last;
    r.lowest = std::min(r.lowest, e);
    r.highest = std::max(r.highest, e);
    r.last = e;
  }
  return r;
}

TEST(OscillatorStability, ExplicitEulersEnergyGrowsEveryStep) {
  const EnergyRecord r = oscillate(Integrator::euler);
  EXPECT_FALSE(r.ever_shrank);
  // (1 + h^2 w^2)^N = e^(N ln(1 + 1e-4)) ~ e^10 ~ 22,000.
  EXPECT_NEAR(std::log(r.last / r.first), kSteps * std::log1p(kH * kH * kOmega * kOmega), 1e-6);
}

TEST(OscillatorStability, ImplicitEulersEnergyNeverGrows) {
  const EnergyRecord r = oscillate(Integrator::implicit_euler);
  EXPECT_FALSE(r.ever_grew);
  EXPECT_NEAR(std::log(r.last / r.first), -kSteps * std::log1p(kH * kH * kOmega * kOmega), 1e-6);
}

TEST(OscillatorStability, SymplecticEulerStaysInABandOfWidthHOmega) {
  const EnergyRecord r = oscillate(Integrator::symplectic_euler);
  EXPECT_LE(r.highest / r.first - 1.0, kH * kOmega);
  EXPECT_LE(1.0 - r.lowest / r.first, kH * kOmega);
}

TEST(OscillatorStability, VerletStaysInABandOfWidthHOmegaSquared) {
  const EnergyRecord r = oscillate(Integrator::verlet);
  EXPECT_LE(r.highest / r.first - 1.0, kH * kH * kOmega * kOmega);
  EXPECT_LE(1.0 - r.lowest / r.first, kH * kH * kOmega * kOmega);
}

}  // namespace
}  // namespace plume
