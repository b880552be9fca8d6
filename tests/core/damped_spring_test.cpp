#include "core/forces/damped_spring.hpp"

#include <gtest/gtest.h>

namespace plume {
namespace {

TEST(DampedSpring, HookeTermPullsAStretchedSpringTogether) {
  const DampedSpring s{0, 1, 2.0f, 100.0f, 0.0f};
  // |l| = 3, rest 2: f_a = -100 (3 - 2) l/|l| with l pointing from b to a along +x.
  const Vec3f f = spring_force(s, {3, 0, 0}, {0, 0, 0}, Vec3f::Zero(), Vec3f::Zero());
  EXPECT_FLOAT_EQ(f.x(), -100.0f);
  EXPECT_FLOAT_EQ(f.y(), 0.0f);
  // Compressed to 1: pushes apart.
  const Vec3f g = spring_force(s, {0, 1, 0}, {0, 0, 0}, Vec3f::Zero(), Vec3f::Zero());
  EXPECT_FLOAT_EQ(g.y(), 100.0f);
}

TEST(DampedSpring, DampingOpposesOnlyTheRateOfStretch) {
  const DampedSpring s{0, 1, 1.0f, 0.0f, 10.0f};
  // At rest length, a moving apart along the spring at 2 m/s: f_a = -10 * 2 along l.
  const Vec3f along = spring_force(s, {1, 0, 0}, {0, 0, 0}, {2, 0, 0}, Vec3f::Zero());
  EXPECT_FLOAT_EQ(along.x(), -20.0f);
  // Relative motion perpendicular to the spring is not damped.
  const Vec3f across = spring_force(s, {1, 0, 0}, {0, 0, 0}, {0, 5, 0}, Vec3f::Zero());
  EXPECT_FLOAT_EQ(across.norm(), 0.0f);
}

TEST(DampedSpring, ForceLawMatchesTheLectureFormulaInGeneralPosition) {
  const DampedSpring s{0, 1, 0.7f, 40.0f, 3.0f};
  const Vec3f xa{0.3f, -1.2f, 2.0f}, xb{-0.4f, 0.5f, 1.1f}, va{1.0f, 2.0f, -0.5f}, vb{-0.3f, 0.1f, 0.9f};
  const Eigen::Vector3d l = (xa - xb).cast<double>(), ldot = (va - vb).cast<double>();
  const Eigen::Vector3d expected = -(40.0 * (l.norm() - 0.7) + 3.0 * ldot.dot(l) / l.norm()) * l / l.norm();
  const Vec3f f = spring_force(s, xa, xb, va, vb);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f[i], expected[i], 1e-4);
}

TEST(DampedSpring, CoincidentEndsGiveNoForce) {
  const DampedSpring s{0, 1, 1.0f, 100.0f, 1.0f};
  EXPECT_EQ(spring_force(s, {1, 1, 1}, {1, 1, 1}, {1, 0, 0}, Vec3f::Zero()), Vec3f::Zero());
}

}  // namespace
}  // namespace plume
