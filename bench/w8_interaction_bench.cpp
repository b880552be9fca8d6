// W8 interaction: the cost of particles that feel their neighbours.
//   W8/neighbour_grid/N/threads:T  build the grid over N particles and visit every pair within
//                                  r (about 30 neighbours each), each particle summing a kernel
//                                  over its neighbours into its own slot: one interaction pass,
//                                  as systems/interaction_step runs it: cells ordered by serial,
//                                  the particles permuted into the grid's order every
//                                  InteractionStep::kReorderEvery passes (the first included).
//   W8/neighbour_grid_unordered/N  the same pass over the particles in their spawn order (random
//                                  in space), never permuted: what the reordering buys.
//   W8/brute_force/N               the same sums by testing all N^2 pairs, the reference the
//                                  grid replaces, at sizes it can still afford.
//   W8/fluid/N                     one SPH substep (grid, density, acceleration, advance) of N
//                                  particles of water in a tank.
// pairs_per_second counts the pairs within r visited; candidates_per_pair the slots the grid's
// scan tested for each of them. Run with W1/euler/1000000 in one filter
// for the ratio to a plain particle step.
#include <benchmark/benchmark.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "bench/bench_arena.hpp"
#include "core/neighbours/neighbour_grid.hpp"
#include "core/parallel.hpp"
#include "core/random.hpp"
#include "systems/fluid/sph_fluid.hpp"
#include "systems/interaction_step.hpp"

namespace plume::bench {
namespace {

constexpr float kRadius = 1.0f;
constexpr double kNeighbours = 30.0;

// N particles uniform in a cube sized so that a ball of radius r holds kNeighbours of them.
struct Cloud {
  std::vector<float> x, y, z;
  std::vector<std::uint64_t> serial;
  explicit Cloud(std::size_t n) : x(n), y(n), z(n), serial(n) {
    const double ball = 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;
    const auto side = static_cast<float>(std::cbrt(static_cast<double>(n) * ball / kNeighbours));
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = random_range(8, i, 0, 0.0f, side);
      y[i] = random_range(8, i, 1, 0.0f, side);
      z[i] = random_range(8, i, 2, 0.0f, side);
      serial[i] = i;
    }
  }
  [[nodiscard]] PositionColumns columns() const { return {x.size(), x.data(), y.data(), z.data(), serial.data()}; }
  // What ParticlePool::permute does to a pool: particle order[k] moves to k.
  void permute(std::span<const std::uint32_t> order, Cloud& scratch) {
    parallel_blocks(x.size(), kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k) {
        scratch.x[k] = x[order[k]];
        scratch.y[k] = y[order[k]];
        scratch.z[k] = z[order[k]];
        scratch.serial[k] = serial[order[k]];
      }
    });
    std::swap(x, scratch.x);
    std::swap(y, scratch.y);
    std::swap(z, scratch.z);
    std::swap(serial, scratch.serial);
  }
};

// What each visit adds: a smooth kernel (r^2 - d^2)^2, as a density sum would.
float weight(float r2) { return (kRadius * kRadius - r2) * (kRadius * kRadius - r2); }

void set_pair_counters(benchmark::State& state, const std::vector<float>& count, std::size_t n) {
  double pairs = 0.0;
  for (float c : count) pairs += c;
  state.counters["pairs_per_second"] =
      benchmark::Counter(pairs * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["neighbours"] = pairs / static_cast<double>(n);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void w8_neighbour_grid(benchmark::State& state, bool reorder) {
  const auto n = static_cast<std::size_t>(state.range(0));
  tbb::task_arena arena(static_cast<int>(state.range(1)));
  Cloud cloud(n), scratch(n);
  NeighbourGrid grid;
  grid.reserve(n);
  std::vector<float> sum(n), count(n);
  unsigned passes = 0;
  const auto pass = [&] {
    grid.build(cloud.columns(), kRadius);
    if (reorder && passes++ % InteractionStep::kReorderEvery == 0) {
      cloud.permute(grid.order(), scratch);
      grid.follow_permuted_pool();
    }
    grid.for_each_particle([&](std::size_t i, std::size_t slot) {
      float s = 0.0f, c = 0.0f;
      grid.for_each_neighbour(slot, [&](std::size_t, float, float, float, float r2) {
        s += weight(r2);
        c += 1.0f;
      });
      sum[i] = s;
      count[i] = c;
    });
  };
  arena.execute(pass);
  for (auto _ : state) arena.execute(pass);
  benchmark::DoNotOptimize(sum.data());
  set_pair_counters(state, count, n);
  double candidates = 0.0, pairs = 0.0;
  for (std::size_t s = 0; s < n; ++s) candidates += static_cast<double>(grid.candidates(s));
  for (float c : count) pairs += c;
  state.counters["candidates_per_pair"] = candidates / pairs;
}

void w8_brute_force(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Cloud cloud(n);
  std::vector<float> sum(n), count(n);
  const float* x = cloud.x.data();
  const float* y = cloud.y.data();
  const float* z = cloud.z.data();
  const auto pass = [&] {
    parallel_blocks(n, 64, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        float s = 0.0f, c = 0.0f;
        for (std::size_t j = 0; j < n; ++j) {
          const float dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
          const float r2 = dx * dx + dy * dy + dz * dz;
          const bool near = r2 < kRadius * kRadius && j != i;
          s += near ? weight(r2) : 0.0f;
          c += near ? 1.0f : 0.0f;
        }
        sum[i] = s;
        count[i] = c;
      }
    });
  };
  arena().execute(pass);
  for (auto _ : state) arena().execute(pass);
  benchmark::DoNotOptimize(sum.data());
  set_pair_counters(state, count, n);
}

// Water 2 cm apart filling a 1 m x 0.8 m x 1 m block (50 x 40 x 50 = 100,000 particles) of a
// tank with a floor and four walls, given a few substeps to start moving. One substep a run.
void w8_fluid(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const float spacing = 0.02f;
  const float side = spacing * std::round(std::sqrt(static_cast<float>(n) / 40.0f));
  FluidParameters p;
  p.block_max = {side, 40.0f * spacing, side};
  p.spacing = spacing;
  std::vector<Plane> planes(5);
  planes[1].normal = {1, 0, 0};
  planes[2].point = {2.0f * side, 0, 0};
  planes[2].normal = {-1, 0, 0};
  planes[3].normal = {0, 0, 1};
  planes[4].point = {0, 0, side};
  planes[4].normal = {0, 0, -1};
  ParticlePool pool({fluid_particle_count(p), {}});
  SphFluid fluid(p, planes, pool.capacity());
  fluid.fill(pool);
  const double dt = fluid.max_stable_step();
  for (int warm = 0; warm < 3; ++warm) arena().execute([&] { fluid.step(pool, dt); });
  for (auto _ : state) arena().execute([&] { fluid.step(pool, dt); });
  state.counters["pairs_per_second"] = benchmark::Counter(
      static_cast<double>(fluid.last_pairs()) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["neighbours"] = static_cast<double>(fluid.last_pairs()) / static_cast<double>(pool.alive());
  state.counters["particles"] = static_cast<double>(pool.alive());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * pool.alive()));
}

void register_w8() {
  const int all = tbb::info::default_concurrency();
  auto* grid = benchmark::RegisterBenchmark("W8/neighbour_grid", w8_neighbour_grid, true);
  grid->ArgNames({"", "threads"});
  for (std::int64_t n : {10'000, 1'000'000}) {
    grid->Args({n, 1});
    if (all > 1) grid->Args({n, all});
  }
  grid->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("W8/neighbour_grid_unordered", w8_neighbour_grid, false)
      ->ArgNames({"", "threads"})
      ->Args({1'000'000, 1})
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("W8/brute_force", w8_brute_force)
      ->Arg(2'000)
      ->Arg(10'000)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("W8/fluid", w8_fluid)->Arg(100'000)->Unit(benchmark::kMillisecond)->UseRealTime();
}

const int registered = (register_w8(), 0);

}  // namespace
}  // namespace plume::bench
