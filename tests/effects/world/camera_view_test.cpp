// Whether a sphere is in a camera's view: the cone that holds the frustum, and a distance.
#include <gtest/gtest.h>

#include "effects/world/camera_view.hpp"
#include "tests/effects/world/test_cameras.hpp"

namespace plume {
namespace {

using testing_support::kAway;
using testing_support::kTowards;

TEST(CameraView, SpheresInFrontAreSeenAndThoseBehindOrFarAreNot) {
  EXPECT_TRUE(sphere_in_view(kTowards, 16.0f / 9.0f, Vec3f::Zero(), 1.0f, 1000.0f));
  EXPECT_FALSE(sphere_in_view(kAway, 16.0f / 9.0f, Vec3f::Zero(), 1.0f, 1000.0f));
  EXPECT_TRUE(sphere_in_view(kAway, 16.0f / 9.0f, Vec3f::Zero(), 11.0f, 1000.0f));  // the eye is inside it
  EXPECT_FALSE(sphere_in_view(kTowards, 16.0f / 9.0f, Vec3f(0.0f, 0.0f, -5000.0f), 1.0f, 1000.0f));
  // Just outside the frustum's side but its radius reaches in.
  EXPECT_FALSE(sphere_in_view(kTowards, 1.0f, Vec3f(20.0f, 2.0f, 0.0f), 0.5f, 1000.0f));
  EXPECT_TRUE(sphere_in_view(kTowards, 1.0f, Vec3f(20.0f, 2.0f, 0.0f), 15.0f, 1000.0f));
}

}  // namespace
}  // namespace plume
