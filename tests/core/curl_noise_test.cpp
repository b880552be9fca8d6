// Curl noise is divergence-free, smooth, deterministic and bounded; its lattice helpers
// floor correctly on both sides of zero.
#include "core/forces/curl_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/forces/force_field.hpp"

namespace plume {
namespace {

constexpr std::uint32_t kSeed = 11;

Vec3f field(const Vec3f& p) {
  const CurlNoiseSample c = curl_of_noise(p.x(), p.y(), p.z(), kSeed);
  return {c.x, c.y, c.z};
}

// Central differences of the field, in double from float samples: d_i F_j at p.
double partial(const Vec3f& p, int i, int j, float h) {
  Vec3f plus = p, minus = p;
  plus[i] += h;
  minus[i] -= h;
  return (static_cast<double>(field(plus)[j]) - static_cast<double>(field(minus)[j])) /
         (static_cast<double>(plus[i]) - static_cast<double>(minus[i]));
}

TEST(CurlNoise, IsDivergenceFree) {
  // div F = sum_i d_i F_i must vanish where the individual partials are of order one.
  constexpr float kStep = 1.0f / 64.0f;  // exact in float, far from the lattice spacing 1
  double largest_partial = 0.0, largest_divergence = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Vec3f p(0.37f * static_cast<float>(k) - 31.0f, 0.61f * static_cast<float>(k % 17) - 4.3f,
                  -0.23f * static_cast<float>(k % 29) + 2.9f);
    double divergence = 0.0;
    for (int i = 0; i < 3; ++i) {
      divergence += partial(p, i, i, kStep);
      for (int j = 0; j < 3; ++j) largest_partial = std::max(largest_partial, std::fabs(partial(p, i, j, kStep)));
    }
    largest_divergence = std::max(largest_divergence, std::fabs(divergence));
  }
  EXPECT_GT(largest_partial, 1.0);  // the field really varies
  // What is left is the O(h^2) error of the differences and float rounding.
  EXPECT_LT(largest_divergence, 1e-2 * largest_partial);
}

// The three components come from bit fields of one hash per lattice corner: were the fields
// not independent, the components would correlate or differ in spread.
TEST(CurlNoise, ComponentsAreUncorrelatedAndAlikeInSpread) {
  constexpr int kSamples = 20000;
  double sum[3] = {}, square[3] = {}, cross[3] = {};  // cross: xy, yz, zx
  for (int k = 0; k < kSamples; ++k) {
    // Points spread over ~10^4 lattice cells, never two in one cell's same spot.
    const Vec3f p(0.731f * static_cast<float>(k % 97), 0.577f * static_cast<float>((k / 97) % 89),
                  0.419f * static_cast<float>(k / (97 * 89)) + 0.013f * static_cast<float>(k % 7));
    const Vec3f f = field(p);
    for (int i = 0; i < 3; ++i) {
      sum[i] += f[i];
      square[i] += static_cast<double>(f[i]) * f[i];
      cross[i] += static_cast<double>(f[i]) * f[(i + 1) % 3];
    }
  }
  const double n = kSamples;
  double spread[3];
  for (int i = 0; i < 3; ++i) spread[i] = std::sqrt(square[i] / n - (sum[i] / n) * (sum[i] / n));
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const double correlation = (cross[i] / n - (sum[i] / n) * (sum[j] / n)) / (spread[i] * spread[j]);
    EXPECT_LT(std::fabs(correlation), 0.05) << i;
    EXPECT_NEAR(spread[i] / spread[j], 1.0, 0.1) << i;
  }
}

TEST(CurlNoise, IsContinuousAcrossLatticeFaces) {
  for (float face : {-3.0f, 0.0f, 1.0f, 7.0f}) {
    const Vec3f below(std::nextafter(face, -100.0f), 0.3f, -1.7f), above(face, 0.3f, -1.7f);
    EXPECT_NEAR((field(below) - field(above)).norm(), 0.0f, 1e-4f) << face;
  }
}

TEST(CurlNoise, ForceIsMassTimesAmplitudeTimesTheCurlAndDriftsWithTime) {
  CurlNoise noise;
  noise.amplitude = 2.0f;
  noise.scale = 3.0f;
  noise.drift = {1.0f, 0.0f, 0.0f};
  noise.seed = kSeed;
  float x[3] = {1.2f, 0.4f, -2.0f}, v[3] = {5, 5, 5}, m = 3.0f, f[3] = {0, 0, 0};
  accumulate(ForceField{noise}, ParticleBlock{1, &x[0], &x[1], &x[2], &v[0], &v[1], &v[2], &m, &f[0], &f[1], &f[2]},
             0.5, 0);
  const Vec3f a = noise.acceleration({x[0], x[1], x[2]}, 0.5);
  EXPECT_EQ(Vec3f(f[0], f[1], f[2]), Vec3f(m * a.x(), m * a.y(), m * a.z()));
  // The pattern moves with the drift: at t the field at x + d t is the field at x at 0.
  const Vec3f later = noise.acceleration({1.2f + 3.0f, 0.4f, -2.0f}, 3.0);
  EXPECT_NEAR((later - noise.acceleration({1.2f, 0.4f, -2.0f}, 0.0)).norm(), 0.0f, 1e-4f);
  // Another seed is another field.
  CurlNoise other = noise;
  other.seed = kSeed + 7;
  EXPECT_GT((other.acceleration({1.2f, 0.4f, -2.0f}, 0.0) - noise.acceleration({1.2f, 0.4f, -2.0f}, 0.0)).norm(), 1e-3f);
}

TEST(CurlNoise, EvaluatedEveryKStepsKicksWithKStepsForceOnStepsThatKDivides) {
  CurlNoise noise;
  noise.amplitude = 2.0f;
  noise.seed = kSeed;
  noise.every = 4;
  const Vec3f a = noise.acceleration({1.2f, 0.4f, -2.0f}, 0.5);
  for (std::uint64_t step : {0u, 1u, 2u, 3u, 4u, 7u, 8u, 4001u}) {
    float x[3] = {1.2f, 0.4f, -2.0f}, v[3] = {0, 0, 0}, m = 3.0f, f[3] = {0, 0, 0};
    accumulate(ForceField{noise}, ParticleBlock{1, &x[0], &x[1], &x[2], &v[0], &v[1], &v[2], &m, &f[0], &f[1], &f[2]},
               0.5, step);
    // Four steps' force, m (4 A) curl psi, at the steps that 4 divides; nothing between.
    const float kick = step % 4 == 0 ? 1.0f : 0.0f;
    EXPECT_NEAR(f[0], kick * 4.0f * m * a.x(), 1e-5f) << step;
    EXPECT_NEAR(f[1], kick * 4.0f * m * a.y(), 1e-5f) << step;
    EXPECT_NEAR(f[2], kick * 4.0f * m * a.z(), 1e-5f) << step;
  }
}

TEST(CurlNoise, StaysFiniteFarAway) {
  CurlNoise noise;
  for (float far : {1e12f, -1e12f, 3e38f}) {
    const Vec3f a = noise.acceleration({far, -far, far}, 0.0);
    EXPECT_TRUE(a.allFinite()) << far;
  }
}

TEST(LatticeNoise, CellsFloorOnBothSidesOfZero) {
  EXPECT_EQ(lattice_cell(2.25f).index, 2);
  EXPECT_EQ(lattice_cell(2.25f).offset, 0.25f);
  EXPECT_EQ(lattice_cell(-0.25f).index, -1);
  EXPECT_EQ(lattice_cell(-0.25f).offset, 0.75f);
  EXPECT_EQ(lattice_cell(-3.0f).index, -3);
  EXPECT_EQ(lattice_cell(-3.0f).offset, 0.0f);
}

TEST(LatticeNoise, FadeIsSmoothStepOfOrderFive) {
  EXPECT_EQ(quintic_fade(0.0f), 0.0f);
  EXPECT_EQ(quintic_fade(1.0f), 1.0f);
  EXPECT_EQ(quintic_fade(0.5f), 0.5f);
  EXPECT_EQ(quintic_fade_slope(0.0f), 0.0f);
  EXPECT_EQ(quintic_fade_slope(1.0f), 0.0f);
  EXPECT_FLOAT_EQ(quintic_fade_slope(0.5f), 1.875f);
  const float h = 1e-3f;
  EXPECT_NEAR((quintic_fade(0.3f + h) - quintic_fade(0.3f - h)) / (2 * h), quintic_fade_slope(0.3f), 1e-3f);
}

TEST(LatticeNoise, OneDimensionalNoiseIsBoundedAndHitsItsLatticeValues) {
  for (int i = -50; i < 50; ++i) {
    const float s = 0.173f * static_cast<float>(i);
    const float n = value_noise_1d(s, 3);
    EXPECT_GE(n, -1.0f);
    EXPECT_LT(n, 1.0f);
  }
  const std::uint32_t h = static_cast<std::uint32_t>(4) * kLatticeX + 3;
  EXPECT_EQ(value_noise_1d(4.0f, 3), hash_to_signed_unit(hash32(h)));
}

}  // namespace
}  // namespace plume
