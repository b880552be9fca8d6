// Plane collisions through the whole step, for every integrator: fast particles never
// tunnel (against the ground and against tilted planes), resting particles neither sink
// nor jitter (on the ground, and held by friction on a slope), bouncing particles settle.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "systems/particle_system.hpp"

namespace plume {
namespace {

ParticleSystem single_particle_over_ground(float height, float vy, float restitution) {
  ParticleModel model;
  model.forces = {Gravity{}};
  Plane ground;
  ground.restitution = restitution;
  model.planes = {ground};
  ParticleSystem system({1, {}}, std::move(model));
  system.pool().spawn(1);
  system.pool().column(Attribute::py)[0] = height;
  system.pool().column(Attribute::vy)[0] = vy;
  return system;
}

float height_of(const ParticleSystem& s) { return s.pool().column(Attribute::py)[0]; }
float vy_of(const ParticleSystem& s) { return s.pool().column(Attribute::vy)[0]; }

class NoTunnelling : public ::testing::TestWithParam<std::tuple<Integrator, float>> {};

TEST_P(NoTunnelling, AFastParticleNeverEndsAStepBelowTheGround) {
  const auto [method, speed] = GetParam();
  ParticleSystem system = single_particle_over_ground(0.2f, -speed, 0.5f);
  const double h = 1.0 / 240;
  // A step covers 0.5 m at 120 m/s and 4 m at 1000 m/s: the first step crosses the plane
  // from 0.2 m above to far below it.
  system.step(method, h);
  EXPECT_GE(height_of(system), 0.0f);
  EXPECT_GT(vy_of(system), 0.0f) << "bounced on the first crossing step";
  for (int i = 0; i < 2400; ++i) {
    system.step(method, h);
    ASSERT_GE(height_of(system), 0.0f) << name(method) << " step " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Speeds, NoTunnelling,
                         ::testing::Combine(::testing::ValuesIn(kAllIntegrators), ::testing::Values(120.0f, 1000.0f)),
                         [](const auto& info) {
                           return std::string(name(std::get<0>(info.param))) + "_" +
                                  std::to_string(static_cast<int>(std::get<1>(info.param)));
                         });

class RestingContact : public ::testing::TestWithParam<Integrator> {};

TEST_P(RestingContact, NeitherSinksNorJittersOverTenThousandSteps) {
  ParticleSystem system = single_particle_over_ground(0.0f, 0.0f, 0.5f);
  const float eps = system.model().planes[0].epsilon;
  float lowest = 0, highest = 0, fastest = 0;
  for (int i = 0; i < 10'000; ++i) {
    system.step(GetParam(), 1.0 / 240);
    lowest = std::min(lowest, height_of(system));
    highest = std::max(highest, height_of(system));
    fastest = std::max(fastest, std::abs(vy_of(system)));
  }
  EXPECT_GT(lowest, -eps);
  EXPECT_LT(highest - lowest, 1e-6f) << "no jitter";
  EXPECT_LT(fastest, 1e-6f);
}

INSTANTIATE_TEST_SUITE_P(Integrators, RestingContact, ::testing::ValuesIn(kAllIntegrators),
                         [](const auto& info) { return std::string(name(info.param)); });

TEST(Bouncing, ADroppedParticleLosesHeightEachBounceThenRests) {
  ParticleSystem system = single_particle_over_ground(1.0f, 0.0f, 0.5f);
  // Peak height after each bounce: k_r^2 of the previous one.
  std::vector<float> peaks;
  float previous_vy = 0;
  for (int i = 0; i < 240 * 10; ++i) {
    system.step(Integrator::symplectic_euler, 1.0 / 240);
    if (previous_vy > 0 && vy_of(system) <= 0) peaks.push_back(height_of(system));
    previous_vy = vy_of(system);
  }
  ASSERT_GE(peaks.size(), 3u);
  EXPECT_NEAR(peaks[0], 0.25f, 0.02f);
  EXPECT_NEAR(peaks[1] / peaks[0], 0.25f, 0.03f);
  EXPECT_LT(height_of(system), 1e-3f);
  EXPECT_EQ(vy_of(system), 0.0f) << "at rest after ten seconds";
}

TEST(Friction, ASlidingParticleStopsOnAFrictionalGround) {
  ParticleModel model;
  model.forces = {Gravity{}};
  Plane ground;
  ground.friction = 0.5f;
  model.planes = {ground};
  ParticleSystem system({1, {}}, std::move(model));
  system.pool().spawn(1);
  system.pool().column(Attribute::vx)[0] = 2.0f;
  for (int i = 0; i < 240; ++i) system.step(Integrator::symplectic_euler, 1.0 / 240);
  // Coulomb: deceleration mu g = 4.9 m/s^2 stops 2 m/s within half a second, after
  // 2^2 / (2 mu g) = 0.41 m.
  EXPECT_EQ(system.pool().column(Attribute::vx)[0], 0.0f);
  EXPECT_NEAR(system.pool().column(Attribute::px)[0], 0.41f, 0.02f);
}


Vec3f unit(float x, float y, float z) { return Vec3f(x, y, z).normalized(); }

float distance_to(const Plane& p, const ParticleSystem& s) {
  const ParticlePool& pool = s.pool();
  const Vec3f x(pool.column(Attribute::px)[0], pool.column(Attribute::py)[0], pool.column(Attribute::pz)[0]);
  return (x - p.point).dot(p.normal);
}

class TiltedPlanes : public ::testing::TestWithParam<Integrator> {};

TEST_P(TiltedPlanes, ParticlesAtAThousandMetresASecondNeverEndAStepBehindThem) {
  for (const Vec3f& normal : {unit(1, 1, 0), unit(0, 1, 1), unit(-1, 2, 0.5f), unit(0.3f, 1, -0.8f)}) {
    ParticleModel model;
    model.forces = {Gravity{}};
    Plane plane;
    plane.point = {1.0f, -2.0f, 0.5f};
    plane.normal = normal;
    model.planes = {plane};
    ParticleSystem system({1, {}}, std::move(model));
    system.pool().spawn(1);
    // 0.2 m in front, heading in at 1000 m/s with a sideways 50 m/s: a step covers 4 m.
    const Vec3f side = normal.cross(Vec3f(0.0f, 0.0f, 1.0f)).normalized();
    const Vec3f x = plane.point + 0.2f * normal, v = -1000.0f * normal + 50.0f * side;
    ParticlePool& pool = system.pool();
    pool.column(Attribute::px)[0] = x.x();
    pool.column(Attribute::py)[0] = x.y();
    pool.column(Attribute::pz)[0] = x.z();
    pool.column(Attribute::vx)[0] = v.x();
    pool.column(Attribute::vy)[0] = v.y();
    pool.column(Attribute::vz)[0] = v.z();
    for (int i = 0; i < 480; ++i) {
      system.step(GetParam(), 1.0 / 240);
      ASSERT_GE(distance_to(plane, system), -plane.epsilon) << name(GetParam()) << " step " << i;
      if (i == 0) {
        const Vec3f v1(pool.column(Attribute::vx)[0], pool.column(Attribute::vy)[0], pool.column(Attribute::vz)[0]);
        EXPECT_GT(v1.dot(normal), 0.0f) << "bounced on the first, crossing step";
      }
    }
  }
}

TEST_P(TiltedPlanes, AParticleRestingOnARoughSlopeStaysExactlyStill) {
  // A 30 degree slope with friction 1 > tan 30: static friction holds the particle.
  ParticleModel model;
  model.forces = {Gravity{}};
  Plane slope;
  slope.normal = unit(-0.5f, 0.8660254f, 0.0f);
  slope.friction = 1.0f;
  model.planes = {slope};
  ParticleSystem system({1, {}}, std::move(model));
  system.pool().spawn(1);
  for (int i = 0; i < 10'000; ++i) {
    system.step(GetParam(), 1.0 / 240);
    ASSERT_EQ(system.pool().column(Attribute::px)[0], 0.0f) << name(GetParam()) << " step " << i;
    ASSERT_EQ(system.pool().column(Attribute::py)[0], 0.0f) << name(GetParam()) << " step " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, TiltedPlanes, ::testing::ValuesIn(kAllIntegrators),
                         [](const auto& info) { return std::string(name(info.param)); });

}  // namespace
}  // namespace plume
