// Particles at rest (systems/particle_rest.hpp): particles lying still on a rough plane or a
// rough collider skip the fields and the integrator between checks. Where friction holds them
// at every check the state is bit for bit that of a run in which every particle steps, also
// with a collider sweeping through them; where a gust slides them, they start at most check_every - 1 steps
// late, and lie at most that many steps' travel behind.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/pool_hash.hpp"
#include "systems/particle_system.hpp"
#include "tests/core/colliders/height_field_grid.hpp"

namespace plume {
namespace {

tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

constexpr double kStep = 1.0 / 240.0;
constexpr std::uint32_t kCheck = 8;

// 4096 flakes on a 64 x 64 lattice 0.1 m apart, falling from `height` to 4 x `height` onto
// a rough ground (friction mu) under gravity, a wind w (1 + A sin 2 pi f t) carried by drag
// coefficient 8, and, with `eddies`, curl noise of 1.2 m/s^2 (the snow preset's).
ParticleSystem flakes(float height, float mu, const Vec3f& wind, float gust, float gust_frequency, bool eddies,
                      std::uint32_t check_every) {
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -9.81f, 0.0f}}, Wind{wind, 8.0f, gust, gust_frequency}};
  if (eddies) model.forces.push_back(CurlNoise{1.2f, 2.0f, wind, 5});
  Plane ground;
  ground.restitution = 0.0f;
  ground.friction = mu;
  model.planes = {ground};
  model.rest_check_every = check_every;
  ParticleSystem system({4096, {}}, std::move(model));
  system.pool().spawn(4096);
  ParticlePool& pool = system.pool();
  for (std::size_t i = 0; i < 4096; ++i) {
    pool.column(Attribute::px)[i] = 0.1f * static_cast<float>(i % 64);
    pool.column(Attribute::py)[i] = height * (1.0f + 3.0f * static_cast<float>((i * 37) % 101) / 100.0f);
    pool.column(Attribute::pz)[i] = 0.1f * static_cast<float>(i / 64);
    pool.column(Attribute::inverse_mass)[i] = 1.0f;
  }
  return system;
}

std::uint64_t hash_of(const ParticleSystem& system) {
  StateHash hash;
  hash_pool(system.pool(), hash);
  return hash.value();
}

TEST(ParticleRest, SnowHeldByFrictionRestsAndEndsBitForBitAsIfEveryFlakeStepped) {
  // The snow preset's ground (mu 4) under its breeze with gusts and eddies: friction holds
  // every flake that has landed, so resting changes nothing but the work.
  for (const int threads : {1, 2, 7}) {
    ParticleSystem stepping = flakes(0.2f, 4.0f, {0.5f, 0.0f, 0.2f}, 0.5f, 0.2f, true, 0);
    ParticleSystem resting = flakes(0.2f, 4.0f, {0.5f, 0.0f, 0.2f}, 0.5f, 0.2f, true, kCheck);
    tbb::task_arena arena(threads);
    arena.execute([&] {
      for (int s = 0; s < 720; ++s) {
        stepping.step(Integrator::symplectic_euler, kStep);
        resting.step(Integrator::symplectic_euler, kStep);
      }
    });
    EXPECT_EQ(hash_of(resting), hash_of(stepping)) << threads << " threads";
    EXPECT_EQ(stepping.rested_particle_steps(), 0u);
    // Landed within a second, the flakes rest about seven steps in eight of the last two.
    EXPECT_GT(resting.rested_particle_steps(), 4096u * 400u) << threads << " threads";
  }
}

TEST(ParticleRest, AColliderSweepingThroughRestingFlakesMeetsThemAsIfTheyAllStepped) {
  // A paddle 0.6 m tall sweeps across the landed flakes at 2 m/s from 0.5 s on: those inside
  // its swept bounds are awake, the rest rest, and the state is the never-resting run's.
  const auto with_paddle = [](std::uint32_t check_every) {
    ParticleSystem system = flakes(0.2f, 4.0f, {0.5f, 0.0f, 0.2f}, 0.5f, 0.2f, true, check_every);
    Collider paddle;
    paddle.shape = SolidBox{{-2.0f, 0.3f, 3.2f}, {0.2f, 0.3f, 4.0f}, Eigen::Matrix3f::Identity()};
    paddle.velocity = {2.0f, 0.0f, 0.0f};
    paddle.restitution = 0.3f;
    system.colliders().add(paddle);
    return system;
  };
  ParticleSystem stepping = with_paddle(0);
  ParticleSystem resting = with_paddle(kCheck);
  tbb::task_arena arena(2);
  arena.execute([&] {
    for (int s = 0; s < 960; ++s) {
      stepping.step(Integrator::symplectic_euler, kStep);
      resting.step(Integrator::symplectic_euler, kStep);
    }
  });
  EXPECT_EQ(hash_of(resting), hash_of(stepping));
  EXPECT_GT(resting.rested_particle_steps(), 4096u * 400u);
  // The paddle went through them: flakes were pushed beyond the lattice's far edge, x = 6.3.
  const ParticlePool& pool = stepping.pool();
  EXPECT_GT(*std::max_element(pool.column(Attribute::px), pool.column(Attribute::px) + pool.alive()), 6.5f);
}

// The flakes over a rough terrain (a height field with a bump under them), a rough rock and a
// rough roof, in still air with eddies; the ground plane beneath is smooth, so only the
// colliders can hold them. The eddies do not drift, so a flake held once is held for good.
ParticleSystem on_colliders(float roof_friction, std::uint32_t check_every) {
  ParticleSystem system = flakes(0.5f, 0.0f, {0.0f, 0.0f, 0.0f}, 0.0f, 0.0f, true, check_every);
  Collider terrain;
  terrain.shape = test::square_height_field({-1.0f, 0.05f, -1.0f}, 8.5f, 0.3f, 17, [](std::size_t i, std::size_t j) {
    const float u = static_cast<float>(i) / 16.0f - 0.5f, v = static_cast<float>(j) / 16.0f - 0.5f;
    return std::exp(-8.0f * (u * u + v * v));
  });
  terrain.restitution = 0.0f;
  terrain.friction = 4.0f;
  Collider rock;
  rock.shape = SolidSphere{{1.5f, 0.3f, 1.5f}, 0.5f};
  rock.restitution = 0.0f;
  rock.friction = 4.0f;
  Collider roof;
  roof.shape = SolidBox{{4.5f, 1.0f, 4.5f}, {1.0f, 0.05f, 1.0f}, Eigen::Matrix3f::Identity()};
  roof.restitution = 0.0f;
  roof.friction = roof_friction;
  system.colliders().add(terrain);
  system.colliders().add(rock);
  system.colliders().add(roof);
  return system;
}

TEST(ParticleRest, SnowHeldOnRoughCollidersRestsAndEndsBitForBitAsIfEveryFlakeStepped) {
  // Snow landing on the terrain, the rock and the roof: friction holds every flake that has
  // landed where it can (not on the rock's steep sides), so resting changes nothing but the
  // work, at any thread count. With a smooth roof the flakes on it are stirred and stay awake.
  for (const float roof_friction : {4.0f, 0.0f}) {
    for (const int threads : roof_friction > 0.0f ? std::vector<int>{1, 2, 7} : std::vector<int>{2}) {
      ParticleSystem stepping = on_colliders(roof_friction, 0);
      ParticleSystem resting = on_colliders(roof_friction, kCheck);
      tbb::task_arena arena(threads);
      arena.execute([&] {
        for (int s = 0; s < 480; ++s) {
          stepping.step(Integrator::symplectic_euler, kStep);
          resting.step(Integrator::symplectic_euler, kStep);
        }
      });
      EXPECT_EQ(hash_of(resting), hash_of(stepping)) << threads << " threads, roof friction " << roof_friction;
      // Landed within 0.65 s, and settled after, the flakes rest on the colliders (the ground
      // holds none) for more than 150 of the 480 steps on average.
      EXPECT_GT(resting.rested_particle_steps(), 4096u * 150u) << threads << " threads";
    }
  }
}

TEST(ParticleRest, ARoofTurnedInPlaceUnderRestingFlakesMeetsThemAsIfTheyAllStepped) {
  // Flakes settle on a rough roof and the rough ground; then the roof is turned a quarter
  // about x in place (no centre moves): it stands as a wall, the flakes on it fall, and those
  // it now cuts through are pushed out, the same as when every flake steps. What was kept of
  // the roof's hold for resting flakes is not used after the turn. (The roof's edges and
  // faces lie between the flakes' lines: a flake that lands on an edge slides off it, and
  // when it lies still there first, it slides at its tile's next check, late, as under a
  // gust.)
  const auto with_roof = [](std::uint32_t check_every) {
    ParticleSystem system = flakes(0.5f, 4.0f, {0.0f, 0.0f, 0.0f}, 0.0f, 0.0f, false, check_every);
    Collider roof;
    roof.shape = SolidBox{{3.25f, 0.3f, 3.25f}, {1.975f, 0.03f, 1.975f}, Eigen::Matrix3f::Identity()};
    roof.restitution = 0.0f;
    roof.friction = 4.0f;
    system.colliders().add(roof);
    return system;
  };
  ParticleSystem stepping = with_roof(0);
  ParticleSystem resting = with_roof(kCheck);
  const Eigen::Matrix3f quarter = Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Vec3f::UnitX()).toRotationMatrix();
  for (int s = 0; s < 720; ++s) {
    if (s == 480) {
      for (ParticleSystem* system : {&stepping, &resting}) {
        system->colliders().place(0, {3.25f, 0.3f, 3.25f}, quarter, Vec3f::Zero());
      }
    }
    stepping.step(Integrator::symplectic_euler, kStep);
    resting.step(Integrator::symplectic_euler, kStep);
    // Step by step from the turn on: the flakes that fall off land where they would at any
    // time, so only the steps between show one that fell late.
    if (s >= 480 && hash_of(resting) != hash_of(stepping)) {
      ADD_FAILURE() << "the runs part at step " << s;
      break;
    }
  }
  EXPECT_EQ(hash_of(resting), hash_of(stepping));
  EXPECT_GT(resting.rested_particle_steps(), 4096u * 300u);
  // No flake is left at the roof's old top, 0.33 m up, over what was the roof.
  const ParticlePool& pool = resting.pool();
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    const float x = pool.column(Attribute::px)[i], y = pool.column(Attribute::py)[i];
    const float z = pool.column(Attribute::pz)[i];
    const bool over_old_roof = std::abs(x - 3.25f) < 1.9f && std::abs(z - 3.25f) > 0.2f && std::abs(z - 3.25f) < 1.9f;
    EXPECT_FALSE(over_old_roof && y > 0.3f) << "flake " << i << " still at " << y << " m";
  }
}

TEST(ParticleRest, AStillParticleOnADrainOrInsideAColliderIsNotHeld) {
  Collider drain;
  drain.shape = SolidSphere{{0.0f, 0.0f, 0.0f}, 1.0f};
  drain.kill = true;
  drain.friction = 1.0f;
  Collider rock;
  rock.shape = SolidSphere{{5.0f, 0.0f, 0.0f}, 1.0f};
  rock.friction = 1.0f;
  Collider ice;
  ice.shape = SolidSphere{{10.0f, 0.0f, 0.0f}, 1.0f};
  ColliderSet set;
  set.add(drain);
  set.add(rock);
  set.add(ice);
  set.advance(static_cast<float>(kStep));
  EXPECT_EQ(set.hold_at({0.0f, 1.0f, 0.0f}), ColliderSet::Hold::stirred) << "on the drain";
  EXPECT_EQ(set.hold_at({5.0f, 1.0f, 0.0f}), ColliderSet::Hold::held) << "on top of the rough rock";
  EXPECT_EQ(set.hold_at({5.0f, 0.5f, 0.0f}), ColliderSet::Hold::stirred) << "inside the rock";
  EXPECT_EQ(set.hold_at({5.75f, 0.75f, 0.0f}), ColliderSet::Hold::none) << "beside the rock, off its surface";
  EXPECT_EQ(set.hold_at({10.0f, 1.0f, 0.0f}), ColliderSet::Hold::stirred) << "on the smooth sphere";
  EXPECT_EQ(set.hold_at({20.0f, 0.0f, 0.0f}), ColliderSet::Hold::none) << "far from all";
  set.place(1, {5.0f, 0.1f, 0.0f}, Eigen::Matrix3f::Identity(), Vec3f::Zero());
  set.advance(static_cast<float>(kStep));
  EXPECT_EQ(set.hold_at({5.0f, 1.1f, 0.0f}), ColliderSet::Hold::stirred) << "on the rock as it is moved";
  set.advance(static_cast<float>(kStep));
  EXPECT_EQ(set.hold_at({5.0f, 1.1f, 0.0f}), ColliderSet::Hold::held) << "once it stands still again";
}

TEST(ParticleRest, AGustThatSlidesTheFlakesWakesThemAtMostCheckEveryStepsLate) {
  // Dropped from 1 to 4 mm onto ground with friction 0.5, which holds up to 4.9 m/s^2 along
  // it. The wind's pull, 8 x 0.4 m/s (1 + sin(pi t / 2)), passes that from 0.36 s to 1.64 s:
  // the flakes, landed and still well before, slide, and friction stops them again after.
  ParticleSystem stepping = flakes(0.001f, 0.5f, {0.4f, 0.0f, 0.0f}, 1.0f, 0.25f, false, 0);
  ParticleSystem resting = flakes(0.001f, 0.5f, {0.4f, 0.0f, 0.0f}, 1.0f, 0.25f, false, kCheck);
  float fastest = 0.0f, furthest_apart = 0.0f, slid = 0.0f;
  for (int s = 0; s < 480; ++s) {
    stepping.step(Integrator::symplectic_euler, kStep);
    resting.step(Integrator::symplectic_euler, kStep);
    const ParticlePool &a = stepping.pool(), &b = resting.pool();
    for (std::size_t i = 0; i < a.alive(); ++i) {
      fastest = std::max(fastest, std::abs(a.column(Attribute::vx)[i]));
      furthest_apart = std::max(furthest_apart, std::abs(a.column(Attribute::px)[i] - b.column(Attribute::px)[i]));
      slid = std::max(slid, a.column(Attribute::px)[i] - 0.1f * static_cast<float>(i % 64));
    }
  }
  EXPECT_GT(slid, 0.05f) << "the gust slid the flakes";
  EXPECT_GT(resting.rested_particle_steps(), 4096u * 100u) << "and they rested before and after it";
  // A late start of at most kCheck - 1 steps leaves a flake at most that many steps' travel
  // behind, at the fastest it slides.
  EXPECT_GT(furthest_apart, 0.0f) << "resting made the start late";
  EXPECT_LE(furthest_apart, static_cast<float>(kCheck - 1) * static_cast<float>(kStep) * fastest * 1.01f);
}

}  // namespace
}  // namespace plume
