// The SPH fluid against hydrostatics and against Martin and Moyce's (1952) dam-break
// experiment, and its bad input.
#include "systems/fluid/sph_fluid.hpp"
#include "systems/particle_system.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/pool_hash.hpp"

namespace plume {
namespace {

tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

Plane wall(Vec3f point, Vec3f normal) {
  Plane p;
  p.point = point;
  p.normal = normal;
  p.restitution = 0.0f;
  return p;
}

// A particle system whose model is the fluid, filled with its block.
ParticleSystem fluid_system(const FluidParameters& p, std::vector<Plane> planes) {
  ParticleModel model;
  model.planes = std::move(planes);
  model.fluid = p;
  ParticleSystem system({fluid_particle_count(p), {}}, std::move(model));
  system.fluid()->fill(system.pool());
  return system;
}

void step(ParticleSystem& system, double h) { system.step(Integrator::symplectic_euler, h); }

std::vector<Plane> tank(float length, float depth) {
  return {wall({0, 0, 0}, {0, 1, 0}), wall({0, 0, 0}, {1, 0, 0}), wall({length, 0, 0}, {-1, 0, 0}),
          wall({0, 0, 0}, {0, 0, 1}), wall({0, 0, depth}, {0, 0, -1})};
}

// A 0.32 m cube of water at rest in a tank that fits it, 8 x 8 x 8 particles. After 0.6 s
// (a dozen sound crossings, damped) it is hydrostatic: below the kernel's reach (2h) from the
// free surface, density within 3% of rest, and pressure rising with depth as dp/dz = rho_0 g
// (a least-squares slope over the particles deeper than 3h, within 10%).
// WCSPH's pressure is c^2 times its density error, so a particle arrangement off the lattice
// by 0.1% of density shows as 20% of the hydrostatic pressure at the usual c = 10 v_max;
// this tank runs at c = 5 v_max (12 m/s), where the fluid still compresses by only
// g H / c^2 = 2%, to keep that noise below the pressure it measures.
TEST(SphFluid, WaterAtRestInATankSettlesToHydrostaticPressure) {
  FluidParameters p;
  p.block_min = {0, 0, 0};
  p.block_max = {0.32f, 0.32f, 0.32f};
  p.spacing = 0.04f;
  p.artificial_viscosity = 0.2f;
  p.sound_speed = 12.0f;
  ParticleSystem water = fluid_system(p, tank(0.32f, 0.32f));
  ASSERT_EQ(water.pool().alive(), 512u);
  for (int frame = 0; frame < 36; ++frame) step(water, 1.0 / 60.0);
  step(water, 0.0);  // a zero step refreshes density and pressure at the settled state
  const SphFluid& fluid = *water.fluid();
  const ParticlePool& pool = water.pool();
  const std::size_t n = pool.alive();

  const float* y = pool.column(Attribute::py);
  const float surface = *std::max_element(y, y + n) + 0.5f * p.spacing;
  const float g = 9.81f, rho0 = p.rest_density, h = p.spacing;
  // Sums for the least-squares line p = p0 + slope depth.
  double m = 0, sd = 0, sp = 0, sdd = 0, sdp = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float depth = surface - y[i];
    if (depth < 2.0f * h) continue;
    EXPECT_NEAR(fluid.density()[i], rho0, 0.03f * rho0) << "particle " << i << " at depth " << depth;
    if (depth < 3.0f * h) continue;
    const double pi = fluid.pressure()[i];
    m += 1;
    sd += depth;
    sp += pi;
    sdd += static_cast<double>(depth) * depth;
    sdp += depth * pi;
  }
  EXPECT_GE(m, 250);
  const double slope = (m * sdp - sd * sp) / (m * sdd - sd * sd);
  EXPECT_NEAR(slope, rho0 * g, 0.1 * rho0 * g);
  std::printf("[ measured ] tank at rest: dp/dz %.0f Pa/m (rho_0 g %.0f), offset %.0f Pa\n", slope,
              static_cast<double>(rho0 * g), (sp - slope * sd) / m);
  EXPECT_NEAR(surface, 0.32f, 0.5f * h);  // the volume held
  // Quiet: the mean speed under 5% of the free-fall speed sqrt(2 g H) = 2.5 m/s (what is left
  // is the particles' slow rearrangement off the initial lattice, ~0.07 m/s).
  double speed = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    speed += std::hypot(pool.column(Attribute::vx)[i], pool.column(Attribute::vy)[i], pool.column(Attribute::vz)[i]);
  }
  EXPECT_LT(speed / static_cast<double>(n), 0.05 * std::sqrt(2.0 * 9.81 * 0.32));
}

// Martin and Moyce (1952), "An experimental study of the collapse of liquid columns on a rigid
// horizontal plane", Phil. Trans. R. Soc. A 244, Figure 3: a column a wide and 2a high
// (n^2 = 2, a = 2.25 in) collapses; the surge front's distance z from the back wall, as z/a,
// against T = t sqrt(2 g / a).
struct FrontPoint {
  double time, front;
};
constexpr std::array<FrontPoint, 4> kMartinMoyce = {{{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}}};

// The same collapse, a = 0.1 m at 8 particles across, 2 deep between free-slip walls (a slice
// of the 2D experiment), at a sound speed of 10 m/s (5 times the fastest flow, 2 m/s): the
// front, the farthest particle's edge, within 15% of theirs. It leads theirs by 8-13%, as
// SPH fronts do (the experiment's gate took time to clear, and the coarse front has no
// contact-line drag).
TEST(SphFluid, DamBreakFrontFollowsMartinAndMoyce) {
  const float a = 0.1f, s = a / 8.0f;
  FluidParameters p;
  p.block_min = {0, 0, 0};
  p.block_max = {a, 2.0f * a, 2.0f * s};
  p.spacing = s;
  p.sound_speed = 10.0f;
  ParticleSystem water = fluid_system(p, tank(6.0f * a, 2.0f * s));
  ASSERT_EQ(water.pool().alive(), 8u * 16u * 2u);
  const double time_scale = std::sqrt(a / (2.0 * 9.81));  // t = T sqrt(a / 2g)
  double t = 0.0;
  for (const FrontPoint& expected : kMartinMoyce) {
    step(water, expected.time * time_scale - t);
    t = expected.time * time_scale;
    const float* x = water.pool().column(Attribute::px);
    const float front = (*std::max_element(x, x + water.pool().alive()) + 0.5f * s) / a;
    EXPECT_NEAR(front, expected.front, 0.15 * expected.front) << "T = " << expected.time;
    std::printf("[ measured ] dam break at T = %.3f: front z/a %.3f, Martin and Moyce %.3f (%+.1f%%)\n", expected.time,
                static_cast<double>(front), expected.front, 100.0 * (front / expected.front - 1.0));
  }
}

TEST(SphFluid, StepsItselfWithinTheSoundSpeedsCourantLimit) {
  FluidParameters p;
  p.block_max = {0.2f, 0.2f, 0.2f};
  p.spacing = 0.05f;
  const SphFluid fluid(p, {}, fluid_particle_count(p));
  EXPECT_NEAR(fluid.sound_speed(), 10.0f * std::sqrt(2.0f * 9.81f * 0.2f), 1e-3f);
  EXPECT_LE(fluid.max_stable_step(), 0.3 * 0.05 / fluid.sound_speed() * (1 + 1e-6));
  const int n = fluid.substeps(1.0 / 60.0);
  EXPECT_LE(1.0 / 60.0 / n, fluid.max_stable_step());
  EXPECT_GT(1.0 / 60.0 / (n - 1), fluid.max_stable_step());
}

std::string fluid_hash(int threads) {
  FluidParameters p;
  p.block_max = {0.3f, 0.6f, 0.3f};
  p.spacing = 0.02f;  // 15 x 30 x 15 = 6750 particles
  ParticleSystem water = fluid_system(p, tank(0.6f, 0.3f));
  tbb::task_arena arena(threads);
  arena.execute([&] { step(water, 0.0005); });  // 3 substeps
  StateHash hash;
  hash_pool(water.pool(), hash);
  return hash.hex();
}

TEST(SphFluid, IsBitIdenticalAtOneTwoAndSevenThreads) {
  const std::string serial = fluid_hash(1);
  EXPECT_EQ(fluid_hash(2), serial);
  EXPECT_EQ(fluid_hash(7), serial);
}

TEST(SphFluid, RejectsAnInvertedBlockAZeroSpacingAndTooManyParticles) {
  FluidParameters p;
  p.block_min = {0, 1, 0};
  p.block_max = {1, 0, 1};
  EXPECT_THROW(fluid_particle_count(p), std::invalid_argument);
  p.block_min = {0, 0, 0};
  p.block_max = {1, 2, 1};
  p.spacing = 0.0f;
  EXPECT_THROW(fluid_particle_count(p), std::invalid_argument);
  p.spacing = 1e-4f;  // 10^12 particles
  EXPECT_THROW(fluid_particle_count(p), std::invalid_argument);
  p.spacing = 0.1f;
  EXPECT_EQ(fluid_particle_count(p), 10u * 20u * 10u);
}

}  // namespace
}  // namespace plume
