// The response at a collider against the lecture's V' = V_T - k_r V_N and Coulomb friction,
// stepped by a small symplectic Euler loop of the tests' own.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/colliders/collider_set.hpp"

namespace plume {
namespace {

struct Particles {
  std::vector<float> x, y, z, vx, vy, vz;
  std::vector<std::uint8_t> dying;

  void add(const Vec3f& p, const Vec3f& v) {
    x.push_back(p.x()), y.push_back(p.y()), z.push_back(p.z());
    vx.push_back(v.x()), vy.push_back(v.y()), vz.push_back(v.z());
    dying.push_back(0);
  }
  ParticleSpan span() { return {x.size(), x.data(), y.data(), z.data(), vx.data(), vy.data(), vz.data()}; }
  [[nodiscard]] Vec3f position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  [[nodiscard]] Vec3f velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
};

// v += g h, x += v h, then the colliders.
void step(ColliderSet& set, Particles& p, const Vec3f& g, float h) {
  set.advance(h);
  Particles start = p;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    p.vx[i] += g.x() * h, p.vy[i] += g.y() * h, p.vz[i] += g.z() * h;
    p.x[i] += p.vx[i] * h, p.y[i] += p.vy[i] * h, p.z[i] += p.vz[i] * h;
  }
  set.collide(p.span(), start.span(), p.dying.data());
}

Collider sphere(float radius, float restitution, float friction = 0.0f) {
  Collider c;
  c.shape = SolidSphere{{0, 0, 0}, radius};
  c.restitution = restitution;
  c.friction = friction;
  return c;
}

const Vec3f kNoGravity{0, 0, 0};
const Vec3f kGravity{0, -9.81f, 0};

TEST(ColliderResponse, HeadOnHitOnASphereReflectsScaledByRestitution) {
  ColliderSet set({sphere(1.0f, 0.5f)});
  Particles p;
  p.add({0, 1.5f, 0}, {0, -10, 0});
  step(set, p, kNoGravity, 0.1f);  // would end at y = 0.5, inside
  EXPECT_FLOAT_EQ(p.y[0], 1.0f) << "placed on the surface where the step met it";
  EXPECT_FLOAT_EQ(p.vy[0], 5.0f);
  EXPECT_FLOAT_EQ(p.vx[0], 0.0f);
}

TEST(ColliderResponse, ObliqueHitUsesTheTrueContactNormal) {
  // Falling at x = 0.6 onto the unit sphere: contact at (0.6, 0.8), N = (0.6, 0.8, 0).
  // V = (0, -10): N.V = -8, V_N = (-4.8, -6.4), V_T = (4.8, -3.6); k_r = 0.5:
  // V' = V_T - k_r V_N = (7.2, -0.4).
  for (const float mu : {0.0f, 0.2f}) {
    ColliderSet set({sphere(1.0f, 0.5f, mu)});
    Particles p;
    p.add({0.6f, 2, 0}, {0, -10, 0});
    step(set, p, kNoGravity, 0.2f);
    // With mu = 0.2 the normal impulse 1.5 * 8 = 12 takes 2.4 m/s off |V_T| = 6: V_T' = 0.6 V_T.
    const Vec3f expected = mu == 0.0f ? Vec3f(7.2f, -0.4f, 0) : Vec3f(0.6f * 4.8f + 2.4f, 0.6f * -3.6f + 3.2f, 0);
    EXPECT_NEAR(p.vx[0], expected.x(), 1e-4) << "mu " << mu;
    EXPECT_NEAR(p.vy[0], expected.y(), 1e-4) << "mu " << mu;
    EXPECT_GE(p.position(0).norm(), 1.0f - 1e-6f) << "not left inside";
  }
}

TEST(ColliderResponse, AParticleRestsOnTopOfASphereWithoutJitter) {
  ColliderSet set({sphere(1.0f, 0.5f)});
  Particles p;
  p.add({0, 1, 0}, {0, 0, 0});
  float worst_speed = 0.0f, worst_height = 0.0f;
  for (int s = 0; s < 10000; ++s) {
    step(set, p, kGravity, 1.0f / 240.0f);
    worst_speed = std::max(worst_speed, p.velocity(0).norm());
    worst_height = std::max(worst_height, std::abs(p.y[0] - 1.0f));
  }
  EXPECT_LT(worst_speed, 1e-6f);
  EXPECT_LT(worst_height, 1e-6f);
  EXPECT_EQ(p.x[0], 0.0f);
}

// A particle let go on the top face of a box tilted by `degrees`, after `steps`.
Particles slide(float degrees, float mu, int steps, float h) {
  Collider c;
  SolidBox box;
  box.half_extents = {5, 0.5f, 5};
  box.rotation = Eigen::AngleAxisf(degrees * static_cast<float>(M_PI) / 180.0f, Vec3f::UnitZ()).toRotationMatrix();
  c.shape = box;
  c.restitution = 0.0f;
  c.friction = mu;
  ColliderSet set({c});
  Particles p;
  p.add(box.rotation * Vec3f(0, 0.5f, 0), {0, 0, 0});
  for (int s = 0; s < steps; ++s) step(set, p, kGravity, h);
  return p;
}

TEST(ColliderResponse, FrictionHoldsBelowTheAngleTanThetaEqualsMuAndSlidesAbove) {
  // mu = 0.5: theta* = atan(0.5) = 26.57 degrees. Above it the slide accelerates at
  // a = g (sin theta - mu cos theta).
  const float mu = 0.5f, h = 1.0f / 240.0f;
  const float critical = std::atan(mu) * 180.0f / static_cast<float>(M_PI);
  const int steps = 480;
  const Particles held = slide(critical - 1.0f, mu, steps, h);
  const Vec3f start = Eigen::AngleAxisf((critical - 1.0f) * static_cast<float>(M_PI) / 180.0f, Vec3f::UnitZ())
                          .toRotationMatrix() * Vec3f(0, 0.5f, 0);
  EXPECT_LT((held.position(0) - start).norm(), 1e-6f);
  EXPECT_EQ(held.velocity(0).norm(), 0.0f);

  const float theta = (critical + 1.0f) * static_cast<float>(M_PI) / 180.0f;
  const Particles sliding = slide(critical + 1.0f, mu, steps, h);
  const float a = 9.81f * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR(sliding.velocity(0).norm(), a * static_cast<float>(steps) * h, 1e-3f * a * steps * h);
  // Down the slope, along the face.
  const Vec3f downhill = -Vec3f(std::cos(theta), std::sin(theta), 0);
  EXPECT_GT(sliding.velocity(0).normalized().dot(downhill), 1.0f - 1e-5f);
}

TEST(ColliderResponse, AContainerKeepsEveryParticleInside) {
  Collider bowl = sphere(1.0f, 0.9f, 0.1f);
  bowl.inside = true;
  ColliderSet set({bowl});
  Particles p;
  for (int i = 0; i < 64; ++i) {
    const float a = 0.37f * static_cast<float>(i), speed = 5.0f + static_cast<float>(i % 7) * 10.0f;
    p.add({0.1f * std::cos(a), 0.1f * std::sin(a), 0}, {speed * std::cos(3 * a), speed * std::sin(a), speed * std::sin(5 * a)});
  }
  float farthest = 0.0f;
  for (int s = 0; s < 200; ++s) {
    step(set, p, kGravity, 1.0f / 240.0f);
    for (std::size_t i = 0; i < 64; ++i) farthest = std::max(farthest, p.position(i).norm());
  }
  EXPECT_LE(farthest, 1.0f + 1e-5f);
}

TEST(ColliderResponse, AKillBoxMarksExactlyTheParticlesThatEnterIt) {
  Collider drain;
  drain.shape = SolidBox{{0, 1, 0}, {1, 1, 1}};
  drain.kill = true;
  ColliderSet set({drain});
  Particles p;
  // A row falling across the box: x = -3.05 ... 2.95 every 0.5 m; four lie over |x| < 1.
  for (int k = 0; k < 13; ++k) p.add({-3.05f + 0.5f * static_cast<float>(k), 5, 0}, {0, -20, 0});
  for (int s = 0; s < 60; ++s) step(set, p, kGravity, 1.0f / 240.0f);
  for (std::size_t i = 0; i < 13; ++i) {
    EXPECT_EQ(p.dying[i], std::abs(p.x[i]) < 1.0f ? 1 : 0) << "x = " << p.x[i];
  }
}

TEST(ColliderResponse, AMovingPaddleHitsWithItsSurfaceVelocity) {
  // A paddle at 5 m/s meets a particle at rest: relative V = -5 along N, so the particle
  // leaves at 5 + k_r 5 = 7.5 m/s.
  Collider paddle;
  paddle.shape = SolidBox{{-1, 0, 0}, {0.1f, 1, 1}};
  paddle.restitution = 0.5f;
  paddle.velocity = {5, 0, 0};
  ColliderSet set({paddle});
  Particles p;
  p.add({0, 0, 0}, {0, 0, 0});
  for (int s = 0; s < 40; ++s) step(set, p, kNoGravity, 0.01f);
  EXPECT_NEAR(p.vx[0], 7.5f, 1e-4f);
  const auto& box = std::get<SolidBox>(set.colliders()[0].shape);
  EXPECT_GT(p.x[0], box.centre.x() + 0.1f) << "ahead of the paddle";
}

TEST(ColliderResponse, ASpinningSphereThrowsARestingParticleSideways) {
  // Spinning about z at w, the top of a unit sphere moves at w x (0, 1, 0) = (-w, 0, 0);
  // friction drags a resting particle towards that speed.
  Collider ball = sphere(1.0f, 0.0f, 1.0f);
  ball.angular_velocity = {0, 0, 2};
  ColliderSet set({ball});
  Particles p;
  p.add({0, 1, 0}, {0, 0, 0});
  step(set, p, kGravity, 1.0f / 240.0f);
  // One step: the normal impulse g h gives mu g h of the 2 m/s slip.
  EXPECT_NEAR(p.vx[0], -9.81f / 240.0f, 1e-5f);
}

TEST(ColliderResponse, FastParticlesNeverPassAThinSlabOrACapsule) {
  Collider slab;
  slab.shape = SolidBox{{0, 0, 0}, {5, 0.01f, 5}};
  Collider capsule;
  capsule.shape = SolidCapsule{{-5, 3, 0}, {5, 3, 0}, 0.01f};
  ColliderSet set({slab, capsule});
  Particles p;
  for (int i = 0; i < 32; ++i) {
    const float x = -4.0f + 0.25f * static_cast<float>(i);
    p.add({x, 0.5f, 0.1f * static_cast<float>(i % 5)}, {0.3f * static_cast<float>(i % 3), -1000, 0});
    p.add({x, 2.0f, 0}, {0, 1000, 0});
  }
  for (int s = 0; s < 20; ++s) step(set, p, kGravity, 1.0f / 240.0f);
  for (std::size_t i = 0; i < p.x.size(); i += 2) {
    EXPECT_GE(p.y[i], 0.01f - 1e-5f) << "through the slab: particle " << i;
    EXPECT_LE(p.y[i + 1], 3.0f - 0.01f + 1e-5f) << "through the capsule: particle " << i + 1;
  }
}

}  // namespace
}  // namespace plume
