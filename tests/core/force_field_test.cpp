#include "core/forces/force_field.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

namespace plume {
namespace {

// One particle at x with velocity v and mass m, and its accumulated force.
struct Single {
  float x[3], v[3], m, f[3] = {0, 0, 0};
  ParticleBlock block() { return {1, &x[0], &x[1], &x[2], &v[0], &v[1], &v[2], &m, &f[0], &f[1], &f[2]}; }
};

Vec3f force_of(const ForceField& field, Vec3f x, Vec3f v, float mass, double t = 0.0) {
  Single s{{x.x(), x.y(), x.z()}, {v.x(), v.y(), v.z()}, mass};
  ParticleBlock b = s.block();
  accumulate(field, b, t, 0);
  return {s.f[0], s.f[1], s.f[2]};
}

TEST(ForceFields, GravityIsMassTimesGAndLeavesPinnedParticlesAlone) {
  const Vec3f f = force_of(Gravity{{0, -9.81f, 0}}, {1, 2, 3}, {4, 5, 6}, 2.0f);
  EXPECT_FLOAT_EQ(f.y(), -19.62f);
  EXPECT_EQ(force_of(Gravity{}, {0, 0, 0}, {0, 0, 0}, 0.0f), Vec3f::Zero());
}

TEST(ForceFields, DragOpposesVelocity) {
  const Vec3f f = force_of(Drag{0.5f}, {0, 0, 0}, {2, -4, 6}, 1.0f);
  EXPECT_EQ(f, Vec3f(-1, 2, -3));
}

TEST(ForceFields, WindPullsTowardsTheAirVelocityAndGustsInTime) {
  Wind wind{{2, 0, 0}, 0.5f, 0.5f, 1.0f};
  EXPECT_FLOAT_EQ(force_of(wind, {0, 0, 0}, {0, 0, 0}, 1.0f, 0.0).x(), 1.0f);
  EXPECT_FLOAT_EQ(force_of(wind, {0, 0, 0}, {0, 0, 0}, 1.0f, 0.25).x(), 1.5f);  // peak gust
  EXPECT_FLOAT_EQ(force_of(wind, {0, 0, 0}, {2, 0, 0}, 1.0f, 0.0).x(), 0.0f);   // moving with the air
}

TEST(ForceFields, VortexSwirlsAroundItsAxisAndIsFiniteOnIt) {
  const Vortex vortex{{0, 0, 0}, {0, 1, 0}, 2.0f, 0.5f};
  const Vec3f x{1, 3, 0};
  const Vec3f f = force_of(vortex, x, {0, 0, 0}, 1.0f);
  EXPECT_NEAR(f.dot(Vec3f(1, 0, 0)), 0.0f, 1e-6) << "no radial part";
  EXPECT_NEAR(f.dot(Vec3f(0, 1, 0)), 0.0f, 1e-6) << "no axial part";
  EXPECT_NEAR(f.z(), -2.0f * 1.0f / (1.0f + 0.25f), 1e-6) << "s |r| / (|r|^2 + r_c^2), axis x r";
  EXPECT_EQ(force_of(vortex, {0, 5, 0}, {0, 0, 0}, 1.0f), Vec3f::Zero());
  // Far away it falls off as 1/r.
  const float near = force_of(vortex, {10, 0, 0}, {0, 0, 0}, 1.0f).norm();
  const float far = force_of(vortex, {20, 0, 0}, {0, 0, 0}, 1.0f).norm();
  EXPECT_NEAR(near / far, 2.0f, 0.01f);
}

TEST(ForceFields, AttractorPullsInverseSquareFarAwayAndStaysFiniteAtItsCentre) {
  const Attractor attractor{{0, 0, 0}, 4.0f, 0.01f};
  const Vec3f f1 = force_of(attractor, {10, 0, 0}, {0, 0, 0}, 1.0f);
  const Vec3f f2 = force_of(attractor, {20, 0, 0}, {0, 0, 0}, 1.0f);
  EXPECT_LT(f1.x(), 0.0f);
  EXPECT_NEAR(f1.x() / f2.x(), 4.0f, 0.01f);
  EXPECT_NEAR(f1.x(), -4.0f / 100.0f, 1e-5);
  EXPECT_EQ(force_of(attractor, {0, 0, 0}, {0, 0, 0}, 1.0f), Vec3f::Zero());
  const Attractor repeller{{0, 0, 0}, -4.0f, 0.01f};
  EXPECT_GT(force_of(repeller, {10, 0, 0}, {0, 0, 0}, 1.0f).x(), 0.0f);
}

}  // namespace
}  // namespace plume
