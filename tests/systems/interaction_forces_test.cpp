// Forces between particles through the particle system: separation keeps a settled pile
// spaced, flocking aligns random headings, and both are bit-identical at any thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/pool_hash.hpp"
#include "core/random.hpp"
#include "systems/interaction_step.hpp"
#include "systems/particle_system.hpp"

namespace plume {
namespace {

tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

constexpr double kStep = 1.0 / 240.0;
constexpr float kRadius = 0.2f;

Plane wall(Vec3f point, Vec3f normal) {
  Plane p;
  p.point = point;
  p.normal = normal;
  p.restitution = 0.0f;
  return p;
}

// 120 unit masses dropped at random into a 1 m x 1 m box, with separation radius 0.2 m. The
// bottom of a settled pile (about 5 layers of 25) carries ~5 m g = 49 N over a few contacts;
// a stiffness of 600 N holds that at a few percent of r, and its contacts ring at
// sqrt(600 N / 0.2 m * 6) ~ 130 rad/s, well inside symplectic Euler's 2 / h = 480 rad/s.
// Drag settles the pile within the 5.5 s simulated (the drop itself takes about two).
ParticleSystem dropped_into_a_box(std::size_t n) {
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -9.81f, 0.0f}}, Drag{3.0f}};
  model.interactions = {Separation{kRadius, 600.0f}};
  model.planes = {wall({0, 0, 0}, {0, 1, 0}), wall({0, 0, 0}, {1, 0, 0}), wall({1, 0, 0}, {-1, 0, 0}),
                  wall({0, 0, 0}, {0, 0, 1}), wall({0, 0, 1}, {0, 0, -1})};
  ParticleSystem system({n, {}}, std::move(model));
  ParticlePool& pool = system.pool();
  pool.spawn(n);
  for (std::size_t i = 0; i < n; ++i) {
    pool.column(Attribute::px)[i] = random_range(1, i, 0, 0.05f, 0.95f);
    pool.column(Attribute::py)[i] = random_range(1, i, 1, 0.2f, 3.0f);
    pool.column(Attribute::pz)[i] = random_range(1, i, 2, 0.05f, 0.95f);
  }
  return system;
}

float closest_pair(const ParticlePool& pool) {
  const float* x = pool.column(Attribute::px);
  const float* y = pool.column(Attribute::py);
  const float* z = pool.column(Attribute::pz);
  float closest = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    for (std::size_t j = i + 1; j < pool.alive(); ++j) {
      closest = std::min(closest, std::hypot(x[i] - x[j], y[i] - y[j], z[i] - z[j]));
    }
  }
  return closest;
}

float mean_speed(const ParticlePool& pool) {
  double sum = 0.0;
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    sum += std::hypot(pool.column(Attribute::vx)[i], pool.column(Attribute::vy)[i], pool.column(Attribute::vz)[i]);
  }
  return static_cast<float>(sum / static_cast<double>(pool.alive()));
}

float fastest(const ParticlePool& pool) {
  float v = 0.0f;
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    v = std::max(v, std::hypot(pool.column(Attribute::vx)[i], pool.column(Attribute::vy)[i],
                               pool.column(Attribute::vz)[i]));
  }
  return v;
}

TEST(Separation, KeepsParticlesDroppedIntoABoxAtLeastFourFifthsOfTheRadiusApart) {
  ParticleSystem system = dropped_into_a_box(120);
  EXPECT_LT(closest_pair(system.pool()), 0.8f * kRadius);  // the drop starts overlapping
  for (int step = 0; step < 1320; ++step) system.step(Integrator::symplectic_euler, kStep);
  EXPECT_LT(mean_speed(system.pool()), 0.02f);  // settled
  EXPECT_GE(closest_pair(system.pool()), 0.8f * kRadius);
}

TEST(Separation, WithoutItThePileCollapsesOntoTheFloor) {
  ParticleSystem system = dropped_into_a_box(120);
  ParticleModel model = system.model();
  model.interactions.clear();
  ParticleSystem bare({120, {}}, std::move(model));
  bare.pool().spawn(120);
  for (Attribute a : {Attribute::px, Attribute::py, Attribute::pz}) {
    std::copy_n(system.pool().column(a), 120, bare.pool().column(a));
  }
  for (int step = 0; step < 720; ++step) bare.step(Integrator::symplectic_euler, kStep);
  EXPECT_LT(closest_pair(bare.pool()), 0.8f * kRadius);
}

// 400 boids in a 4 m cube with random unit headings: the flock's polarisation |mean of v/|v||
// starts near 1/sqrt(400) = 0.05 (0.025 here) and alignment raises it more than tenfold in
// 2 s (to 0.32, the flock splitting into a few aligned groups); without alignment it stays
// at the noise (0.026).
ParticleSystem random_flock(float alignment) {
  constexpr std::size_t kBoids = 400;
  ParticleModel model;
  model.interactions = {Flocking{1.0f, 0.02f, alignment, 0.5f, 2.0f}};
  ParticleSystem system({kBoids, {}}, std::move(model));
  ParticlePool& pool = system.pool();
  pool.spawn(kBoids);
  for (std::size_t i = 0; i < kBoids; ++i) {
    pool.column(Attribute::px)[i] = random_range(2, i, 0, 0.0f, 4.0f);
    pool.column(Attribute::py)[i] = random_range(2, i, 1, 0.0f, 4.0f);
    pool.column(Attribute::pz)[i] = random_range(2, i, 2, 0.0f, 4.0f);
    // A uniform direction: z uniform in [-1, 1], azimuth uniform.
    const float cz = random_range(2, i, 3, -1.0f, 1.0f), phi = random_range(2, i, 4, 0.0f, 6.2831853f);
    const float s = std::sqrt(1.0f - cz * cz);
    pool.column(Attribute::vx)[i] = s * std::cos(phi);
    pool.column(Attribute::vy)[i] = s * std::sin(phi);
    pool.column(Attribute::vz)[i] = cz;
  }
  return system;
}

float polarisation(const ParticlePool& pool) {
  double sx = 0, sy = 0, sz = 0;
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    const float vx = pool.column(Attribute::vx)[i], vy = pool.column(Attribute::vy)[i],
                vz = pool.column(Attribute::vz)[i];
    const float speed = std::hypot(vx, vy, vz);
    if (speed > 0.0f) {
      sx += vx / speed;
      sy += vy / speed;
      sz += vz / speed;
    }
  }
  return static_cast<float>(std::sqrt(sx * sx + sy * sy + sz * sz) / static_cast<double>(pool.alive()));
}

TEST(Flocking, AlignmentTurnsRandomHeadingsIntoAFlock) {
  ParticleSystem flock = random_flock(2.0f);
  ParticleSystem unaligned = random_flock(0.0f);
  const float start = polarisation(flock.pool());
  EXPECT_LT(start, 0.15f);
  for (int step = 0; step < 480; ++step) {
    flock.step(Integrator::symplectic_euler, kStep);
    unaligned.step(Integrator::symplectic_euler, kStep);
  }
  EXPECT_GT(polarisation(flock.pool()), 0.25f);
  EXPECT_LT(polarisation(unaligned.pool()), 0.15f);
  EXPECT_LE(fastest(flock.pool()), 2.0f * (1.0f + 1e-6f));  // max_speed holds
}

std::string hash_after(ParticleSystem system, int threads, int steps) {
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (int i = 0; i < steps; ++i) system.step(Integrator::symplectic_euler, kStep);
  });
  StateHash hash;
  hash_pool(system.pool(), hash);
  return hash.hex();
}

TEST(Interactions, AreBitIdenticalAtOneTwoAndSevenThreads) {
  const std::string pile = hash_after(dropped_into_a_box(3000), 1, 20);
  EXPECT_EQ(hash_after(dropped_into_a_box(3000), 2, 20), pile);
  EXPECT_EQ(hash_after(dropped_into_a_box(3000), 7, 20), pile);
  const std::string flock = hash_after(random_flock(2.0f), 1, 20);
  EXPECT_EQ(hash_after(random_flock(2.0f), 2, 20), flock);
  EXPECT_EQ(hash_after(random_flock(2.0f), 7, 20), flock);
}

// 400 boids with separation, two of them on the same spot, kicked and drifted 40 steps: once
// with the pool permuted into the grid's order every kReorderEvery kicks, once never. Each
// particle (the hash takes them by serial) ends bit for bit the same.
std::string hash_after_kicks(bool reorder, bool* permuted) {
  constexpr std::size_t kBoids = 400;
  constexpr float h = static_cast<float>(kStep);
  const InteractionForce forces[] = {Flocking{1.0f, 0.02f, 2.0f, 0.5f, 2.0f}, Separation{0.3f, 5.0f}};
  ParticlePool pool({kBoids, {}});
  pool.spawn(kBoids);
  float* x[3] = {pool.column(Attribute::px), pool.column(Attribute::py), pool.column(Attribute::pz)};
  float* v[3] = {pool.column(Attribute::vx), pool.column(Attribute::vy), pool.column(Attribute::vz)};
  for (std::size_t i = 0; i < kBoids; ++i) {
    for (std::size_t a = 0; a < 3; ++a) {
      x[a][i] = random_range(3, i, a, 0.0f, 4.0f);
      v[a][i] = random_range(3, i, 3 + a, -1.0f, 1.0f);
    }
  }
  for (std::size_t a = 0; a < 3; ++a) x[a][1] = x[a][0];
  InteractionStep step(pool.capacity(), reorder);
  for (int k = 0; k < 40; ++k) {
    step.kick(forces, pool, h);
    for (std::size_t a = 0; a < 3; ++a) {
      float* p = pool.column(static_cast<Attribute>(static_cast<int>(Attribute::px) + a));
      const float* u = pool.column(static_cast<Attribute>(static_cast<int>(Attribute::vx) + a));
      for (std::size_t i = 0; i < kBoids; ++i) p[i] += h * u[i];
    }
  }
  *permuted = false;
  for (std::size_t i = 0; i < kBoids; ++i) *permuted = *permuted || pool.serial()[i] != i;
  StateHash hash;
  hash_pool(pool, hash);
  return hash.hex();
}

TEST(Interactions, ReorderingThePoolByCellChangesNoParticlesState) {
  bool permuted = false, kept = false;
  const std::string reordered = hash_after_kicks(true, &permuted);
  EXPECT_EQ(hash_after_kicks(false, &kept), reordered);
  EXPECT_TRUE(permuted);
  EXPECT_FALSE(kept);
}

}  // namespace
}  // namespace plume
