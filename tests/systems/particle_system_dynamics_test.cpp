// The particle system against analytic solutions: a projectile with linear drag, and two
// masses on a spring.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "systems/particle_system.hpp"

namespace plume {
namespace {

// x(t) = x0 + v_inf t + (v0 - v_inf)(1 - e^{-kt})/k with v_inf = g/k, for f = m g - k v, m = 1.
double drag_projectile(double x0, double v0, double g, double k, double t) {
  const double v_inf = g / k;
  return x0 + v_inf * t + (v0 - v_inf) * (1.0 - std::exp(-k * t)) / k;
}

double projectile_error(Integrator method, double h) {
  const float k = 0.8f;
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -9.81f, 0.0f}}, Drag{k}};
  ParticleSystem system({3000, {}}, std::move(model));  // three chunks, the last one partial
  system.pool().spawn(3000);
  for (std::size_t i = 0; i < 3000; ++i) {
    system.pool().column(Attribute::vx)[i] = static_cast<float>(i % 7);
    system.pool().column(Attribute::vy)[i] = 10.0f;
  }
  const int steps = static_cast<int>(std::lround(2.0 / h));
  for (int i = 0; i < steps; ++i) system.step(method, h);
  double worst = 0;
  for (std::size_t i = 0; i < 3000; ++i) {
    const double ex = drag_projectile(0, static_cast<double>(i % 7), 0, k, 2.0);
    const double ey = drag_projectile(0, 10, -9.81, k, 2.0);
    worst = std::max({worst, std::abs(system.pool().column(Attribute::px)[i] - ex),
                      std::abs(system.pool().column(Attribute::py)[i] - ey)});
  }
  return worst;
}

TEST(ParticleSystemDynamics, ProjectileWithDragConvergesAtEachMethodsOrder) {
  // Float state: stay where truncation dominates round-off.
  EXPECT_NEAR(std::log2(projectile_error(Integrator::euler, 0.02) / projectile_error(Integrator::euler, 0.01)),
              1.0, 0.15);
  EXPECT_NEAR(
      std::log2(projectile_error(Integrator::midpoint, 0.1) / projectile_error(Integrator::midpoint, 0.05)), 2.0,
      0.2);
  EXPECT_NEAR(std::log2(projectile_error(Integrator::verlet, 0.1) / projectile_error(Integrator::verlet, 0.05)),
              2.0, 0.2);
  EXPECT_LT(projectile_error(Integrator::rk4, 0.05), 1e-4);
}

TEST(ParticleSystemDynamics, TwoMassesOnASpringOscillateAtTheirNormalFrequency) {
  // Equal masses m on a spring k: the separation oscillates at omega = sqrt(2k/m) and the
  // centre of mass drifts at its initial velocity.
  const float k = 50.0f;
  ParticleModel model;
  model.springs = SpringSet({{0, 1, 1.0f, k, 0.0f}}, 2);
  ParticleSystem system({2, {}}, std::move(model));
  system.pool().spawn(2);
  auto* x = system.pool().column(Attribute::px);
  auto* vz = system.pool().column(Attribute::vz);
  x[0] = 0.0f;
  x[1] = 1.2f;  // stretched by 0.2
  vz[0] = vz[1] = 0.5f;
  const double omega = std::sqrt(2.0 * k);
  const double h = 1e-3;
  const int steps = static_cast<int>(std::lround(1.0 / h));
  for (int i = 0; i < steps; ++i) system.step(Integrator::rk4, h);
  const double separation = 1.0 + 0.2 * std::cos(omega * 1.0);
  EXPECT_NEAR(x[1] - x[0], separation, 1e-4);
  EXPECT_NEAR(0.5 * (x[0] + x[1]), 0.6, 1e-5) << "momentum conserved";
  EXPECT_NEAR(system.pool().column(Attribute::pz)[0], 0.5, 1e-4);
}

TEST(ParticleSystemDynamics, PinnedParticlesDoNotMove) {
  ParticleModel model;
  model.forces = {Gravity{}, Wind{{5, 0, 0}, 1.0f, 0.0f, 0.0f}};
  model.springs = SpringSet({{0, 1, 1.0f, 100.0f, 1.0f}}, 2);
  ParticleSystem system({2, {}}, std::move(model));
  system.pool().spawn(2);
  system.pool().column(Attribute::inverse_mass)[0] = 0.0f;
  system.pool().column(Attribute::px)[1] = 1.0f;
  for (int i = 0; i < 1000; ++i) system.step(Integrator::symplectic_euler, 1e-3);
  EXPECT_EQ(system.pool().column(Attribute::px)[0], 0.0f);
  EXPECT_EQ(system.pool().column(Attribute::py)[0], 0.0f);
  EXPECT_LT(system.pool().column(Attribute::py)[1], -0.05f) << "the free end hangs";
  EXPECT_NEAR(system.time(), 1.0, 1e-9);
}

}  // namespace
}  // namespace plume
