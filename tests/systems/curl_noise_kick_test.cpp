// Curl noise evaluated every K steps (CurlNoise::every): a kick of K steps' force on the steps
// that K divides. Against the same flakes with the noise evaluated every step, the kicks move
// them by a small share of what the turbulence itself moves them, a share that falls as K h
// does (first order: the kick comes, on average, (K - 1) h / 2 early), and they stay
// bit-identical at any thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstdint>
#include <optional>

#include "core/pool_hash.hpp"
#include "systems/particle_system.hpp"

namespace plume {
namespace {

tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

constexpr double kStep = 1.0 / 240.0;
constexpr int kSteps = 960;  // 4 s
constexpr std::size_t kFlakes = 4096;

// 4096 unit-mass flakes on a 16 x 16 x 16 lattice 0.5 m apart, 20 m up and falling at about
// 1.2 m/s under gravity and a wind of (0.5, 0, 0.2) m/s carried by drag 8 N s/m; with `every`,
// the snow's turbulence: eddies of 2 m drifting with the wind, of speed u = 0.5 m/s (A = k u / m).
ParticleSystem flakes(std::optional<std::uint32_t> every) {
  const Vec3f wind(0.5f, 0.0f, 0.2f);
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -9.81f, 0.0f}}, Wind{wind, 8.0f, 0.0f, 0.0f}};
  if (every) model.forces.push_back(CurlNoise{8.0f * 0.5f, 2.0f, wind, 11, *every});
  ParticleSystem system({kFlakes, {}}, std::move(model));
  ParticlePool& pool = system.pool();
  pool.spawn(kFlakes);
  for (std::size_t i = 0; i < kFlakes; ++i) {
    pool.column(Attribute::px)[i] = 0.5f * static_cast<float>(i % 16);
    pool.column(Attribute::py)[i] = 20.0f + 0.5f * static_cast<float>(i / 256);
    pool.column(Attribute::pz)[i] = 0.5f * static_cast<float>((i / 16) % 16);
    pool.column(Attribute::inverse_mass)[i] = 1.0f;
  }
  return system;
}

ParticleSystem fallen(std::optional<std::uint32_t> every, int threads = 2) {
  ParticleSystem system = flakes(every);
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (int i = 0; i < kSteps; ++i) system.step(Integrator::symplectic_euler, kStep);
  });
  return system;
}

// The root mean square distance between the flakes of a and b.
double rms_distance(const ParticleSystem& a, const ParticleSystem& b) {
  double sum = 0.0;
  for (Attribute c : {Attribute::px, Attribute::py, Attribute::pz}) {
    for (std::size_t i = 0; i < kFlakes; ++i) {
      const double d = static_cast<double>(a.pool().column(c)[i]) - b.pool().column(c)[i];
      sum += d * d;
    }
  }
  return std::sqrt(sum / kFlakes);
}

TEST(CurlNoiseKick, MovesFlakesByASmallShareOfTheTurbulenceThatGrowsAsKMinusOne) {
  const ParticleSystem calm = fallen(std::nullopt);
  const ParticleSystem every_step = fallen(1);
  const double turbulence = rms_distance(every_step, calm);
  ASSERT_GT(turbulence, 1.0);  // the eddies carry the flakes metres off their calm paths in 4 s
  // Measured: 0.43%, 1.27% and 2.96% of the turbulence's 2.13 m for K = 2, 4 and 8.
  double per_step_early[3];
  int k = 0;
  for (std::uint32_t every : {2u, 4u, 8u}) {
    const double share = rms_distance(fallen(every), every_step) / turbulence;
    EXPECT_LT(share, 0.005 * (every - 1)) << every;
    per_step_early[k++] = share / (every - 1);
  }
  // First order in the kick's lead (K - 1) h / 2: the share per step of lead is one constant.
  EXPECT_NEAR(per_step_early[1] / per_step_early[0], 1.0, 0.1);
  EXPECT_NEAR(per_step_early[2] / per_step_early[0], 1.0, 0.1);
}

TEST(CurlNoiseKick, IsBitIdenticalAtAnyThreadCount) {
  StateHash one;
  hash_pool(fallen(4, 1).pool(), one);
  for (int threads : {2, 7}) {
    StateHash other;
    hash_pool(fallen(4, threads).pool(), other);
    EXPECT_EQ(other.hex(), one.hex()) << threads << " threads";
  }
}

}  // namespace
}  // namespace plume
