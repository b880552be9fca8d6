#include "core/particle_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <set>
#include <vector>

#include "core/random.hpp"

namespace plume {
namespace {

// Fills the pool and tags every particle's x with its serial, so a moved particle can be
// checked to have moved whole.
ParticlePool tagged_pool(std::size_t capacity, std::size_t count) {
  ParticlePool pool({capacity, ColumnGroup::life | ColumnGroup::colour});
  const SpawnRange r = pool.spawn(count);
  for (std::size_t i = r.first; i < r.first + r.count; ++i) {
    const float tag = static_cast<float>(pool.serial()[i]);
    pool.column(Attribute::px)[i] = tag;
    pool.column(Attribute::vz)[i] = -tag;
    pool.column(Attribute::age)[i] = tag * 0.5f;
  }
  return pool;
}

// Kills the particles whose serial `doomed` selects; checks survivors appear exactly once,
// whole, and packed.
void expect_compaction(std::size_t count, const std::function<bool(std::uint64_t)>& doomed) {
  ParticlePool pool = tagged_pool(count, count);
  std::set<std::uint64_t> expected;
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    if (doomed(pool.serial()[i])) {
      pool.kill(i);
    } else {
      expected.insert(pool.serial()[i]);
    }
  }
  const std::size_t removed = pool.compact();
  EXPECT_EQ(removed, count - expected.size());
  ASSERT_EQ(pool.alive(), expected.size());
  std::set<std::uint64_t> seen;
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    const std::uint64_t s = pool.serial()[i];
    EXPECT_TRUE(seen.insert(s).second) << "serial " << s << " twice";
    EXPECT_FALSE(pool.is_dying(i));
    EXPECT_EQ(pool.column(Attribute::px)[i], static_cast<float>(s));
    EXPECT_EQ(pool.column(Attribute::vz)[i], -static_cast<float>(s));
    EXPECT_EQ(pool.column(Attribute::age)[i], static_cast<float>(s) * 0.5f);
  }
  EXPECT_EQ(seen, expected);
}

TEST(ParticlePool, SpawnAppendsWithDefaultsAndFreshSerials) {
  ParticlePool pool({8, ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size});
  const SpawnRange a = pool.spawn(3);
  const SpawnRange b = pool.spawn(2);
  EXPECT_EQ(a.first, 0u);
  EXPECT_EQ(b.first, 3u);
  EXPECT_EQ(pool.alive(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(pool.serial()[i], i);
    EXPECT_EQ(pool.column(Attribute::inverse_mass)[i], 1.0f);
    EXPECT_EQ(pool.column(Attribute::px)[i], 0.0f);
    EXPECT_EQ(pool.column(Attribute::lifetime)[i], std::numeric_limits<float>::infinity());
    EXPECT_EQ(pool.column(Attribute::alpha)[i], 1.0f);
  }
}

TEST(ParticlePool, SpawnBeyondCapacityGrantsWhatFitsAndCountsTheRest) {
  ParticlePool pool({4, {}});
  EXPECT_EQ(pool.spawn(3).count, 3u);
  EXPECT_EQ(pool.spawn(5).count, 1u);
  EXPECT_EQ(pool.alive(), 4u);
  EXPECT_EQ(pool.overflowed(), 4u);
}

TEST(ParticlePool, ColumnsAreAlignedAndOnlyRequestedGroupsAllocated) {
  ParticlePool bare({100, {}});
  EXPECT_FALSE(bare.has(Attribute::age));
  EXPECT_FALSE(bare.has(Attribute::red));
  EXPECT_TRUE(bare.has(Attribute::px));
  ParticlePool full({100, ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size});
  EXPECT_GT(full.bytes(), bare.bytes());
  for (std::size_t a = 0; a < kAttributeCount; ++a) {
    const float* c = full.column(static_cast<Attribute>(a));
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(c) % 64, 0u);
  }
}

TEST(ParticlePool, CompactionKeepsEveryLiveParticleExactlyOnce) {
  expect_compaction(1000, [](std::uint64_t) { return false; });
  expect_compaction(1000, [](std::uint64_t) { return true; });
  expect_compaction(1000, [](std::uint64_t s) { return s % 2 == 0; });
  expect_compaction(1000, [](std::uint64_t s) { return s >= 500; });   // the tail
  expect_compaction(1000, [](std::uint64_t s) { return s < 500; });    // the head
  expect_compaction(1000, [](std::uint64_t s) { return s == 999; });
  expect_compaction(1000, [](std::uint64_t s) { return s == 0; });
  // Runs of dead at both ends and in the middle: the pattern that trips a swap-remove that
  // does not re-check the particle it moved in.
  expect_compaction(1000, [](std::uint64_t s) { return s < 10 || s > 990 || (s > 400 && s < 600); });
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    expect_compaction(777, [seed](std::uint64_t s) { return random_unit(seed, s, 0) < 0.3f + 0.03f * seed; });
  }
  expect_compaction(1, [](std::uint64_t) { return true; });
  expect_compaction(0, [](std::uint64_t) { return true; });
}

TEST(ParticlePool, RepeatedSpawnKillCyclesStayConsistent) {
  ParticlePool pool({256, {}});
  std::set<std::uint64_t> live;
  for (std::uint64_t round = 0; round < 200; ++round) {
    const SpawnRange r = pool.spawn(static_cast<std::size_t>(random_unit(7, round, 1) * 64));
    for (std::size_t i = r.first; i < r.first + r.count; ++i) live.insert(pool.serial()[i]);
    for (std::size_t i = 0; i < pool.alive(); ++i) {
      if (random_unit(7, pool.serial()[i], round + 2) < 0.25f) {
        pool.kill(i);
        live.erase(pool.serial()[i]);
      }
    }
    pool.compact();
    ASSERT_EQ(pool.alive(), live.size());
    std::set<std::uint64_t> seen(pool.serial(), pool.serial() + pool.alive());
    ASSERT_EQ(seen, live);
  }
}

}  // namespace
}  // namespace plume
