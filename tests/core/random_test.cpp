#include "core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace plume {
namespace {

TEST(CounterRandom, IsAPureFunctionOfItsKey) {
  EXPECT_EQ(random_bits(1, 2, 3), random_bits(1, 2, 3));
  EXPECT_NE(random_bits(1, 2, 3), random_bits(1, 2, 4));
  EXPECT_NE(random_bits(1, 2, 3), random_bits(1, 3, 3));
  EXPECT_NE(random_bits(1, 2, 3), random_bits(2, 2, 3));
  EXPECT_NE(random_bits(0, 1, 0), random_bits(0, 0, 1)) << "serial and attribute do not commute";
}

TEST(CounterRandom, UnitValuesAreUniformInTheHalfOpenInterval) {
  constexpr int kSamples = 200'000;
  constexpr int kBins = 20;
  int counts[kBins] = {};
  double sum = 0;
  for (int i = 0; i < kSamples; ++i) {
    const float u = random_unit(42, static_cast<std::uint64_t>(i), 7);
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    ++counts[static_cast<int>(u * kBins)];
    sum += u;
  }
  EXPECT_NEAR(sum / kSamples, 0.5, 0.005);
  // Chi-square with 19 degrees of freedom: 43.8 is its 0.1% tail.
  double chi2 = 0;
  const double expected = static_cast<double>(kSamples) / kBins;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 43.8);
}

TEST(CounterRandom, NeighbouringSerialsAreUncorrelated) {
  constexpr int kSamples = 100'000;
  double sxy = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double a = random_unit(9, static_cast<std::uint64_t>(i), 0);
    const double b = random_unit(9, static_cast<std::uint64_t>(i + 1), 0);
    sx += a, sy += b, sxy += a * b, sxx += a * a, syy += b * b;
  }
  const double n = kSamples;
  const double r = (n * sxy - sx * sy) / std::sqrt((n * sxx - sx * sx) * (n * syy - sy * sy));
  EXPECT_LT(std::abs(r), 0.02);
}

TEST(CounterRandom, RangeMapsOntoTheGivenInterval) {
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const float v = random_range(3, i, 1, -2.0f, 5.0f);
    EXPECT_GE(v, -2.0f);
    EXPECT_LT(v, 5.0f);
  }
}

}  // namespace
}  // namespace plume
