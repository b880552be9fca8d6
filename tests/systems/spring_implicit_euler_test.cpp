// Baraff-Witkin implicit Euler on spring-mass systems: exact backward Euler on a linear
// spring, driven directly (the engine's own path through ParticleSystem::step is in
// spring_stability_test.cpp).
#include "systems/spring_implicit_euler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "systems/particle_system.hpp"


namespace plume {
namespace {

// Drives a ParticleSystem's pool with the implicit spring step, as the engine's coupled
// path does between its collision phases.
struct ImplicitStepper {
  ParticleSystem& system;
  SpringImplicitEuler solver;
  std::vector<float> mass;
  double t = 0.0;

  explicit ImplicitStepper(ParticleSystem& s) : system(s), mass(s.pool().alive()) {
    const float* inverse_mass = s.pool().column(Attribute::inverse_mass);
    for (std::size_t i = 0; i < mass.size(); ++i) mass[i] = inverse_mass[i] > 0.0f ? 1.0f / inverse_mass[i] : 0.0f;
  }
  void step(double h) {
    ParticlePool& p = system.pool();
    const ParticleSpan span{p.alive(), p.column(Attribute::px), p.column(Attribute::py), p.column(Attribute::pz),
                            p.column(Attribute::vx), p.column(Attribute::vy), p.column(Attribute::vz)};
    solver.step(system.model(), span, p.column(Attribute::inverse_mass), mass.data(), t, 0, h);
    t += h;
  }
};

TEST(SpringImplicitEuler, IsExactBackwardEulerOnALinearSpring) {
  // A 2 kg mass on a 200 N/m spring to a pinned anchor, displaced along the spring:
  // omega^2 = 100. Backward Euler multiplies omega^2 x^2 + v^2 by exactly 1 / (1 + h^2 omega^2)
  // each step.
  ParticleModel model;
  model.springs = SpringSet({{0, 1, 1.0f, 200.0f, 0.0f}}, 2);
  ParticleSystem system({2, {}}, std::move(model));
  system.pool().spawn(2);
  system.pool().column(Attribute::inverse_mass)[0] = 0.0f;
  system.pool().column(Attribute::inverse_mass)[1] = 0.5f;
  system.pool().column(Attribute::px)[1] = 1.3f;
  ImplicitStepper stepper(system);
  const double h = 0.05, omega2 = 100.0;
  const auto invariant = [&] {
    const double x = system.pool().column(Attribute::px)[1] - 1.0, v = system.pool().column(Attribute::vx)[1];
    return omega2 * x * x + v * v;
  };
  for (int i = 0; i < 20; ++i) {
    const double before = invariant();
    stepper.step(h);
    EXPECT_NEAR(invariant() / before, 1.0 / (1.0 + h * h * omega2), 1e-4) << "step " << i;
  }
  EXPECT_EQ(system.pool().column(Attribute::px)[0], 0.0f) << "the anchor stays pinned";
}

}  // namespace
}  // namespace plume
