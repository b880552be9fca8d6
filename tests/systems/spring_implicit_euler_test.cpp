// Baraff-Witkin implicit Euler on spring-mass systems: exact backward Euler on a linear
// spring, and the stiff hanging cloth that explicit Euler cannot take at the same step.
#include "systems/spring_implicit_euler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "systems/cloth.hpp"
#include "systems/mechanical_energy.hpp"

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
    solver.step(system.model(), span, p.column(Attribute::inverse_mass), mass.data(), t, h);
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

ClothDescription stiff_cloth() {
  ClothDescription c;
  c.width = 32;
  c.height = 32;
  c.spacing = 0.05f;
  c.particle_mass = 0.001f;                 // 1 g
  c.stretch = {10000.0f, 0.5f};            // 10,000 N/m
  c.shear = {1000.0f, 0.2f};
  c.bend = {100.0f, 0.05f};
  c.pinned_corners = {ClothCorner::top_left, ClothCorner::top_right};
  return c;
}

ParticleSystem hanging_cloth() {
  ParticleModel model;
  model.forces = {Gravity{}};
  return make_spring_system(make_cloth(stiff_cloth()), std::move(model));
}

TEST(SpringImplicitEuler, StiffClothHangsStablyAtThirtyHertz) {
  ParticleSystem cloth = hanging_cloth();
  ImplicitStepper stepper(cloth);
  const double h = 1.0 / 30;
  double previous = mechanical_energy(cloth).total();
  for (int i = 0; i < 300; ++i) {  // ten seconds
    stepper.step(h);
    ASSERT_TRUE(state_is_finite(cloth.pool())) << "step " << i;
    const double energy = mechanical_energy(cloth).total();
    ASSERT_LE(energy, previous + 1e-9 * std::abs(previous)) << "energy grew at step " << i;
    previous = energy;
    ASSERT_LT(max_spring_stretch(cloth), 1.10) << "Provot's 10% bound, step " << i;
  }
  EXPECT_LT(mechanical_energy(cloth).kinetic, 1e-9) << "at rest after ten seconds";
  // Hanging: the free bottom edge sits below the pinned top edge.
  EXPECT_LT(cloth.pool().column(Attribute::py)[31 * 32 + 16], cloth.pool().column(Attribute::py)[0] - 1.0f);
}

TEST(SpringImplicitEuler, ExplicitEulerBlowsUpOnTheSameClothAndStep) {
  // omega = sqrt(k/m) ~ 3200 rad/s: h omega ~ 100, fifty times Euler's limit of 2.
  ParticleSystem cloth = hanging_cloth();
  bool exploded = false;
  for (int i = 0; i < 30 && !exploded; ++i) {
    cloth.step(Integrator::euler, 1.0 / 30);
    exploded = !state_is_finite(cloth.pool()) || max_spring_stretch(cloth) > 10.0;
  }
  EXPECT_TRUE(exploded);
}

}  // namespace
}  // namespace plume
