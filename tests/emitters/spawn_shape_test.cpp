// Every spawn shape puts its samples inside itself, spread uniformly over its volume or area.
#include "emitters/spawn_shape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/random.hpp"

namespace plume {
namespace {

constexpr int kSamples = 20000;

template <class Check>
void for_samples(const SpawnShape& shape, Check check) {
  for (int i = 0; i < kSamples; ++i) {
    const auto serial = static_cast<std::uint64_t>(i);
    check(sample_shape(shape, random_unit(5, serial, 0), random_unit(5, serial, 1), random_unit(5, serial, 2)));
  }
}

TEST(SpawnShape, PointIsTheOrigin) {
  for_samples(PointShape{}, [](const Vec3f& x) { ASSERT_EQ(x, Vec3f::Zero()); });
}

TEST(SpawnShape, SphereFillsItsBallUniformly) {
  // Uniform in a ball of radius R: the fraction within R/2 is 1/8, and the mean is 0.
  double inner = 0.0;
  Vec3f mean = Vec3f::Zero();
  for_samples(SphereShape{2.0f}, [&](const Vec3f& x) {
    ASSERT_LE(x.norm(), 2.0f + 1e-5f);
    inner += x.norm() < 1.0f ? 1.0 : 0.0;
    mean += x / kSamples;
  });
  EXPECT_NEAR(inner / kSamples, 0.125, 0.01);
  EXPECT_LT(mean.norm(), 0.05f);
}

TEST(SpawnShape, BoxStaysWithinItsHalfExtents) {
  const Vec3f h(1.0f, 0.0f, 3.0f);
  double left = 0.0;
  for_samples(BoxShape{h}, [&](const Vec3f& x) {
    ASSERT_LE(std::fabs(x.x()), 1.0f);
    ASSERT_EQ(x.y(), 0.0f);
    ASSERT_LE(std::fabs(x.z()), 3.0f);
    left += x.x() < 0.0f ? 1.0 : 0.0;
  });
  EXPECT_NEAR(left / kSamples, 0.5, 0.02);
}

TEST(SpawnShape, DiscLiesInItsPlaneAndFillsItsArea) {
  const Vec3f normal = Vec3f(1.0f, 1.0f, 0.0f).normalized();
  double inner = 0.0;
  for_samples(DiscShape{1.5f, normal}, [&](const Vec3f& x) {
    ASSERT_NEAR(x.dot(normal), 0.0f, 1e-5f);
    ASSERT_LE(x.norm(), 1.5f + 1e-5f);
    inner += x.norm() < 0.75f ? 1.0 : 0.0;
  });
  EXPECT_NEAR(inner / kSamples, 0.25, 0.01);  // area grows as r^2
}

TEST(SpawnShape, ConeStaysWithinItsAngleAndHeight) {
  const ConeShape cone{2.0f, 30.0f, {0.0f, 0.0f, 1.0f}};
  const float tan_angle = std::tan(30.0f * std::numbers::pi_v<float> / 180.0f);
  double shallow = 0.0;
  for_samples(cone, [&](const Vec3f& x) {
    const float depth = x.z();
    ASSERT_GE(depth, 0.0f);
    ASSERT_LE(depth, 2.0f + 1e-5f);
    ASSERT_LE(std::hypot(x.x(), x.y()), depth * tan_angle + 1e-5f);
    shallow += depth < 1.0f ? 1.0 : 0.0;
  });
  EXPECT_NEAR(shallow / kSamples, 0.125, 0.01);  // volume grows as depth^3
}

}  // namespace
}  // namespace plume
