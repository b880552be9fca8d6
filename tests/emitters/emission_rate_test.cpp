// Continuous emission carries its fractions: over any run of steps the count spawned is
// within one particle of rate x time; bursts fire once each.
#include "emitters/emission_rate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "emitters/burst.hpp"

namespace plume {
namespace {

TEST(EmissionRate, OneSecondSpawnsTheRateWithinOneParticle) {
  for (double rate : {0.5, 1.0, 7.3, 60.0, 333.3, 1000.0, 123456.7}) {
    for (double dt : {1.0 / 240.0, 1.0 / 60.0, 0.007, 0.1}) {
      EmissionRate emission(rate);
      std::uint64_t spawned = 0;
      double t = 0.0;
      const auto steps = static_cast<int>(std::llround(1.0 / dt));
      for (int i = 0; i < steps; ++i) {
        spawned += emission.due(dt);
        t += dt;
        // At every step, not only at the end: never ahead, never a whole particle behind.
        ASSERT_LE(static_cast<double>(spawned), rate * t + 1e-6) << rate << " /s, dt " << dt;
        ASSERT_GT(static_cast<double>(spawned), rate * t - 1.0 - 1e-6) << rate << " /s, dt " << dt;
      }
      EXPECT_NEAR(static_cast<double>(spawned), rate * t, 1.0) << rate << " /s, dt " << dt;
    }
  }
}

TEST(EmissionRate, ZeroRateSpawnsNothing) {
  EmissionRate emission(0.0);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(emission.due(0.01), 0u);
}

TEST(Burst, EachBurstFiresInExactlyOneOfConsecutiveSteps) {
  const Burst bursts[] = {{0.0, 10}, {0.5, 7}, {0.5, 3}, {2.0, 100}};
  const double dt = 1.0 / 240.0;
  std::uint64_t total = 0;
  int steps_firing = 0;
  double t = 0.0;
  for (int i = 0; i < 240 * 3; ++i) {
    const std::uint64_t n = burst_count(bursts, t, t + dt);
    total += n;
    steps_firing += n > 0 ? 1 : 0;
    t += dt;
  }
  EXPECT_EQ(total, 120u);
  EXPECT_EQ(steps_firing, 3);  // both bursts at 0.5 s fire together
  EXPECT_EQ(burst_count(bursts, 0.0, 0.1), 10u);
  EXPECT_EQ(burst_count(bursts, 0.1, 0.5), 0u);  // the end of the interval is open
}

}  // namespace
}  // namespace plume
