// The neighbour grid visits exactly the pairs a brute-force loop finds within r, for random,
// clustered, on-border and far-away particles, in an order that no thread count changes.
#include "core/neighbours/neighbour_grid.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "core/random.hpp"
#include "tests/core/allocation_counter.hpp"

namespace plume {
namespace {

tbb::global_control allow_oversubscription(tbb::global_control::max_allowed_parallelism, 8);

struct Cloud {
  std::vector<float> x, y, z;
  void add(float px, float py, float pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
  }
  [[nodiscard]] PositionColumns columns() const { return {x.size(), x.data(), y.data(), z.data()}; }
};

Cloud random_cloud(std::size_t n, float side, std::uint64_t seed) {
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.add(random_range(seed, i, 0, 0, side), random_range(seed, i, 1, 0, side), random_range(seed, i, 2, 0, side));
  }
  return c;
}

using Pairs = std::vector<std::vector<std::size_t>>;  // per particle, its neighbours

// The definition: j != i with |x_j - x_i|^2 < r^2, the difference taken as x_j - x_i.
Pairs brute_force(const Cloud& c, float r) {
  Pairs pairs(c.x.size());
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    for (std::size_t j = 0; j < c.x.size(); ++j) {
      const float dx = c.x[j] - c.x[i], dy = c.y[j] - c.y[i], dz = c.z[j] - c.z[i];
      if (j != i && dx * dx + dy * dy + dz * dz < r * r) pairs[i].push_back(j);
    }
  }
  return pairs;
}

Pairs grid_pairs(const Cloud& c, float r) {
  NeighbourGrid grid;
  grid.reserve(c.x.size());
  grid.build(c.columns(), r);
  Pairs pairs(c.x.size());
  grid.for_each_particle([&](std::size_t i, std::size_t slot) {
    grid.for_each_neighbour(slot, [&](std::size_t j, float, float, float, float) { pairs[i].push_back(j); });
    std::sort(pairs[i].begin(), pairs[i].end());
  });
  return pairs;
}

std::size_t pair_count(const Pairs& p) {
  std::size_t n = 0;
  for (const auto& v : p) n += v.size();
  return n;
}

void expect_brute_force_pairs(const Cloud& c, float r) {
  const Pairs expected = brute_force(c, r);
  const Pairs found = grid_pairs(c, r);
  ASSERT_EQ(found.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(found[i], expected[i]) << "particle " << i;
  EXPECT_GT(pair_count(expected), 0u);
}

TEST(NeighbourGrid, RandomParticlesMeetExactlyTheBruteForcePairs) {
  expect_brute_force_pairs(random_cloud(1500, 10.0f, 7), 0.9f);
}

TEST(NeighbourGrid, ParticlesAllInOneCellMeetEachOther) {
  Cloud c = random_cloud(300, 0.4f, 11);
  expect_brute_force_pairs(c, 1.0f);
  EXPECT_EQ(pair_count(grid_pairs(c, 1.0f)), 300u * 299u);
}

// A lattice of spacing exactly r puts particles on every cell border; pairs just inside r
// straddle borders along every axis and diagonal.
TEST(NeighbourGrid, ParticlesOnCellBordersMeetTheirNeighbours) {
  const float r = 0.5f;
  Cloud c;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      for (int k = 0; k < 8; ++k) {
        c.add(r * static_cast<float>(i), r * static_cast<float>(j), r * static_cast<float>(k));
        c.add(r * static_cast<float>(i) + 0.999f * r, r * static_cast<float>(j), r * static_cast<float>(k));
        c.add(r * static_cast<float>(i) + 0.57f * r, r * static_cast<float>(j) + 0.57f * r,
              r * static_cast<float>(k) + 0.57f * r);
      }
    }
  }
  expect_brute_force_pairs(c, r);
  expect_brute_force_pairs(c, 0.999f * r);
}

// Stray particles far from the rest widen the grid's cells; non-finite ones meet nobody.
TEST(NeighbourGrid, ParticlesFarOutsideTheCloudAndNonFiniteOnesAreHandled) {
  Cloud c = random_cloud(800, 6.0f, 3);
  c.add(1.0e4f, -2.0e4f, 3.0e4f);
  c.add(1.0e4f + 0.1f, -2.0e4f, 3.0e4f);
  c.add(-1.0e30f, 0.0f, 0.0f);
  c.add(std::numeric_limits<float>::quiet_NaN(), 1.0f, 1.0f);
  c.add(std::numeric_limits<float>::infinity(), 1.0f, 1.0f);
  expect_brute_force_pairs(c, 0.8f);
  const Pairs found = grid_pairs(c, 0.8f);
  EXPECT_EQ(found[800], std::vector<std::size_t>{801});
  EXPECT_TRUE(found[803].empty());
}

// Every particle's sum over its neighbours, bit for bit, and the order they came in.
std::vector<std::uint32_t> gathered_bits(const Cloud& c, float r, int threads) {
  NeighbourGrid grid;
  grid.reserve(c.x.size());
  std::vector<float> sum(c.x.size());
  std::vector<std::uint64_t> order_hash(c.x.size());
  tbb::task_arena arena(threads);
  arena.execute([&] {
    grid.build(c.columns(), r);
    grid.for_each_particle([&](std::size_t i, std::size_t slot) {
      float s = 0.0f;
      std::uint64_t h = 0;
      grid.for_each_neighbour(slot, [&](std::size_t j, float dx, float, float, float r2) {
        s += (r * r - r2) * dx;
        h = mix64(h ^ j);
      });
      sum[i] = s;
      order_hash[i] = h;
    });
  });
  std::vector<std::uint32_t> bits(c.x.size() * 3);
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    std::memcpy(&bits[3 * i], &sum[i], sizeof(float));
    bits[3 * i + 1] = static_cast<std::uint32_t>(order_hash[i]);
    bits[3 * i + 2] = static_cast<std::uint32_t>(order_hash[i] >> 32);
  }
  return bits;
}

TEST(NeighbourGrid, GathersAreBitIdenticalAtOneTwoAndSevenThreads) {
  const Cloud c = random_cloud(20000, 20.0f, 5);
  const auto serial = gathered_bits(c, 1.0f, 1);
  EXPECT_EQ(gathered_bits(c, 1.0f, 2), serial);
  EXPECT_EQ(gathered_bits(c, 1.0f, 7), serial);
}

// Points anywhere, outside the particles' box too, meet every particle within r of them.
TEST(NeighbourGrid, PointQueriesMeetExactlyTheParticlesWithinTheRadius) {
  const Cloud c = random_cloud(1000, 5.0f, 13);
  const float r = 0.7f;
  NeighbourGrid grid;
  grid.reserve(c.x.size());
  grid.build(c.columns(), r);
  for (std::size_t q = 0; q < 200; ++q) {
    const float px = random_range(17, q, 0, -1.0f, 6.0f), py = random_range(17, q, 1, -1.0f, 6.0f),
                pz = random_range(17, q, 2, -1.0f, 6.0f);
    std::vector<std::size_t> expected, found;
    for (std::size_t j = 0; j < c.x.size(); ++j) {
      const float dx = c.x[j] - px, dy = c.y[j] - py, dz = c.z[j] - pz;
      if (dx * dx + dy * dy + dz * dz < r * r) expected.push_back(j);
    }
    grid.for_each_near(px, py, pz, [&](std::size_t j, float, float, float, float) { found.push_back(j); });
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected) << "query " << q;
  }
}

// Keys (a pool's serials) order each cell: the same particles in another order, each with its
// key, meet the same neighbours in the same order, and still exactly the brute-force ones.
std::vector<std::vector<std::uint64_t>> neighbour_keys_in_visit_order(const Cloud& c, const std::vector<std::uint64_t>& key,
                                                                      float r) {
  NeighbourGrid grid;
  grid.reserve(c.x.size());
  PositionColumns columns = c.columns();
  columns.key = key.data();
  grid.build(columns, r);
  std::vector<std::vector<std::uint64_t>> met(c.x.size());
  grid.for_each_particle([&](std::size_t i, std::size_t slot) {
    grid.for_each_neighbour(slot, [&](std::size_t j, float, float, float, float) { met[key[i]].push_back(key[j]); });
  });
  return met;
}

TEST(NeighbourGrid, KeyedCellsVisitInAnOrderThatNoPoolOrderChanges) {
  const Cloud c = random_cloud(3000, 12.0f, 21);
  const float r = 1.0f;
  std::vector<std::uint64_t> key(c.x.size());
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = i;
  // The same particles in a scrambled order: particle k of `shuffled` is particle order[k].
  std::vector<std::size_t> order(c.x.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = (k * 1237 + 11) % order.size();
  Cloud shuffled;
  std::vector<std::uint64_t> shuffled_key;
  for (std::size_t k : order) {
    shuffled.add(c.x[k], c.y[k], c.z[k]);
    shuffled_key.push_back(key[k]);
  }
  const auto met = neighbour_keys_in_visit_order(c, key, r);
  EXPECT_EQ(neighbour_keys_in_visit_order(shuffled, shuffled_key, r), met);
  const Pairs expected = brute_force(c, r);
  for (std::size_t i = 0; i < met.size(); ++i) {
    std::vector<std::size_t> found(met[i].begin(), met[i].end());
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected[i]) << "particle " << i;
  }
}

TEST(NeighbourGrid, RebuildingAReservedGridDoesNotAllocate) {
  const Cloud c = random_cloud(2000, 8.0f, 9);
  NeighbourGrid grid;
  grid.reserve(c.x.size());
  tbb::task_arena arena(1);
  arena.execute([&] { grid.build(c.columns(), 1.0f); });
  const std::size_t before = test_support::heap_allocations();
  std::size_t pairs = 0;
  arena.execute([&] {
    grid.build(c.columns(), 0.7f);
    grid.for_each_particle([&](std::size_t, std::size_t slot) {
      grid.for_each_neighbour(slot, [&](std::size_t, float, float, float, float) { ++pairs; });
    });
  });
  EXPECT_EQ(test_support::heap_allocations(), before);
  EXPECT_GT(pairs, 0u);
}

TEST(NeighbourGrid, RejectsAZeroRadiusAndMoreParticlesThanReserved) {
  const Cloud c = random_cloud(10, 1.0f, 1);
  NeighbourGrid grid;
  grid.reserve(5);
  EXPECT_THROW(grid.build(c.columns(), 1.0f), std::length_error);
  grid.reserve(10);
  EXPECT_THROW(grid.build(c.columns(), 0.0f), std::invalid_argument);
}

}  // namespace
}  // namespace plume
