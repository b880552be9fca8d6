// Launch directions fill their cone uniformly; speeds keep to their range; a share of the
// emitter's velocity is inherited.
#include "emitters/velocity_cone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/random.hpp"

namespace plume {
namespace {

float degrees_between(const Vec3f& a, const Vec3f& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0f, 1.0f)) * 180.0f / std::numbers::pi_v<float>;
}

TEST(VelocityCone, DirectionsStayWithinTheSpreadAndCoverTheCap) {
  const Vec3f axis = Vec3f(0.0f, 1.0f, 1.0f).normalized();
  double outer_half = 0.0;
  constexpr int kSamples = 20000;
  for (int i = 0; i < kSamples; ++i) {
    const auto s = static_cast<std::uint64_t>(i);
    const Vec3f d = direction_in_cone(axis, 40.0f, random_unit(9, s, 0), random_unit(9, s, 1));
    ASSERT_NEAR(d.norm(), 1.0f, 1e-5f);
    const float angle = degrees_between(d, axis);
    ASSERT_LE(angle, 40.0f + 1e-2f);
    // Uniform on the cap: the share beyond angle a is (cos a - cos 40) / (1 - cos 40).
    outer_half += angle > 20.0f ? 1.0 : 0.0;
  }
  const double c20 = std::cos(20.0 * std::numbers::pi / 180.0), c40 = std::cos(40.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(outer_half / kSamples, (c20 - c40) / (1.0 - c40), 0.015);
}

TEST(VelocityCone, NoSpreadFiresAlongTheAxisAndSpeedsKeepToTheirRange) {
  const VelocityCone cone{{1.0f, 0.0f, 0.0f}, 0.0f, {2.0f, 3.0f}, 0.0f};
  for (float u : {0.0f, 0.5f, 0.999f}) {
    const Vec3f v = cone.sample(0.3f, 0.7f, u, Vec3f::Zero());
    EXPECT_NEAR(v.y(), 0.0f, 1e-6f);
    EXPECT_NEAR(v.z(), 0.0f, 1e-6f);
    EXPECT_NEAR(v.x(), 2.0f + u, 1e-6f);
  }
}

TEST(VelocityCone, InheritsAShareOfTheEmittersVelocity) {
  const VelocityCone cone{{0.0f, 1.0f, 0.0f}, 0.0f, {1.0f, 1.0f}, 0.5f};
  const Vec3f v = cone.sample(0.0f, 0.0f, 0.0f, {4.0f, 0.0f, -2.0f});
  EXPECT_NEAR((v - Vec3f(2.0f, 1.0f, -1.0f)).norm(), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace plume
