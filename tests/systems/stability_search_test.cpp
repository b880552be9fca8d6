// The stability search against a limit known in closed form: symplectic Euler on an
// undamped spring, x'' = -w^2 x, is stable exactly for h < 2 / w (the trace of its step
// matrix, 2 - h^2 w^2, must stay above -2); implicit Euler is stable at every step.
#include "systems/stability_search.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace plume {
namespace {

constexpr double kOmega = 10.0;  // k = 100 N/m on 1 kg

ParticleSystem spring_on_an_anchor() {
  ParticleModel model;
  model.springs = SpringSet({{0, 1, 1.0f, 100.0f, 0.0f}}, 2);
  ParticleSystem system({2, {}}, std::move(model));
  system.pool().spawn(2);
  system.pool().column(Attribute::inverse_mass)[0] = 0.0f;
  system.pool().column(Attribute::px)[1] = 1.01f;  // 1 cm from rest
  return system;
}

StabilityCriterion loose() {
  StabilityCriterion c;
  c.horizon = 100.0;
  c.min_steps = 1000;
  c.max_stretch = 10.0;  // the stable orbit near the limit is eccentric, not unbounded
  c.energy_slack = std::numeric_limits<double>::infinity();
  return c;
}

TEST(StabilitySearch, FindsSymplecticEulersLimitOfTwoOverOmega) {
  const auto found = largest_stable_step(spring_on_an_anchor, Integrator::symplectic_euler, 0.01, 1e-4, 10.0,
                                         0.01, loose());
  ASSERT_TRUE(found.has_value());
  EXPECT_FALSE(found->capped);
  EXPECT_LE(found->h, 2.0 / kOmega);
  EXPECT_GE(found->h, 0.97 * 2.0 / kOmega);
}

TEST(StabilitySearch, ImplicitEulerIsStableAtTheTopOfTheRange) {
  const auto found =
      largest_stable_step(spring_on_an_anchor, Integrator::implicit_euler, 0.01, 1e-4, 10.0, 0.01, loose());
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(found->capped);
  EXPECT_EQ(found->h, 10.0);
}

TEST(StabilitySearch, SaysSoWhenEvenTheSmallestStepIsUnstable) {
  // Explicit Euler on an undamped spring multiplies the energy by 1 + h^2 w^2 each step: with
  // no slack at all, no step passes.
  StabilityCriterion strict = loose();
  strict.energy_slack = 0.0;
  EXPECT_FALSE(largest_stable_step(spring_on_an_anchor, Integrator::euler, 0.01, 1e-3, 10.0, 0.01, strict));
}

}  // namespace
}  // namespace plume
