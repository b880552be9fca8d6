#include "core/plane_collider.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace plume {
namespace {

// One particle's state before and after a step; run() classifies it against the plane
// before and collides it after, as a step does.
struct Probe {
  float x0[3], v0[3], x[3], v[3];
  std::size_t run(const Plane& plane) {
    std::uint32_t contact = 0;
    classify_contacts(plane, {1, &x0[0], &x0[1], &x0[2], &v0[0], &v0[1], &v0[2]}, &contact);
    return collide(plane, &contact, {1, &x[0], &x[1], &x[2], &v[0], &v[1], &v[2]});
  }
};

Plane ground(float restitution, float friction) {
  Plane p;
  p.restitution = restitution;
  p.friction = friction;
  return p;
}

TEST(PlaneCollider, ResponseReflectsTheNormalPartScaledByRestitution) {
  // Arriving from 0.2 m up at (3, -4, 1) m/s, ending 0.05 m below: V' = V_T - k_r V_N.
  Probe p{{0, 0.2f, 0}, {3, -4, 1}, {0.1f, -0.05f, 0}, {3, -4, 1}};
  EXPECT_EQ(p.run(ground(0.5f, 0.0f)), 1u);
  EXPECT_FLOAT_EQ(p.v[0], 3.0f);
  EXPECT_FLOAT_EQ(p.v[1], 2.0f);
  EXPECT_FLOAT_EQ(p.v[2], 1.0f);
  EXPECT_FLOAT_EQ(p.x[1], 0.0f) << "projected back onto the plane";
  EXPECT_FLOAT_EQ(p.x[0], 0.1f);
}

TEST(PlaneCollider, ResponseOnATiltedPlane) {
  Plane tilted;
  tilted.normal = Vec3f(1, 1, 0).normalized();
  tilted.restitution = 1.0f;
  // Heading straight into the plane, just in front of it: an elastic bounce reverses V.
  Probe p{{1, 1, 0}, {-1, -1, 0}, {0.0002f, 0.0002f, 0}, {-1, -1, 0}};
  p.run(tilted);
  EXPECT_NEAR(p.v[0], 1.0f, 1e-6);
  EXPECT_NEAR(p.v[1], 1.0f, 1e-6);
  // With a tangential part, only the normal part flips.
  Probe q{{1, 1, 0}, {0, -2, 0}, {0.0001f, 0.0001f, 0}, {0, -2, 0}};
  q.run(tilted);
  EXPECT_NEAR(q.v[0], 2.0f, 1e-6);
  EXPECT_NEAR(q.v[1], 0.0f, 1e-6);
}

TEST(PlaneCollider, CoulombFrictionTakesAtMostMuTimesTheNormalImpulse) {
  // Normal impulse (1 + 0.5) * 2 = 3 m/s; mu 0.25 takes 0.75 m/s off a 5 m/s slide.
  Probe p{{0, 0.1f, 0}, {5, -2, 0}, {0, -0.01f, 0}, {5, -2, 0}};
  p.run(ground(0.5f, 0.25f));
  EXPECT_FLOAT_EQ(p.v[0], 4.25f);
  EXPECT_FLOAT_EQ(p.v[1], 1.0f);
  // Strong friction stops the slide but never reverses it.
  Probe q{{0, 0.1f, 0}, {0.5f, -2, 0}, {0, -0.01f, 0}, {0.5f, -2, 0}};
  q.run(ground(0.5f, 10.0f));
  EXPECT_FLOAT_EQ(q.v[0], 0.0f);
}

TEST(PlaneCollider, ParticlesLeavingOrFarAboveAreUntouched) {
  Probe leaving{{0, 0.0f, 0}, {0, 1, 0}, {0, 0.0005f, 0}, {0, 1, 0}};
  EXPECT_EQ(leaving.run(ground(0.5f, 0.0f)), 1u);
  EXPECT_FLOAT_EQ(leaving.v[1], 1.0f);
  Probe above{{0, 2, 0}, {0, -1, 0}, {0, 1.9f, 0}, {0, -1, 0}};
  EXPECT_EQ(above.run(ground(0.5f, 0.0f)), 0u);
  EXPECT_FLOAT_EQ(above.v[1], -1.0f);
}

TEST(PlaneCollider, ParticlesInsideTheSolidFromTheStartAreLeftAlone) {
  Probe inside{{0, -1, 0}, {0, -1, 0}, {0, -1.1f, 0}, {0, -1, 0}};
  EXPECT_EQ(inside.run(ground(0.5f, 0.0f)), 0u);
  EXPECT_FLOAT_EQ(inside.x[1], -1.1f);
}

TEST(PlaneCollider, AParticleAlreadyInContactComesToRestWithoutBouncing) {
  Probe resting{{0, 0, 0}, {0, 0, 0}, {0, -0.0003f, 0}, {0, -0.04f, 0}};
  resting.run(ground(0.9f, 0.0f));
  EXPECT_FLOAT_EQ(resting.v[1], 0.0f);
  EXPECT_FLOAT_EQ(resting.x[1], 0.0f);
}

TEST(PlaneCollider, AStepThatCrossesThePlaneAtAnySpeedIsCaught) {
  for (float speed : {120.0f, 1000.0f, 1e6f}) {
    Probe p{{0, 0.5f, 0}, {0, -speed, 0}, {0, 0.5f - speed / 240, 0}, {0, -speed, 0}};
    p.run(ground(0.5f, 0.0f));
    EXPECT_FLOAT_EQ(p.x[1], 0.0f) << speed;
    EXPECT_FLOAT_EQ(p.v[1], 0.5f * speed) << speed;
  }
}

}  // namespace
}  // namespace plume
