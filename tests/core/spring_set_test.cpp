#include "core/forces/spring_set.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace plume {
namespace {

TEST(SpringSet, NewtonsThirdLawHoldsExactlyForEveryPair) {
  // A chain 0-1-2-3 and a diagonal 0-2: each particle gathers from its own springs.
  SpringSet set({{0, 1, 1.0f, 50.0f, 1.0f}, {1, 2, 1.0f, 50.0f, 1.0f}, {2, 3, 0.5f, 80.0f, 0.5f},
                 {0, 2, 1.5f, 20.0f, 0.0f}},
                4);
  std::vector<float> px{0, 1.2f, 2.1f, 3.3f}, py{0, 0.1f, -0.2f, 0.4f}, pz{0, 0, 0.3f, -0.1f};
  std::vector<float> vx{0.5f, 0, -1, 0.2f}, vy{0, 1, 0, -0.3f}, vz{0.1f, 0, 0, 0};
  std::vector<float> fx(4, 0), fy(4, 0), fz(4, 0);
  const float* const x[3] = {px.data(), py.data(), pz.data()};
  const float* const v[3] = {vx.data(), vy.data(), vz.data()};
  float* const f[3] = {fx.data(), fy.data(), fz.data()};
  set.accumulate(0, 4, x, v, f);

  // Particle 3 only feels spring 2: its force is exactly minus the force on particle 2 from it.
  const DampedSpring& s = set.springs()[2];
  const Vec3f on2 = spring_force(s, {px[2], py[2], pz[2]}, {px[3], py[3], pz[3]}, {vx[2], vy[2], vz[2]},
                                 {vx[3], vy[3], vz[3]});
  EXPECT_EQ(fx[3], -on2.x());
  EXPECT_EQ(fy[3], -on2.y());
  EXPECT_EQ(fz[3], -on2.z());
  // Internal forces sum to zero: momentum is conserved.
  EXPECT_NEAR(fx[0] + fx[1] + fx[2] + fx[3], 0.0f, 1e-4f);
  EXPECT_NEAR(fy[0] + fy[1] + fy[2] + fy[3], 0.0f, 1e-4f);
  EXPECT_NEAR(fz[0] + fz[1] + fz[2] + fz[3], 0.0f, 1e-4f);
}

TEST(SpringSet, SplittingTheRangeGivesTheSameForces) {
  SpringSet set({{0, 3, 1.0f, 10.0f, 1.0f}, {1, 3, 2.0f, 30.0f, 0.0f}, {2, 0, 0.5f, 5.0f, 2.0f}}, 4);
  std::vector<float> p0{0, 1, 2, 3}, p1{1, 0, 1, 0}, p2{0, 0, 1, 1}, zero(4, 0);
  const float* const x[3] = {p0.data(), p1.data(), p2.data()};
  const float* const v[3] = {p2.data(), p0.data(), zero.data()};
  std::vector<float> a0(4, 0), a1(4, 0), a2(4, 0), b0(4, 0), b1(4, 0), b2(4, 0);
  float* const whole[3] = {a0.data(), a1.data(), a2.data()};
  float* const split[3] = {b0.data(), b1.data(), b2.data()};
  set.accumulate(0, 4, x, v, whole);
  set.accumulate(0, 1, x, v, split);
  set.accumulate(1, 4, x, v, split);
  EXPECT_EQ(a0, b0);
  EXPECT_EQ(a1, b1);
  EXPECT_EQ(a2, b2);
}

TEST(SpringSet, RejectsSpringsOutsideThePoolOrJoiningAParticleToItself) {
  EXPECT_THROW(SpringSet({{0, 4, 1, 1, 0}}, 4), std::invalid_argument);
  EXPECT_THROW(SpringSet({{2, 2, 1, 1, 0}}, 4), std::invalid_argument);
}

}  // namespace
}  // namespace plume
