// Spawning is a pure function of (seed, serial, draw): the same particles however the
// spawns are split into calls, every column written, lifetimes and sizes in their ranges.
#include "emitters/emitter.hpp"

#include <gtest/gtest.h>

namespace plume {
namespace {

constexpr ColumnGroup kAll = ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size;

Emitter test_emitter() {
  Emitter e;
  e.shape = SphereShape{0.5f};
  e.rate = 100.0;
  e.velocity = VelocityCone{{0.0f, 1.0f, 0.0f}, 30.0f, {1.0f, 2.0f}, 0.5f};
  e.attributes = SpawnAttributes{{0.5f, 1.5f}, {0.2f, 0.2f, 0.2f}, {0.8f, 0.8f, 0.8f}, 0.7f, {0.1f, 0.3f}, 2.0f};
  return e;
}

TEST(Emitter, SpawnsTheSameParticlesHoweverTheCallsAreSplit) {
  const Emitter e = test_emitter();
  const EmitterPlacement where{{1.0f, 2.0f, 3.0f}, {2.0f, 0.0f, 0.0f}};
  ParticlePool whole({100, kAll}), split({100, kAll});
  EXPECT_EQ(spawn_particles(e, whole, 60, where, 42), 60u);
  for (int n : {1, 20, 39}) spawn_particles(e, split, static_cast<std::uint64_t>(n), where, 42);
  for (std::size_t a = 0; a < kAttributeCount; ++a) {
    for (std::size_t i = 0; i < 60; ++i) {
      ASSERT_EQ(whole.column(static_cast<Attribute>(a))[i], split.column(static_cast<Attribute>(a))[i]) << a << " " << i;
    }
  }
  ParticlePool other_seed({100, kAll});
  spawn_particles(e, other_seed, 60, where, 43);
  EXPECT_NE(other_seed.column(Attribute::px)[0], whole.column(Attribute::px)[0]);
}

TEST(Emitter, AttributesKeepToTheirRanges) {
  const Emitter e = test_emitter();
  const EmitterPlacement where{{1.0f, 2.0f, 3.0f}, {2.0f, 0.0f, 0.0f}};
  ParticlePool pool({1000, kAll});
  spawn_particles(e, pool, 1000, where, 7);
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    const Vec3f x(pool.column(Attribute::px)[i], pool.column(Attribute::py)[i], pool.column(Attribute::pz)[i]);
    ASSERT_LE((x - where.origin).norm(), 0.5f + 1e-5f);
    const Vec3f v(pool.column(Attribute::vx)[i], pool.column(Attribute::vy)[i], pool.column(Attribute::vz)[i]);
    const float speed = (v - 0.5f * where.velocity).norm();  // less the inherited share
    ASSERT_GE(speed, 1.0f - 1e-5f);
    ASSERT_LE(speed, 2.0f + 1e-5f);
    ASSERT_GE(pool.column(Attribute::lifetime)[i], 0.5f);
    ASSERT_LT(pool.column(Attribute::lifetime)[i], 1.5f);
    ASSERT_EQ(pool.column(Attribute::age)[i], 0.0f);
    ASSERT_GE(pool.column(Attribute::size)[i], 0.1f);
    ASSERT_LT(pool.column(Attribute::size)[i], 0.3f);
    const float grey = pool.column(Attribute::red)[i];
    ASSERT_GE(grey, 0.2f);
    ASSERT_LE(grey, 0.8f);
    ASSERT_EQ(pool.column(Attribute::green)[i], grey);  // one draw for the whole colour
    ASSERT_EQ(pool.column(Attribute::alpha)[i], 0.7f);
    ASSERT_EQ(pool.column(Attribute::inverse_mass)[i], 0.5f);
  }
}

TEST(Emitter, AFullPoolTakesWhatFitsAndCountsTheRest) {
  ParticlePool pool({10, kAll});
  EXPECT_EQ(spawn_particles(test_emitter(), pool, 7, {}, 1), 7u);
  EXPECT_EQ(spawn_particles(test_emitter(), pool, 7, {}, 1), 3u);
  EXPECT_EQ(pool.alive(), 10u);
  EXPECT_EQ(pool.overflowed(), 4u);
}

TEST(Emitter, ScheduleCombinesRateAndBursts) {
  Emitter e = test_emitter();
  e.rate = 16.0;
  e.bursts = {{0.25, 5}};
  EmissionSchedule schedule(e);
  std::uint64_t total = 0;
  constexpr double kStep = 1.0 / 64.0;  // binary fractions: rate x time is exact
  for (int i = 0; i < 64; ++i) total += schedule.due(e, i * kStep, kStep);
  EXPECT_EQ(total, 21u);
}

}  // namespace
}  // namespace plume
