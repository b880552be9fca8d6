// Hard cases stay numerically stable, stepped as the engine steps them
// (ParticleSystem::step): the stiff cloth at 30 Hz, the dropped jello, a stiff hanging
// chain, and a cloth 10 km from the origin. Each case asserts its bound and prints what it
// measured.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "systems/cloth.hpp"
#include "systems/jello.hpp"
#include "systems/mechanical_energy.hpp"

namespace plume {
namespace {

Vec3f position_of(const ParticlePool& pool, std::size_t i) {
  return {pool.column(Attribute::px)[i], pool.column(Attribute::py)[i], pool.column(Attribute::pz)[i]};
}

// 32 x 32 cloth of 1 g particles 5 cm apart, 10,000 N/m stretch springs, two top corners
// pinned: omega = sqrt(k/m) ~ 3200 rad/s, so h omega ~ 100 at 30 Hz, fifty times
// explicit Euler's limit.
ClothDescription stiff_cloth(const Vec3f& origin) {
  ClothDescription c;
  c.width = 32;
  c.height = 32;
  c.spacing = 0.05f;
  c.particle_mass = 0.001f;
  c.origin = origin;
  c.stretch = {10000.0f, 0.5f};
  c.shear = {1000.0f, 0.2f};
  c.bend = {100.0f, 0.05f};
  c.pinned_corners = {ClothCorner::top_left, ClothCorner::top_right};
  return c;
}

ParticleSystem hanging_cloth(const Vec3f& origin = {0.0f, 2.0f, 0.0f}) {
  ParticleModel model;
  model.forces = {Gravity{}};
  return make_spring_system(make_cloth(stiff_cloth(origin)), std::move(model));
}

constexpr double kClothStep = 1.0 / 30;

TEST(StiffCloth, ImplicitEulerHangsStablyAtThirtyHertzForTenSeconds) {
  ParticleSystem cloth = hanging_cloth();
  const double start = mechanical_energy(cloth).total();
  double previous = start, worst_stretch = 0.0, largest_rise = 0.0;
  for (int i = 0; i < 300; ++i) {
    cloth.step(Integrator::implicit_euler, kClothStep);
    ASSERT_TRUE(state_is_finite(cloth.pool())) << "step " << i;
    const double energy = mechanical_energy(cloth).total();
    largest_rise = std::max(largest_rise, energy - previous);
    ASSERT_LE(energy, previous + 1e-9 * std::abs(previous)) << "energy grew at step " << i;
    previous = energy;
    worst_stretch = std::max(worst_stretch, max_spring_stretch(cloth));
    ASSERT_LT(max_spring_stretch(cloth), 1.10) << "Provot's 10% bound, step " << i;
  }
  const double kinetic = mechanical_energy(cloth).kinetic;
  EXPECT_LT(kinetic, 1e-9) << "at rest after ten seconds";
  // Hanging: the free bottom edge sits below the pinned top edge.
  EXPECT_LT(cloth.pool().column(Attribute::py)[31 * 32 + 16], cloth.pool().column(Attribute::py)[0] - 1.0f);
  std::printf("[ measured ] stiff cloth: max stretch %.5f, energy %.4f J -> %.4f J, largest rise %.3g J, "
              "kinetic at 10 s %.3g J, %d CG iterations in the last step\n",
              worst_stretch, start, previous, largest_rise, kinetic, cloth.last_solver_iterations());
}

TEST(StiffCloth, ExplicitEulerBlowsUpAtTheSameStepAndTheMeasuresShowIt) {
  ParticleSystem cloth = hanging_cloth();
  int blew_up_at = -1;
  for (int i = 0; i < 30 && blew_up_at < 0; ++i) {
    cloth.step(Integrator::euler, kClothStep);
    if (!state_is_finite(cloth.pool()) || max_spring_stretch(cloth) > 10.0) blew_up_at = i;
  }
  EXPECT_GE(blew_up_at, 0);
  std::printf("[ measured ] explicit Euler at 1/30 s: beyond 10x stretch or not finite at step %d\n", blew_up_at);
}

// The signed volume of the cell whose lowest corner is (x, y, z), seen from each of its 8
// corners along the cell's three edges there: all positive while the cell is not inverted.
bool cell_is_upright(const ParticlePool& pool, int n, int x, int y, int z) {
  const auto at = [&](int i, int j, int k) { return position_of(pool, static_cast<std::size_t>((k * n + j) * n + i)); };
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const int i = x + dx, j = y + dy, k = z + dz;
    // Edges point from this corner to its neighbours in the cell; flipping each edge that
    // points down an axis keeps the orientation that of +x, +y, +z.
    const Vec3f ex = (at(x + 1 - dx, j, k) - at(i, j, k)) * (dx ? -1.0f : 1.0f);
    const Vec3f ey = (at(i, y + 1 - dy, k) - at(i, j, k)) * (dy ? -1.0f : 1.0f);
    const Vec3f ez = (at(i, j, z + 1 - dz) - at(i, j, k)) * (dz ? -1.0f : 1.0f);
    if (!(ex.cross(ey).dot(ez) > 0.0f)) return false;
  }
  return true;
}

TEST(Jello, DroppedFromTwoMetresStaysIntactAndComesToRestAboveTheGround) {
  constexpr int kN = 8;
  JelloDescription jello;
  jello.size = kN;
  jello.origin = {0.0f, 2.0f, 0.0f};  // its lowest face 2 m up
  ParticleModel model;
  model.forces = {Gravity{}};
  Plane ground;
  ground.restitution = 0.0f;
  ground.friction = 0.5f;
  model.planes = {ground};
  ParticleSystem cube = make_spring_system(make_jello(jello), std::move(model));
  // It lands at 6.3 m/s. Collisions act after the step, so a step must not carry the layer
  // above the bottom one through it: 6.3 m/s h < 0.1 m, with room to spare.
  const double h = 1.0 / 240;
  double worst_stretch = 0.0;
  float lowest = 2.0f;
  for (int i = 0; i < 1200; ++i) {  // five seconds: the fall takes 0.64
    cube.step(Integrator::implicit_euler, h);
    ASSERT_TRUE(state_is_finite(cube.pool())) << "step " << i;
    const double stretch = max_spring_stretch(cube);
    worst_stretch = std::max(worst_stretch, stretch);
    ASSERT_LT(stretch, 2.0) << "step " << i;
    for (int z = 0; z + 1 < kN; ++z) {
      for (int y = 0; y + 1 < kN; ++y) {
        for (int x = 0; x + 1 < kN; ++x) ASSERT_TRUE(cell_is_upright(cube.pool(), kN, x, y, z)) << "step " << i;
      }
    }
    const float* py = cube.pool().column(Attribute::py);
    lowest = std::min(lowest, *std::min_element(py, py + cube.pool().alive()));
  }
  const float* py = cube.pool().column(Attribute::py);
  const float bottom = *std::min_element(py, py + cube.pool().alive());
  const double kinetic = mechanical_energy(cube).kinetic;
  EXPECT_GE(lowest, -ground.epsilon) << "never below the plane";
  EXPECT_LT(bottom, 0.01f) << "landed";
  EXPECT_LT(kinetic, 1e-6) << "at rest";
  std::printf("[ measured ] jello: max stretch %.4f, lowest point ever %.3g m, kinetic at 5 s %.3g J\n",
              worst_stretch, lowest, kinetic);
}

TEST(StiffChain, AHundredParticlesAtAMillionNewtonsPerMetreHangStillAtSixtyHertz) {
  constexpr int kParticles = 100;
  constexpr float kRest = 0.1f, kMass = 0.01f, kStiffness = 1e6f;
  SpringMesh chain;
  for (int i = 0; i < kParticles; ++i) chain.positions.push_back({0.0f, 10.0f - kRest * static_cast<float>(i), 0.0f});
  chain.inverse_mass.assign(kParticles, 1.0f / kMass);
  chain.inverse_mass[0] = 0.0f;
  for (std::uint32_t i = 0; i + 1 < kParticles; ++i) chain.connect(i, i + 1, SpringClass::stretch, {kStiffness, 1.0f});
  ParticleModel model;
  model.forces = {Gravity{}};
  ParticleSystem system = make_spring_system(chain, std::move(model));
  double worst_stretch = 0.0;
  for (int i = 0; i < 600; ++i) {  // ten seconds
    system.step(Integrator::implicit_euler, 1.0 / 60);
    ASSERT_TRUE(state_is_finite(system.pool())) << "step " << i;
    worst_stretch = std::max(worst_stretch, max_spring_stretch(system));
    ASSERT_LT(max_spring_stretch(system), 1.01) << "step " << i;
  }
  // At rest the top spring holds the 99 particles below it: extension 99 m g / k, a stretch
  // of 1 + 9.7e-5; float positions near 10 m resolve 1e-6 m, 1e-5 of a spring.
  const double top = 1.0 + (kParticles - 1) * kMass * 9.81 / (kStiffness * kRest);
  const double kinetic = mechanical_energy(system).kinetic;
  EXPECT_NEAR(max_spring_stretch(system), top, 2e-5);
  EXPECT_LT(kinetic, 1e-9) << "at rest";
  std::printf("[ measured ] chain: max stretch ever %.7f, at rest %.7f (static %.7f), kinetic %.3g J\n", worst_stretch,
              max_spring_stretch(system), top, kinetic);
}


// Largest distance between the displacements (x(t) - x(0)) of the same cloth at the origin
// and at `offset`, after `steps` implicit steps at 30 Hz.
double displacement_gap(const Vec3f& offset, int steps) {
  const Vec3f home{0.0f, 2.0f, 0.0f};
  ParticleSystem near = hanging_cloth(home), far = hanging_cloth(home + offset);
  const std::size_t n = near.pool().alive();
  std::vector<Vec3f> near_start, far_start;
  for (std::size_t i = 0; i < n; ++i) {
    near_start.push_back(position_of(near.pool(), i));
    far_start.push_back(position_of(far.pool(), i));
  }
  for (int i = 0; i < steps; ++i) {
    near.step(Integrator::implicit_euler, kClothStep);
    far.step(Integrator::implicit_euler, kClothStep);
  }
  double gap = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3f a = position_of(near.pool(), i) - near_start[i];
    const Vec3f b = position_of(far.pool(), i) - far_start[i];
    gap = std::max(gap, static_cast<double>((a - b).norm()));
  }
  return gap;
}

// Positions are floats: at 10 km from the origin they resolve 2^-10 m ~ 1 mm (one ulp), 2%
// of the cloth's 5 cm spacing. The tolerance: over a second of swinging, every particle's
// displacement matches the cloth at the origin's to within one ulp of the offset's
// coordinates (7.6 um at 100 m, 61 um at 1 km, 0.98 mm at 10 km).
TEST(FarFromOrigin, ACloth10KmAwayMovesLikeOneAtTheOriginToWithinAFloatUlp) {
  for (float d : {100.0f, 1000.0f, 10000.0f}) {
    const double gap = displacement_gap({d, d, d}, 30);
    const double ulp = std::nextafter(d, 2.0f * d) - d;
    EXPECT_LE(gap, ulp) << d << " m from the origin";
    std::printf("[ measured ] cloth %g m from the origin: displacements differ by %.3g m after 1 s (ulp %.3g m)\n", d,
                gap, ulp);
  }
}

}  // namespace
}  // namespace plume
