// Impacts on colliders and planes reported by the chunked step: where, along which normal and
// how hard particles hit against the analytic fall, the per-step budget and drop count, the
// reactions (kill, stick), and the same events at any thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <map>
#include <vector>

#include "tests/systems/w1_fixture.hpp"

namespace plume {
namespace {

tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

constexpr float kG = 9.81f;
constexpr double kStep = 1.0 / 1000.0;

// Particles on a 5 x 5 grid, 0.3 m apart, dropped from rest from heights 1 + 0.05 i m
// above the top of a unit sphere at the origin; no bounce, so each hits it once.
ParticleSystem drop_on_sphere() {
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -kG, 0.0f}}};
  Collider sphere;
  sphere.shape = SolidSphere{{0, 0, 0}, 1.0f};
  sphere.restitution = 0.0f;
  model.colliders = ColliderSet({sphere});
  ParticleSystem system({25, {}}, std::move(model));
  const SpawnRange range = system.pool().spawn(25);
  ParticlePool& pool = system.pool();
  for (std::size_t i = 0; i < range.count; ++i) {
    pool.column(Attribute::px)[i] = 0.3f * (static_cast<float>(i % 5) - 2.0f);
    pool.column(Attribute::py)[i] = 2.0f + 0.05f * static_cast<float>(i);
    pool.column(Attribute::pz)[i] = 0.3f * (static_cast<float>(i / 5) - 2.0f);
    pool.column(Attribute::inverse_mass)[i] = 1.0f;
  }
  return system;
}

TEST(ParticleSystemContactEvents, ParticlesDroppedOnASphereHitWhereAndAsHardAsTheFallPredicts) {
  ParticleSystem system = drop_on_sphere();
  system.keep_contacts(64);
  std::map<std::uint64_t, ContactEvent> first_hit;
  std::size_t events = 0;
  for (int s = 0; s < 1200; ++s) {
    system.step(Integrator::symplectic_euler, kStep);
    EXPECT_EQ(system.contacts_dropped(), 0u);
    for (const ContactEvent& e : system.contacts()) {
      ++events;
      first_hit.emplace(e.serial, e);
    }
  }
  // One impact each: sliding off afterwards is resting contact, not news.
  EXPECT_EQ(events, 25u);
  ASSERT_EQ(first_hit.size(), 25u);
  for (const auto& [serial, e] : first_hit) {
    const std::size_t i = static_cast<std::size_t>(serial);
    const float x = 0.3f * (static_cast<float>(i % 5) - 2.0f), z = 0.3f * (static_cast<float>(i / 5) - 2.0f);
    // A vertical fall meets the sphere at y = sqrt(1 - x^2 - z^2), normal (x, y, z) / 1: where
    // the step crossed the surface, or where it ended within epsilon (1 mm) of it.
    const float y = std::sqrt(1.0f - x * x - z * z);
    EXPECT_NEAR(e.position.x(), x, 1e-5f) << "particle " << i;
    EXPECT_NEAR(e.position.z(), z, 1e-5f) << "particle " << i;
    EXPECT_GE(e.position.norm(), 1.0f - 1e-5f) << "particle " << i;
    EXPECT_LE(e.position.norm(), 1.0f + 1e-3f + 1e-5f) << "particle " << i;
    EXPECT_GT(e.normal.dot(Vec3f(x, y, z)), 1.0f - 1e-5f) << "particle " << i;
    EXPECT_EQ(e.collider, 0u);
    // Speed of impact: |V_N| = sqrt(2 g h) n_y after a fall of h; the step's end velocity
    // runs ahead of the contact by at most g dt.
    const float h = 2.0f + 0.05f * static_cast<float>(i) - y;
    const float expected = std::sqrt(2.0f * kG * h) * y;
    EXPECT_NEAR(e.speed, expected, kG * static_cast<float>(kStep) * y + 1e-3f) << "particle " << i;
  }
}

// n particles in a row over a flat box, all at one height: they hit it in the same step.
ParticleSystem rain_on_a_slab(std::size_t n) {
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -kG, 0.0f}}};
  Collider slab;
  slab.shape = SolidBox{{0, 0, 0}, {1000, 0.1f, 1000}};
  model.colliders = ColliderSet({slab});
  ParticleSystem system({n, {}}, std::move(model));
  system.pool().spawn(n);
  ParticlePool& pool = system.pool();
  for (std::size_t i = 0; i < n; ++i) {
    pool.column(Attribute::px)[i] = -900.0f + 0.5f * static_cast<float>(i % 3000);
    pool.column(Attribute::py)[i] = 0.15f;
    pool.column(Attribute::pz)[i] = 0.5f * static_cast<float>(i / 3000);
    pool.column(Attribute::vy)[i] = -2.0f;
    pool.column(Attribute::inverse_mass)[i] = 1.0f;
  }
  return system;
}

// The first step in which anything hits: its events, and the drop count.
struct StepEvents {
  std::vector<ContactEvent> events;
  std::uint64_t dropped = 0;
};

StepEvents first_impacts(std::size_t n, std::size_t budget, int threads) {
  ParticleSystem system = rain_on_a_slab(n);
  system.keep_contacts(budget);
  StepEvents result;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (int s = 0; s < 100 && result.events.empty(); ++s) {
      system.step(Integrator::symplectic_euler, 1.0 / 240.0);
      result.events.assign(system.contacts().begin(), system.contacts().end());
      result.dropped = system.contacts_dropped();
    }
  });
  return result;
}

TEST(ParticleSystemContactEvents, AStepKeepsItsFirstBudgetImpactsInPoolOrderAndCountsTheRest) {
  // 5000 particles: five chunks, so the budget cuts across the chunks the workers share.
  const StepEvents step = first_impacts(5000, 1500, 7);
  ASSERT_EQ(step.events.size(), 1500u);
  EXPECT_EQ(step.dropped, 3500u);
  for (std::size_t k = 0; k < step.events.size(); ++k) {
    EXPECT_EQ(step.events[k].particle, k);
    EXPECT_EQ(step.events[k].serial, k);
    EXPECT_NEAR(step.events[k].position.y(), 0.1f, 1e-5f);
    EXPECT_NEAR(step.events[k].normal.y(), 1.0f, 1e-6f);
  }
  const StepEvents all = first_impacts(5000, 6000, 2);
  EXPECT_EQ(all.events.size(), 5000u);
  EXPECT_EQ(all.dropped, 0u);
}

bool same(const StepEvents& a, const StepEvents& b) {
  if (a.dropped != b.dropped || a.events.size() != b.events.size()) return false;
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    const ContactEvent &x = a.events[k], &y = b.events[k];
    if (x.particle != y.particle || x.collider != y.collider || x.serial != y.serial || x.speed != y.speed ||
        x.position != y.position || x.normal != y.normal) {
      return false;
    }
  }
  return true;
}

// W1 rain on a row of spheres, with a budget most steps overrun: every step's events.
std::vector<StepEvents> rain_on_rocks(int threads) {
  ParticleSystem system = testing::w1_system(6000);
  for (int i = 0; i < 16; ++i) {
    Collider rock;
    rock.shape = SolidSphere{{-45.0f + 6.0f * static_cast<float>(i), 0.5f, -49.0f}, 1.0f};
    system.colliders().add(rock);
  }
  system.keep_contacts(2);
  std::vector<StepEvents> steps;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    for (int s = 0; s < 100; ++s) {
      system.step(Integrator::symplectic_euler, testing::kW1Step);
      steps.push_back({{system.contacts().begin(), system.contacts().end()}, system.contacts_dropped()});
    }
  });
  return steps;
}

TEST(ParticleSystemContactEvents, EventsAreIdenticalAtOneTwoAndSevenThreads) {
  const std::vector<StepEvents> serial = rain_on_rocks(1);
  std::uint64_t dropped = 0;
  std::size_t kept = 0;
  for (const StepEvents& s : serial) {
    dropped += s.dropped;
    kept += s.events.size();
  }
  ASSERT_GT(kept, 100u);
  ASSERT_GT(dropped, 20u);  // the budget is overrun: the heap path is exercised
  for (const int threads : {2, 7}) {
    const std::vector<StepEvents> parallel = rain_on_rocks(threads);
    ASSERT_EQ(parallel.size(), serial.size());
    for (std::size_t s = 0; s < serial.size(); ++s) EXPECT_TRUE(same(parallel[s], serial[s])) << threads << " threads, step " << s;
  }
}

TEST(ParticleSystemContactEvents, ImpactsKillOrStickFasterThanTheMinimumSpeed) {
  for (const bool kill : {true, false}) {
    ParticleSystem system = rain_on_a_slab(10);
    // Half hit at 2.2 m/s, half at 1.1 (from 2 and 0.5 m/s, 5 cm up): only the fast ones react.
    for (std::size_t i = 0; i < 10; i += 2) system.pool().column(Attribute::vy)[i] = -0.5f;
    system.keep_contacts(0, ContactReaction{1.5f, kill, !kill});
    for (int s = 0; s < 240; ++s) system.step(Integrator::symplectic_euler, 1.0 / 240.0);
    const ParticlePool& pool = system.pool();
    if (kill) {
      EXPECT_EQ(pool.alive(), 5u);
      for (std::size_t i = 0; i < pool.alive(); ++i) EXPECT_EQ(pool.serial()[i] % 2, 0u);
      continue;
    }
    ASSERT_EQ(pool.alive(), 10u);
    for (std::size_t i = 1; i < 10; i += 2) {
      // Stuck on the slab's top where it landed, for good.
      EXPECT_EQ(pool.column(Attribute::vy)[i], 0.0f);
      EXPECT_EQ(pool.column(Attribute::inverse_mass)[i], 0.0f);
      EXPECT_NEAR(pool.column(Attribute::py)[i], 0.1f, 1e-5f);
    }
    for (std::size_t i = 0; i < 10; i += 2) EXPECT_EQ(pool.column(Attribute::inverse_mass)[i], 1.0f);
  }
}

// Particles dropped from rest from heights 0.5 + 0.1 i m onto the plane through the origin
// with normal n (no bounce), above a unit sphere off to the side at x = 100 (collider 0, so
// that the plane is the events' collider 1), at x = 0.2 i.
ParticleSystem drop_on_plane(const Vec3f& n, std::size_t count) {
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -kG, 0.0f}}};
  Plane ground;
  ground.normal = n;
  ground.restitution = 0.0f;
  model.planes = {ground};
  Collider far;
  far.shape = SolidSphere{{100, 0, 0}, 1.0f};
  model.colliders = ColliderSet({far});
  ParticleSystem system({count, {}}, std::move(model));
  system.pool().spawn(count);
  ParticlePool& pool = system.pool();
  for (std::size_t i = 0; i < count; ++i) {
    pool.column(Attribute::px)[i] = 0.2f * static_cast<float>(i);
    pool.column(Attribute::py)[i] = 0.5f + 0.1f * static_cast<float>(i);
    pool.column(Attribute::inverse_mass)[i] = 1.0f;
  }
  return system;
}

TEST(ParticleSystemContactEvents, ParticlesDroppedOnAPlaneHitAtTheirFootAsHardAsTheFallPredicts) {
  // Level, and tilted by 30 degrees about z.
  for (const Vec3f& n : {Vec3f(0, 1, 0), Vec3f(-0.5f, std::sqrt(0.75f), 0)}) {
    ParticleSystem system = drop_on_plane(n, 8);
    system.keep_contacts(64);
    std::map<std::uint64_t, ContactEvent> hits;
    std::size_t events = 0;
    for (int s = 0; s < 1000; ++s) {
      system.step(Integrator::symplectic_euler, kStep);
      for (const ContactEvent& e : system.contacts()) {
        ++events;
        hits.emplace(e.serial, e);
      }
    }
    // One each: after it, the particle rests (or slides) on the plane, which is not news.
    EXPECT_EQ(events, 8u);
    ASSERT_EQ(hits.size(), 8u);
    for (const auto& [serial, e] : hits) {
      const float x = 0.2f * static_cast<float>(serial);
      // A vertical fall meets the plane n . X = 0 at y = -n_x x / n_y.
      const float y = -n.x() * x / n.y();
      EXPECT_EQ(e.collider, 1u) << "the plane comes after the one collider";
      EXPECT_NEAR(e.normal.dot(n), 1.0f, 1e-6f);
      EXPECT_NEAR(e.position.dot(n), 0.0f, 1e-5f) << "on the plane";
      EXPECT_NEAR(e.position.x(), x, 2e-3f) << "at the particle's foot, at most epsilon along n from it";
      EXPECT_NEAR(e.position.y(), y, 2e-3f);
      // |V_N| = sqrt(2 g h) n_y, the step's end velocity at most g dt ahead.
      const float h = 0.5f + 0.1f * static_cast<float>(serial) - y;
      EXPECT_NEAR(e.speed, std::sqrt(2.0f * kG * h) * n.y(), kG * static_cast<float>(kStep) + 1e-3f) << serial;
    }
  }
}

TEST(ParticleSystemContactEvents, PlaneImpactsKillOrStickAsColliderImpactsDo) {
  for (const bool kill : {true, false}) {
    ParticleSystem system = drop_on_plane({0, 1, 0}, 8);
    system.keep_contacts(0, ContactReaction{0.0f, kill, !kill});
    for (int s = 0; s < 1000; ++s) system.step(Integrator::symplectic_euler, kStep);
    const ParticlePool& pool = system.pool();
    if (kill) {
      EXPECT_EQ(pool.alive(), 0u);
      continue;
    }
    ASSERT_EQ(pool.alive(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
      // Stuck on the plane where it landed, for good.
      EXPECT_NEAR(pool.column(Attribute::px)[i], 0.2f * static_cast<float>(i), 1e-6f);
      EXPECT_NEAR(pool.column(Attribute::py)[i], 0.0f, 1e-6f);
      EXPECT_EQ(pool.column(Attribute::vy)[i], 0.0f);
      EXPECT_EQ(pool.column(Attribute::inverse_mass)[i], 0.0f);
    }
  }
}

}  // namespace
}  // namespace plume
