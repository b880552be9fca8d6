// Pools with ages live and die inside the step: ageing, kill marks, the look for the age,
// deterministic compaction, deaths recorded in index order; and particles at rest on a
// rough plane stay put.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "core/pool_hash.hpp"
#include "systems/particle_system.hpp"

namespace plume {
namespace {

const tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

constexpr ColumnGroup kAll = ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size;
constexpr double kStep = 1.0 / 64.0;  // a binary fraction: ages add up exactly

// n particles in a line, particle i living (i % 13 + 1) steps.
ParticleSystem mortal_line(std::size_t n, ParticleModel model = {}) {
  ParticleSystem system({n, kAll}, std::move(model));
  system.pool().spawn(n);
  for (std::size_t i = 0; i < n; ++i) {
    system.pool().column(Attribute::px)[i] = static_cast<float>(i);
    system.pool().column(Attribute::vy)[i] = 1.0f;
    system.pool().column(Attribute::lifetime)[i] = static_cast<float>((i % 13 + 1) * kStep);
  }
  return system;
}

TEST(LifeCycle, ParticlesDieInTheStepTheirAgeReachesTheirLifetime) {
  ParticleSystem system = mortal_line(5000);
  for (std::size_t step = 1; step <= 13; ++step) {
    system.step(Integrator::symplectic_euler, kStep);
    const ParticlePool& pool = system.pool();
    // Survivors are exactly those meant to live more than `step` steps.
    std::size_t expected = 0;
    for (std::size_t i = 0; i < 5000; ++i) expected += i % 13 + 1 > step ? 1 : 0;
    ASSERT_EQ(pool.alive(), expected) << step;
    for (std::size_t i = 0; i < pool.alive(); ++i) {
      ASSERT_LT(pool.column(Attribute::age)[i], pool.column(Attribute::lifetime)[i]);
      ASSERT_EQ(pool.column(Attribute::age)[i], static_cast<float>(step * kStep));
    }
  }
  EXPECT_EQ(system.pool().alive(), 0u);
}

TEST(LifeCycle, CompactionKeepsEverySurvivorOnceWhateverTheThreads) {
  const auto run = [](int threads) {
    ParticleSystem system = mortal_line(20000);
    tbb::task_arena arena(threads);
    arena.execute([&] {
      for (int i = 0; i < 6; ++i) system.step(Integrator::symplectic_euler, kStep);
    });
    std::set<std::uint64_t> serials(system.pool().serial(), system.pool().serial() + system.pool().alive());
    EXPECT_EQ(serials.size(), system.pool().alive());
    for (std::uint64_t s : serials) EXPECT_GT(s % 13 + 1, 6u);
    StateHash hash;
    hash_pool(system.pool(), hash);
    return hash.hex();
  };
  const std::string one = run(1);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(run(4), one);
}

TEST(LifeCycle, DeathsAreRecordedInIndexOrderWhereTheParticlesDied) {
  ParticleSystem system = mortal_line(100);
  system.keep_deaths(true);
  system.step(Integrator::symplectic_euler, kStep);
  // Lifetime one step: serials 0, 13, 26, ... die, each after one step of v = (0, 1, 0).
  ASSERT_EQ(system.deaths().size(), 8u);
  for (std::size_t k = 0; k < system.deaths().size(); ++k) {
    const ParticleDeath& d = system.deaths()[k];
    EXPECT_EQ(d.serial, 13 * k);
    EXPECT_EQ(d.x, static_cast<float>(13 * k));
    EXPECT_EQ(d.y, static_cast<float>(kStep));
    EXPECT_EQ(d.vy, 1.0f);
  }
  system.step(Integrator::symplectic_euler, kStep);
  EXPECT_EQ(system.deaths().size(), 8u);  // serials 1, 14, ..., 92: the last step's only
  EXPECT_EQ(system.deaths()[0].serial, 1u);
}

TEST(LifeCycle, TheLookFollowsTheAge) {
  ParticleModel model;
  model.look.colour.add_key(0.0f, {1.0f, 1.0f, 1.0f}).add_key(1.0f, {0.0f, 0.5f, 1.0f});
  model.look.alpha.add_key(0.0f, {1.0f}).add_key(1.0f, {0.0f});
  model.look.size.add_key(0.0f, {0.1f}).add_key(1.0f, {2.1f});
  ParticleSystem system({10, kAll}, std::move(model));
  system.pool().spawn(10);
  system.pool().column(Attribute::lifetime)[0] = static_cast<float>(4 * kStep);
  system.step(Integrator::euler, kStep);
  const ParticlePool& pool = system.pool();
  // u = 1/4 for particle 0; the others live forever, u = 0.
  EXPECT_FLOAT_EQ(pool.column(Attribute::red)[0], 0.75f);
  EXPECT_FLOAT_EQ(pool.column(Attribute::green)[0], 0.875f);
  EXPECT_FLOAT_EQ(pool.column(Attribute::blue)[0], 1.0f);
  EXPECT_FLOAT_EQ(pool.column(Attribute::alpha)[0], 0.75f);
  EXPECT_FLOAT_EQ(pool.column(Attribute::size)[0], 0.6f);
  EXPECT_EQ(pool.column(Attribute::alpha)[1], 1.0f);
  EXPECT_EQ(pool.column(Attribute::size)[1], 0.1f);
}

TEST(LifeCycle, FlickerDimsAlphaWithinItsDepthAndDiffersBetweenParticles) {
  ParticleModel model;
  model.look.alpha.add_key(0.0f, {1.0f});
  model.look.flicker = Flicker{0.5f, 10.0f};
  ParticleSystem system({200, kAll}, std::move(model));
  system.pool().spawn(200);
  std::set<float> alphas;
  for (int i = 0; i < 10; ++i) {
    system.step(Integrator::euler, kStep);
    for (std::size_t p = 0; p < 200; ++p) {
      const float a = system.pool().column(Attribute::alpha)[p];
      ASSERT_GE(a, 0.5f);
      ASSERT_LE(a, 1.0f);
      alphas.insert(a);
    }
  }
  EXPECT_GT(alphas.size(), 100u);
}

// The look is a function of the age alone: steps that defer it, then one that applies it
// (or apply_look()), leave the pool as steps that all apply it.
TEST(LifeCycle, ADeferredLookEndsAsALookGivenEveryStep) {
  const auto look = [] {
    ParticleModel model;
    model.look.colour.add_key(0.0f, {1.0f, 1.0f, 0.5f}).add_key(0.6f, {1.0f, 0.3f, 0.0f}).add_key(1.0f, {0.2f, 0.2f, 0.2f});
    model.look.alpha.add_key(0.0f, {0.0f}).add_key(0.2f, {1.0f}).add_key(1.0f, {0.0f});
    model.look.size.add_key(0.0f, {0.1f}).add_key(1.0f, {0.7f});
    model.look.flicker = Flicker{0.4f, 9.0f};
    return model;
  };
  const auto hash_of = [](const ParticleSystem& system) {
    StateHash hash;
    hash_pool(system.pool(), hash);
    return hash.hex();
  };
  ParticleSystem every_step = mortal_line(3000, look()), deferred = mortal_line(3000, look()),
                 applied_after = mortal_line(3000, look());
  for (int frame = 0; frame < 2; ++frame) {  // 8 steps: particles living 9 to 13 remain
    for (int substep = 0; substep < 4; ++substep) {
      every_step.step(Integrator::symplectic_euler, kStep);
      deferred.step(Integrator::symplectic_euler, kStep, substep == 3 ? StepLook::apply : StepLook::defer);
      applied_after.step(Integrator::symplectic_euler, kStep, StepLook::defer);
    }
    applied_after.apply_look();
    ASSERT_EQ(hash_of(deferred), hash_of(every_step)) << frame;
    ASSERT_EQ(hash_of(applied_after), hash_of(every_step)) << frame;
  }
  // Deferring does defer: one more step leaves the look a step behind.
  ASSERT_GT(deferred.pool().alive(), 0u);
  const float alpha = deferred.pool().column(Attribute::alpha)[0];
  deferred.step(Integrator::symplectic_euler, kStep, StepLook::defer);
  EXPECT_EQ(deferred.pool().column(Attribute::alpha)[0], alpha);
  every_step.step(Integrator::symplectic_euler, kStep);
  EXPECT_NE(every_step.pool().column(Attribute::alpha)[0], alpha);
}

TEST(LifeCycle, FlickerNeedsAnAlphaCurveToScale) {
  ParticleModel model;
  model.look.flicker = Flicker{0.5f, 10.0f};
  EXPECT_THROW(ParticleSystem({10, kAll}, model), std::invalid_argument);
}

TEST(LifeCycle, ALookNeedsItsColumns) {
  ParticleModel coloured;
  coloured.look.alpha.add_key(0.0f, {1.0f});
  EXPECT_THROW(ParticleSystem({10, ColumnGroup::life}, coloured), std::invalid_argument);
  EXPECT_THROW(ParticleSystem({10, ColumnGroup::colour}, coloured), std::invalid_argument);
  ParticleModel sized;
  sized.look.size.add_key(0.0f, {1.0f});
  EXPECT_THROW(ParticleSystem({10, ColumnGroup::life | ColumnGroup::colour}, sized), std::invalid_argument);
  EXPECT_NO_THROW(ParticleSystem({10, kAll}, sized));
}

TEST(LifeCycle, BuoyancyCoolsWithTheParticlesAge) {
  ParticleModel model;
  model.forces = {Buoyancy{{0, 1, 0}, 2.0f, static_cast<float>(kStep)}};
  ParticleSystem system({1, kAll}, std::move(model));
  system.pool().spawn(1);
  system.pool().column(Attribute::age)[0] = static_cast<float>(kStep);  // lift is b / (1 + 1)
  system.step(Integrator::euler, kStep);
  EXPECT_FLOAT_EQ(system.pool().column(Attribute::vy)[0], static_cast<float>(1.0 * kStep));
}

TEST(LifeCycle, ParticlesThatFrictionHoldsStayExactlyPut) {
  // Resting on a rough floor, pushed sideways less than friction allows: no creep at all.
  ParticleModel model;
  model.forces = {Gravity{{0, -9.81f, 0}}, Wind{{1, 0, 0}, 2.0f}};
  Plane floor;
  floor.restitution = 0.0f;
  floor.friction = 1.0f;  // mu g = 9.81 > c w = 2
  model.planes = {floor};
  ParticleSystem system({1, {}}, std::move(model));
  system.pool().spawn(1);
  system.pool().column(Attribute::px)[0] = 3.0f;
  for (int i = 0; i < 240; ++i) system.step(Integrator::symplectic_euler, 1.0 / 240);
  EXPECT_EQ(system.pool().column(Attribute::px)[0], 3.0f);
  EXPECT_EQ(system.pool().column(Attribute::py)[0], 0.0f);
  EXPECT_EQ(system.pool().column(Attribute::vx)[0], 0.0f);

  // A stronger push beats friction: it slides.
  ParticleModel windy;
  windy.forces = {Gravity{{0, -9.81f, 0}}, Wind{{10, 0, 0}, 2.0f}};
  windy.planes = {floor};
  ParticleSystem sliding({1, {}}, std::move(windy));
  sliding.pool().spawn(1);
  for (int i = 0; i < 240; ++i) sliding.step(Integrator::symplectic_euler, 1.0 / 240);
  EXPECT_GT(sliding.pool().column(Attribute::px)[0], 0.5f);
  EXPECT_NEAR(sliding.pool().column(Attribute::py)[0], 0.0f, 1e-3f);
}

}  // namespace
}  // namespace plume
