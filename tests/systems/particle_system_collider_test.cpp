// Colliders inside the particle system's chunked step: no tunnelling at any integrator,
// drains in pools without life, and bit-identical results at any thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <string>

#include "core/pool_hash.hpp"
#include "tests/systems/w1_fixture.hpp"

namespace plume {
namespace {

tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

TEST(ParticleSystemColliders, ThousandMetrePerSecondParticlesNeverPassAThinSlabOrACapsuleAtAnyIntegrator) {
  for (const Integrator method : kAllIntegrators) {
    ParticleModel model;
    model.forces = {Gravity{{0.0f, -9.81f, 0.0f}}};
    Collider slab;
    slab.shape = SolidBox{{0, 0, 0}, {5, 0.01f, 5}};
    Collider rod;
    rod.shape = SolidCapsule{{-5, 1, 0}, {5, 1, 0}, 0.01f};
    model.colliders = ColliderSet({slab, rod});
    ParticleSystem system({64, {}}, std::move(model));
    const SpawnRange range = system.pool().spawn(64);
    ParticlePool& pool = system.pool();
    for (std::size_t i = 0; i < range.count; ++i) {
      const bool down = i % 2 == 0;
      pool.column(Attribute::px)[i] = -4.0f + 0.125f * static_cast<float>(i);
      pool.column(Attribute::py)[i] = 0.5f;
      pool.column(Attribute::pz)[i] = down ? 0.05f * static_cast<float>(i % 7) : 0.0f;
      pool.column(Attribute::vy)[i] = down ? -1000.0f : 1000.0f;
      pool.column(Attribute::inverse_mass)[i] = 1.0f;
    }
    for (int s = 0; s < 10; ++s) {
      system.step(method, 1.0 / 240.0);
      for (std::size_t i = 0; i < 64; ++i) {
        const float y = pool.column(Attribute::py)[i];
        ASSERT_GE(y, 0.01f - 1e-5f) << name(method) << ": through the slab, particle " << i;
        if (i % 2 == 1) {
          ASSERT_LE(y, 0.99f + 1e-5f) << name(method) << ": through the capsule, particle " << i;
        }
      }
    }
  }
}

TEST(ParticleSystemColliders, ADrainRemovesParticlesFromAPoolWithoutLife) {
  ParticleSystem system = testing::w1_system(2000);
  Collider drain;
  drain.shape = SolidBox{{0, 0, 0}, {20, 0.5f, 100}};
  drain.kill = true;
  system.colliders().add(drain);
  // Three seconds: every particle has come down by then.
  for (int s = 0; s < 720; ++s) system.step(Integrator::symplectic_euler, testing::kW1Step);
  const ParticlePool& pool = system.pool();
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    const float x = pool.column(Attribute::px)[i], y = pool.column(Attribute::py)[i];
    EXPECT_TRUE(std::abs(x) >= 20.0f || y >= 0.5f) << "a survivor inside the drain at " << x << ", " << y;
  }
  // The block spans x = -50 ... 49.9 and drifts by at most 3 m/s: about 40% of it lands on the drain.
  EXPECT_GT(pool.alive(), 2000u - 900u);
  EXPECT_LT(pool.alive(), 2000u - 700u);
}

// A level set of a 1 m sphere, sampled at 10 cm, turning about y at 2 rad/s.
Collider spinning_level_set_rock() {
  auto lattice = std::make_shared<LevelSetLattice>();
  lattice->lower = Vec3f::Constant(-1.3f);
  lattice->voxel = 0.1f;
  lattice->counts = {27, 27, 27};
  for (std::size_t k = 0; k < 27; ++k) {
    for (std::size_t j = 0; j < 27; ++j) {
      for (std::size_t i = 0; i < 27; ++i) {
        const Vec3f x = lattice->lower + 0.1f * Vec3f(static_cast<float>(i), static_cast<float>(j), static_cast<float>(k));
        lattice->samples.push_back(std::clamp(x.norm() - 1.0f, -0.3f, 0.3f));
      }
    }
  }
  LevelSet shape = LevelSet::at_rest(lattice);
  shape.centre = {-20.0f, 0.6f, -49.5f};
  Collider rock;
  rock.shape = shape;
  rock.friction = 0.2f;
  rock.angular_velocity = {0.0f, 2.0f, 0.0f};
  return rock;
}

// W1's block under rocks, a roof, a terrain, a moving paddle and a spinning level set.
ParticleSystem rocky_w1(std::size_t n) {
  ParticleSystem system = testing::w1_system(n);
  ColliderSet& set = system.colliders();
  for (int i = 0; i < 8; ++i) {
    Collider rock;
    rock.shape = SolidSphere{{-45.0f + 12.0f * static_cast<float>(i), 0.5f, -49.5f}, 0.8f};
    rock.friction = 0.3f;
    set.add(rock);
    Collider roof;
    roof.shape = SolidBox{{-39.0f + 12.0f * static_cast<float>(i), 2.0f, -49.5f}, {2, 0.1f, 1},
                          Eigen::AngleAxisf(0.3f, Vec3f::UnitZ()).toRotationMatrix()};
    roof.restitution = 0.2f;
    roof.friction = 0.6f;
    set.add(roof);
  }
  Collider paddle;
  paddle.shape = SolidCapsule{{-50, 0.5f, -49.5f}, {-50, 0.5f, -50}, 0.3f};
  paddle.velocity = {10, 0, 0};
  paddle.angular_velocity = {0, 3, 0};
  set.add(paddle);
  HeightField terrain;
  terrain.origin = {-50, -0.5f, -51};
  terrain.size_x = 100;
  terrain.size_z = 2;
  terrain.height = 1;
  terrain.columns = 33;
  terrain.rows = 3;
  auto grey = std::make_shared<std::vector<float>>();
  for (std::size_t k = 0; k < 99; ++k) grey->push_back(0.5f + 0.5f * std::sin(0.7f * static_cast<float>(k)));
  terrain.grey = grey;
  Collider ground;
  ground.shape.emplace<HeightField>(std::move(terrain));
  set.add(ground);
  set.add(spinning_level_set_rock());
  return system;
}

std::string rocky_hash(int threads) {
  ParticleSystem system = rocky_w1(4000);
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (int s = 0; s < 120; ++s) system.step(Integrator::symplectic_euler, testing::kW1Step);
  });
  StateHash hash;
  hash_pool(system.pool(), hash);
  return hash.hex();
}

TEST(ParticleSystemColliders, CollisionsAreBitIdenticalAtOneTwoAndSevenThreads) {
  const std::string serial = rocky_hash(1);
  EXPECT_EQ(rocky_hash(2), serial);
  EXPECT_EQ(rocky_hash(7), serial);
}

}  // namespace
}  // namespace plume
