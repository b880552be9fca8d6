// Implicit Euler on particles that nothing couples (particle_implicit_euler.hpp): with
// gravity and drag it is the exact backward Euler step, v1 = (v0 + h g) / (1 + h k / m),
// so it decays towards the terminal velocity m g / k at every step size, where explicit
// Euler (v1 = v0 (1 - h k / m) + h g) overshoots and diverges once h k / m > 2.
#include <gtest/gtest.h>

#include <cmath>

#include "systems/particle_system.hpp"

namespace plume {
namespace {

constexpr float kMass = 2.0f, kDrag = 4.0f;

ParticleSystem falling_particle(float vx, float vy) {
  ParticleModel model;
  model.forces = {Gravity{}, Drag{kDrag}};
  ParticleSystem system({2, {}}, std::move(model));
  system.pool().spawn(2);
  system.pool().column(Attribute::inverse_mass)[0] = 1.0f / kMass;
  system.pool().column(Attribute::vx)[0] = vx;
  system.pool().column(Attribute::vy)[0] = vy;
  system.pool().column(Attribute::inverse_mass)[1] = 0.0f;  // pinned
  return system;
}

TEST(ParticleImplicitEuler, IsExactBackwardEulerUnderGravityAndDrag) {
  for (double h : {0.01, 0.5, 10.0}) {  // h k / m = 0.02, 1 and 20
    ParticleSystem system = falling_particle(3.0f, 0.0f);
    double vx = 3.0, vy = 0.0, y = 0.0;
    for (int i = 0; i < 20; ++i) {
      system.step(Integrator::implicit_euler, h);
      vx = vx / (1.0 + h * kDrag / kMass);
      vy = (vy - h * 9.81) / (1.0 + h * kDrag / kMass);
      y += h * vy;
      const float* pool_vy = system.pool().column(Attribute::vy);
      ASSERT_NEAR(system.pool().column(Attribute::vx)[0], vx, 1e-5 * 3.0) << "h " << h << " step " << i;
      ASSERT_NEAR(pool_vy[0], vy, 1e-5 * (std::abs(vy) + 1.0)) << "h " << h << " step " << i;
      ASSERT_NEAR(system.pool().column(Attribute::py)[0], y, 1e-5 * (std::abs(y) + 1.0)) << "h " << h;
    }
    // Monotone towards the terminal velocity -m g / k = -4.905 m/s, never past it.
    EXPECT_GE(system.pool().column(Attribute::vy)[0], -kMass * 9.81f / kDrag - 1e-4f);
    EXPECT_EQ(system.pool().column(Attribute::py)[1], 0.0f) << "the pinned particle stays";
  }
}

TEST(ParticleImplicitEuler, StaysBoundedWhereExplicitEulerDiverges) {
  const double h = 10.0;  // h k / m = 20: explicit Euler multiplies v by -19 a step
  ParticleSystem implicit = falling_particle(3.0f, 0.0f), explicit_ = falling_particle(3.0f, 0.0f);
  for (int i = 0; i < 10; ++i) {
    implicit.step(Integrator::implicit_euler, h);
    explicit_.step(Integrator::euler, h);
  }
  EXPECT_LT(std::abs(implicit.pool().column(Attribute::vx)[0]), 1e-6f);
  EXPECT_GT(std::abs(explicit_.pool().column(Attribute::vx)[0]), 1e10f);
}

}  // namespace
}  // namespace plume
