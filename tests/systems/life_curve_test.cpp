// Life curves are piecewise linear through their keys, flat beyond the ends, and the
// branch-free kernel agrees with the one-point evaluation.
#include "systems/life_curve.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace plume {
namespace {

TEST(LifeCurve, InterpolatesBetweenKeysAndHoldsBeyondThem) {
  LifeCurve c;
  c.add_key(0.2f, {1.0f}).add_key(0.6f, {3.0f}).add_key(1.0f, {2.0f});
  EXPECT_EQ(c(0.0f)[0], 1.0f);
  EXPECT_EQ(c(0.2f)[0], 1.0f);
  EXPECT_FLOAT_EQ(c(0.4f)[0], 2.0f);
  EXPECT_FLOAT_EQ(c(0.6f)[0], 3.0f);
  EXPECT_FLOAT_EQ(c(0.8f)[0], 2.5f);
  EXPECT_FLOAT_EQ(c(1.0f)[0], 2.0f);
  LifeCurve single;
  single.add_key(0.5f, {7.0f});
  EXPECT_EQ(single(0.0f)[0], 7.0f);
  EXPECT_EQ(single(1.0f)[0], 7.0f);
}

TEST(LifeCurve, KernelMatchesPointEvaluation) {
  ColourRamp ramp;
  ramp.add_key(0.0f, {1.0f, 0.9f, 0.5f}).add_key(0.3f, {1.0f, 0.5f, 0.1f}).add_key(1.0f, {0.1f, 0.0f, 0.0f});
  std::vector<float> u(257), r(257), g(257), b(257);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = static_cast<float>(i) / 256.0f;
  float* const out[3] = {r.data(), g.data(), b.data()};
  ramp.evaluate(u.size(), u.data(), out);
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto expected = ramp(u[i]);
    EXPECT_NEAR(r[i], expected[0], 1e-6f);
    EXPECT_NEAR(g[i], expected[1], 1e-6f);
    EXPECT_NEAR(b[i], expected[2], 1e-6f);
  }
}

TEST(LifeCurve, RejectsBadKeys) {
  LifeCurve c;
  EXPECT_THROW(c.add_key(1.5f, {0.0f}), std::invalid_argument);
  c.add_key(0.5f, {0.0f});
  EXPECT_THROW(c.add_key(0.5f, {1.0f}), std::invalid_argument);
  EXPECT_THROW(c.add_key(0.4f, {1.0f}), std::invalid_argument);
  LifeCurve full;
  for (int k = 0; k < 8; ++k) full.add_key(static_cast<float>(k) / 8.0f, {0.0f});
  EXPECT_THROW(full.add_key(1.0f, {0.0f}), std::invalid_argument);
}

}  // namespace
}  // namespace plume
