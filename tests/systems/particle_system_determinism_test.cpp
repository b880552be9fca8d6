// Bit-identical state at any thread count: the same W1 block stepped under task arenas of
// 1, 2, 3, 4 and 8 threads must hash the same, and match one golden hash.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <string>

#include "core/pool_hash.hpp"
#include "tests/systems/w1_fixture.hpp"

namespace plume {
namespace {

// TBB caps its workers at the core count; lift the cap so that an arena of 8 threads really
// runs 8 on any machine.
tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

std::string w1_hash(Integrator method, int threads, int steps) {
  ParticleSystem system = testing::w1_system(10'000);
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (int i = 0; i < steps; ++i) system.step(method, testing::kW1Step);
  });
  StateHash hash;
  hash_pool(system.pool(), hash);
  return hash.hex();
}

// W1 at 10,000 particles, symplectic Euler, 240 steps (one simulated second, with bounces).
constexpr const char* kGoldenW1Hash = "048ebd295dbfa37c";

TEST(Determinism, W1MatchesTheGoldenHashAtEveryThreadCount) {
  for (int threads : {1, 2, 3, 4, 8}) {
    EXPECT_EQ(w1_hash(Integrator::symplectic_euler, threads, 240), kGoldenW1Hash) << threads << " threads";
  }
}

TEST(Determinism, EveryIntegratorIsThreadCountInvariant) {
  for (Integrator method : kAllIntegrators) {
    const std::string serial = w1_hash(method, 1, 60);
    for (int threads : {2, 3, 8}) EXPECT_EQ(w1_hash(method, threads, 60), serial) << name(method);
  }
}

// A spring-coupled net takes the pool-wide path; its phases must be just as reproducible.
std::string net_hash(int threads, Integrator method, double h, int steps) {
  constexpr std::uint32_t kSide = 40;
  std::vector<DampedSpring> springs;
  for (std::uint32_t r = 0; r < kSide; ++r) {
    for (std::uint32_t c = 0; c < kSide; ++c) {
      const std::uint32_t i = r * kSide + c;
      if (c + 1 < kSide) springs.push_back({i, i + 1, 0.1f, 500.0f, 0.5f});
      if (r + 1 < kSide) springs.push_back({i, i + kSide, 0.1f, 500.0f, 0.5f});
    }
  }
  ParticleModel model;
  model.forces = {Gravity{}, Wind{{2, 0, 1}, 0.05f, 0.5f, 0.7f}};
  model.springs = SpringSet(std::move(springs), kSide * kSide);
  ParticleSystem system({kSide * kSide, {}}, std::move(model));
  system.pool().spawn(kSide * kSide);
  for (std::uint32_t i = 0; i < kSide * kSide; ++i) {
    system.pool().column(Attribute::px)[i] = 0.1f * static_cast<float>(i % kSide);
    system.pool().column(Attribute::pz)[i] = 0.1f * static_cast<float>(i / kSide);
  }
  system.pool().column(Attribute::inverse_mass)[0] = 0.0f;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (int i = 0; i < steps; ++i) system.step(method, h);
  });
  StateHash hash;
  hash_pool(system.pool(), hash);
  return hash.hex();
}

TEST(Determinism, SpringNetIsThreadCountInvariant) {
  const std::string serial = net_hash(1, Integrator::rk4, 1.0 / 600, 100);
  for (int threads : {2, 3, 4, 8}) {
    EXPECT_EQ(net_hash(threads, Integrator::rk4, 1.0 / 600, 100), serial) << threads << " threads";
  }
}

// Implicit Euler assembles and solves in parallel (per-row assembly, block-ordered sums in
// the conjugate gradient): just as reproducible, at a step 20 times larger.
TEST(Determinism, SpringNetUnderImplicitEulerIsThreadCountInvariant) {
  const std::string serial = net_hash(1, Integrator::implicit_euler, 1.0 / 30, 20);
  for (int threads : {2, 3, 4, 8}) {
    EXPECT_EQ(net_hash(threads, Integrator::implicit_euler, 1.0 / 30, 20), serial) << threads << " threads";
  }
}

// BDF2 reads its history (the state one step back) on the same parallel rows.
TEST(Determinism, SpringNetUnderBdf2IsThreadCountInvariant) {
  const std::string serial = net_hash(1, Integrator::bdf2, 1.0 / 30, 20);
  for (int threads : {2, 7}) {
    EXPECT_EQ(net_hash(threads, Integrator::bdf2, 1.0 / 30, 20), serial) << threads << " threads";
  }
}

}  // namespace
}  // namespace plume
