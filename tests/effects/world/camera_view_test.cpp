// Whether a sphere is in a camera's view: the cone that holds the frustum, and a distance.
#include "effects/world/camera_view.hpp"

#include <gtest/gtest.h>

namespace plume {
namespace {

// Looking down -z from z = 10 sees the origin; looking down +z does not.
Camera looking(float direction) {
  Camera camera;
  camera.eye = {0.0f, 2.0f, 10.0f};
  camera.target = {0.0f, 2.0f, 10.0f - direction};
  return camera;
}
const Camera kTowards = looking(1.0f);
const Camera kAway = looking(-1.0f);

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
