// BDF2 on spring meshes (SpringImplicitEuler::step_bdf2 through ParticleSystem::step):
// second order against a linear spring's analytic motion, the energy implicit Euler damps
// away kept at a large step, the W4 cloth stable at 60 Hz, and a run resumed from the pool
// and its history identical to one never interrupted.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/pool_hash.hpp"
#include "systems/cloth.hpp"
#include "systems/mechanical_energy.hpp"
#include "systems/spring_mesh.hpp"

namespace plume {
namespace {

// A 1 kg particle on a 100 N/m spring of rest length 1 to a pinned anchor at the origin,
// displaced 0.3 m along it: x(t) = 1 + 0.3 cos(10 t), v(t) = -3 sin(10 t).
constexpr double kOmega = 10.0, kAmplitude = 0.3;

ParticleSystem spring_on_an_anchor() {
  ParticleModel model;
  model.springs = SpringSet({{0, 1, 1.0f, float(kOmega * kOmega), 0.0f}}, 2);
  ParticleSystem system({2, {}}, std::move(model));
  system.pool().spawn(2);
  system.pool().column(Attribute::inverse_mass)[0] = 0.0f;
  system.pool().column(Attribute::inverse_mass)[1] = 1.0f;
  system.pool().column(Attribute::px)[1] = float(1.0 + kAmplitude);
  return system;
}

// The error in phase space, sqrt(dx^2 + (dv/w)^2), after one second in `steps` steps: a
// measure that does not vanish where x's error crosses zero.
double spring_error(Integrator method, int steps) {
  ParticleSystem system = spring_on_an_anchor();
  for (int i = 0; i < steps; ++i) system.step(method, 1.0 / steps);
  const double t = system.time();
  const double dx = system.pool().column(Attribute::px)[1] - (1.0 + kAmplitude * std::cos(kOmega * t));
  const double dv = system.pool().column(Attribute::vx)[1] + kOmega * kAmplitude * std::sin(kOmega * t);
  return std::hypot(dx, dv / kOmega);
}

TEST(SpringBdf2, ConvergesAtSecondOrderOnALinearSpring) {
  // wh = 1/20 and 1/40: halving h quarters BDF2's error and halves implicit Euler's.
  const double bdf2 = std::log2(spring_error(Integrator::bdf2, 200) / spring_error(Integrator::bdf2, 400));
  const double euler =
      std::log2(spring_error(Integrator::implicit_euler, 200) / spring_error(Integrator::implicit_euler, 400));
  std::printf("measured orders: BDF2 %.3f, implicit Euler %.3f\n", bdf2, euler);
  EXPECT_NEAR(bdf2, 2.0, 0.15);
  EXPECT_NEAR(euler, 1.0, 0.15);
}

TEST(SpringBdf2, KeepsTheEnergyImplicitEulerDampsAwayAtSixtyHertz) {
  // wh = 1/6, five periods: implicit Euler keeps (1 + (wh)^2)^-N of the energy (0.6%),
  // BDF2 about (1 - N (wh)^4 / 2) / (1 + (wh)^2), its implicit Euler first step included (90%).
  const double h = 1.0 / 60;
  const int steps = static_cast<int>(std::round(5 * 2 * std::numbers::pi / kOmega / h));
  const auto energy_left = [&](Integrator method) {
    ParticleSystem system = spring_on_an_anchor();
    const double start = mechanical_energy(system).total();
    for (int i = 0; i < steps; ++i) system.step(method, h);
    return mechanical_energy(system).total() / start;
  };
  const double euler = energy_left(Integrator::implicit_euler), bdf2 = energy_left(Integrator::bdf2);
  EXPECT_NEAR(euler, std::pow(1.0 + kOmega * kOmega * h * h, -steps), 1e-3);
  EXPECT_GT(bdf2, 0.85);
  EXPECT_LT(bdf2, 1.0 + 1e-4) << "it never gains energy";
  std::printf("energy left after five periods at wh = 1/6: implicit Euler %.4f, BDF2 %.4f\n", euler, bdf2);
}

ParticleSystem hanging_cloth(std::uint32_t side) {
  ClothDescription c;  // the W4 cloth's springs, masses and spacing
  c.width = c.height = side;
  c.stretch = {10000.0f, 1.0f};
  c.shear = {1000.0f, 0.5f};
  c.bend = {100.0f, 0.1f};
  ParticleModel model;
  model.forces = {Gravity{}};
  return make_spring_system(make_cloth(c), std::move(model));
}

TEST(SpringBdf2, HangsTheW4ClothStablyAtSixtyHertz) {
  // 64 x 64, omega ~ 3200 rad/s: h omega ~ 50. The first fifth of a second of its fall.
  ParticleSystem cloth = hanging_cloth(64);
  const double start = mechanical_energy(cloth).total();
  double worst_stretch = 0.0;
  for (int i = 0; i < 12; ++i) {
    cloth.step(Integrator::bdf2, 1.0 / 60);
    ASSERT_TRUE(state_is_finite(cloth.pool())) << "step " << i;
    worst_stretch = std::max(worst_stretch, max_spring_stretch(cloth));
  }
  EXPECT_EQ(cloth.spring_history().step, 1.0 / 60) << "the steps after the first were BDF2's";
  EXPECT_LT(worst_stretch, 1.1);
  EXPECT_LT(mechanical_energy(cloth).total(), start) << "the springs' damping drains energy";
}

constexpr std::array<Attribute, 6> kState = {Attribute::px, Attribute::py, Attribute::pz,
                                             Attribute::vx, Attribute::vy, Attribute::vz};

std::string state_hash(const ParticleSystem& system) {
  StateHash hash;
  hash_pool(system.pool(), hash);
  return hash.hex();
}

TEST(SpringBdf2, ResumesBitIdenticallyFromThePoolAndItsHistory) {
  constexpr double kStep = 1.0 / 60;
  ParticleSystem original = hanging_cloth(12);
  for (int i = 0; i < 10; ++i) original.step(Integrator::bdf2, kStep);
  // A checkpoint's restore: a fresh system of the same mesh given the pool's state and the
  // history; another given the pool's state only.
  ParticleSystem resumed = hanging_cloth(12), forgetful = hanging_cloth(12);
  for (ParticleSystem* copy : {&resumed, &forgetful}) {
    for (Attribute a : kState) {
      std::copy_n(original.pool().column(a), original.pool().alive(), copy->pool().column(a));
    }
  }
  resumed.spring_history() = original.spring_history();
  for (int i = 0; i < 10; ++i) {
    original.step(Integrator::bdf2, kStep);
    resumed.step(Integrator::bdf2, kStep);
    forgetful.step(Integrator::bdf2, kStep);
  }
  EXPECT_EQ(state_hash(resumed), state_hash(original));
  EXPECT_NE(state_hash(forgetful), state_hash(original)) << "the history is state: without it the steps differ";
}

}  // namespace
}  // namespace plume
