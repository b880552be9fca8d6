// The numerical guard finds the lowest-index particle gone bad (not finite, or beyond the
// limits), removes such particles, and names the likely cause with the explicit step limit.
#include "systems/numerical_guard.hpp"

#include "systems/particle_system.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace plume {
namespace {

ParticlePool pool_at_rest(std::size_t n) {
  ParticlePool pool(PoolDescription{n, {}});
  pool.spawn(n);
  for (std::size_t i = 0; i < n; ++i) pool.column(Attribute::px)[i] = static_cast<float>(i);
  return pool;
}

TEST(NumericalGuard, AHealthyPoolHasNoFault) {
  const ParticlePool pool = pool_at_rest(20000);
  EXPECT_FALSE(first_fault(pool, GuardLimits{}).has_value());
}

TEST(NumericalGuard, TheLowestBadParticleIsReportedWhateverTheBlocks) {
  ParticlePool pool = pool_at_rest(50000);
  pool.column(Attribute::vy)[41000] = std::numeric_limits<float>::quiet_NaN();
  pool.column(Attribute::pz)[17000] = 2.0e6f;   // ran away
  pool.column(Attribute::vx)[30000] = -3.0e5f;  // too fast
  const auto fault = first_fault(pool, GuardLimits{});
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->index, 17000u);
  EXPECT_EQ(fault->serial, 17000u);
  EXPECT_EQ(fault->position.z(), 2.0e6f);
  EXPECT_TRUE(fault->finite());
  EXPECT_EQ(remove_faults(pool, GuardLimits{}), 3u);
  EXPECT_EQ(pool.alive(), 49997u);
  EXPECT_FALSE(first_fault(pool, GuardLimits{}).has_value());
}

TEST(NumericalGuard, AScanFromAnIndexReportsOnlyWhatLiesPastIt) {
  ParticlePool pool = pool_at_rest(30000);
  pool.column(Attribute::vx)[1000] = std::numeric_limits<float>::quiet_NaN();
  pool.column(Attribute::vx)[25000] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(first_fault(pool, GuardLimits{}, 1001)->index, 25000u);
  EXPECT_FALSE(first_fault(pool, GuardLimits{}, 25001).has_value());
  EXPECT_FALSE(first_fault(pool, GuardLimits{}, 30000).has_value());
}

// A guarded step checks what it stepped: all it left alive when every particle is within
// the limits, none when one is not, so the scan after it reads the rest.
TEST(NumericalGuard, AGuardedStepSaysHowManyParticlesItFoundWithinTheLimits) {
  constexpr std::size_t kParticles = 5000;  // several chunks and tiles
  ParticleModel model;
  model.forces.push_back(Gravity{});
  ParticleSystem system(PoolDescription{kParticles, {}}, model);
  system.pool().spawn(kParticles);
  for (std::size_t i = 0; i < kParticles; ++i) system.pool().column(Attribute::px)[i] = static_cast<float>(i);
  system.step(Integrator::euler, 0.01);
  EXPECT_EQ(system.guarded(), 0u);  // no limits: nothing checked
  system.set_guard(GuardLimits{});
  system.step(Integrator::euler, 0.01);
  EXPECT_EQ(system.guarded(), kParticles);
  EXPECT_FALSE(first_fault(system.pool(), GuardLimits{}, system.guarded()).has_value());
  system.pool().column(Attribute::vz)[3210] = 2.0e5f;  // runs away during the next step
  system.step(Integrator::euler, 0.01);
  EXPECT_EQ(system.guarded(), 0u);
  EXPECT_EQ(first_fault(system.pool(), GuardLimits{}, system.guarded())->index, 3210u);
}

TEST(NumericalGuard, InfinityAndNaNAreFaultsAtAnyLimit) {
  ParticlePool pool = pool_at_rest(3);
  pool.column(Attribute::py)[2] = std::numeric_limits<float>::infinity();
  const auto fault = first_fault(pool, GuardLimits{std::numeric_limits<float>::max(), std::numeric_limits<float>::max()});
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->index, 2u);
  EXPECT_FALSE(fault->finite());
}

TEST(NumericalGuard, TheCauseGivesTheStiffestSpringsExplicitLimit) {
  ParticlePool pool = pool_at_rest(2);
  pool.column(Attribute::inverse_mass)[0] = 100.0f;  // 10 g
  pool.column(Attribute::inverse_mass)[1] = 100.0f;
  ParticleModel model;
  model.springs = SpringSet({DampedSpring{0, 1, 1.0f, 5000.0f, 0.0f}}, 2);
  // w = sqrt(k (1/m_a + 1/m_b)) = sqrt(5000 * 200) = 1000 1/s: explicit steps need h < 2 ms.
  const std::string cause = fault_cause(model, pool, Integrator::symplectic_euler, 1.0 / 60.0);
  EXPECT_NE(cause.find("beyond the explicit limit h < 2/lambda = 0.002 s"), std::string::npos) << cause;
  EXPECT_NE(cause.find("spring 0"), std::string::npos) << cause;
  EXPECT_NE(cause.find("implicit_euler"), std::string::npos) << cause;
  // Explicit Euler gains energy on any oscillation, whatever the step.
  const std::string euler = fault_cause(model, pool, Integrator::euler, 1e-5);
  EXPECT_NE(euler.find("adds energy"), std::string::npos) << euler;
  // Within the limit the step is not to blame.
  EXPECT_NE(fault_cause(model, pool, Integrator::rk4, 1e-3).find("within the explicit limit"), std::string::npos);
}

TEST(NumericalGuard, TheCauseGivesStrongDragsDecayLimit) {
  ParticlePool pool = pool_at_rest(1);
  pool.column(Attribute::inverse_mass)[0] = 10.0f;
  ParticleModel model;
  model.forces.push_back(Drag{50.0f});  // k/m = 500 1/s: h < 4 ms
  const std::string cause = fault_cause(model, pool, Integrator::euler, 0.01);
  EXPECT_NE(cause.find("h < 2/lambda = 0.004 s of drag"), std::string::npos) << cause;
}

}  // namespace
}  // namespace plume
