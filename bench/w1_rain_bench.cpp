// W1 rain: N unit masses under gravity and drag f = -0.1 v over a ground plane y = 0
// (restitution 0.5, no friction), dt = 1/240 s, everything alive, no spawning. Time per step.
//
// W1/ideal/N is the bound the engine is measured against: one hand-fused parallel loop that
// reads and writes each particle's six state floats once per step (symplectic Euler and the
// ground contact written inline), the least memory traffic any step of this workload can have.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>

#include "bench/bench_arena.hpp"
#include "core/parallel.hpp"
#include "emitters/rain_block.hpp"
#include "systems/particle_system.hpp"

namespace plume::bench {
namespace {

constexpr double kStep = 1.0 / 240.0;
constexpr float kGravity = -9.81f;
constexpr float kDrag = 0.1f;
constexpr float kRestitution = 0.5f;

ParticleModel w1_model() {
  ParticleModel model;
  model.forces = {Gravity{{0.0f, kGravity, 0.0f}}, Drag{kDrag}};
  Plane ground;
  ground.restitution = kRestitution;
  model.planes = {ground};
  return model;
}

// Bytes of particle state a step must read and write at least: six floats in, six out.
constexpr double kStateBytesPerParticle = 2 * 6 * sizeof(float);

// items_per_second is particles stepped per second; bytes_per_second the state traffic
// at the bound (kStateBytesPerParticle); pool_bytes_per_particle what the pool's column set
// holds for each particle (position, velocity, inverse mass, serial).
void set_counters(benchmark::State& state, std::size_t n, const ParticlePool& pool) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.SetBytesProcessed(static_cast<std::int64_t>(static_cast<double>(state.iterations() * n) * kStateBytesPerParticle));
  state.counters["pool_bytes_per_particle"] =
      static_cast<double>(pool.bytes()) / static_cast<double>(pool.capacity());
}

void w1_engine(benchmark::State& state, Integrator method) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ParticleSystem system({n, {}}, w1_model());
  spawn_rain_block(system.pool(), n);
  arena().execute([&] { system.step(method, kStep); });  // warm-up sizes the scratch
  for (auto _ : state) {
    arena().execute([&] { system.step(method, kStep); });
  }
  benchmark::DoNotOptimize(system.pool().column(Attribute::py));
  set_counters(state, n, system.pool());
}

void w1_ideal(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ParticlePool pool({n, {}});
  spawn_rain_block(pool, n);
  float* x = pool.column(Attribute::px);
  float* y = pool.column(Attribute::py);
  float* z = pool.column(Attribute::pz);
  float* vx = pool.column(Attribute::vx);
  float* vy = pool.column(Attribute::vy);
  float* vz = pool.column(Attribute::vz);
  const float h = static_cast<float>(kStep);
  const float eps = Plane{}.epsilon;
  const auto step = [&] {
    parallel_blocks(n, 16 * kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        const float wx = vx[i] + h * (-kDrag * vx[i]);
        float wy = vy[i] + h * (kGravity - kDrag * vy[i]);
        const float wz = vz[i] + h * (-kDrag * vz[i]);
        float py = y[i] + h * wy;
        if (py < eps && wy < 0.0f) {
          wy = y[i] < eps ? 0.0f : -kRestitution * wy;
          py = py < 0.0f ? 0.0f : py;
        }
        x[i] += h * wx;
        z[i] += h * wz;
        y[i] = py;
        vx[i] = wx;
        vy[i] = wy;
        vz[i] = wz;
      }
    });
  };
  arena().execute(step);
  for (auto _ : state) arena().execute(step);
  benchmark::DoNotOptimize(y);
  set_counters(state, n, pool);
}

void register_w1() {
  const auto sizes = [](benchmark::internal::Benchmark* b) {
    b->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();
  };
  sizes(benchmark::RegisterBenchmark("W1/ideal", w1_ideal));
  // Euler over three decades of pool sizes, for throughput against N: from pools that fit
  // in cache to pools ten times the headline.
  auto* euler = benchmark::RegisterBenchmark("W1/euler", w1_engine, Integrator::euler);
  for (std::int64_t n : {10'000, 30'000, 100'000, 300'000, 1'000'000, 3'000'000, 10'000'000}) euler->Arg(n);
  euler->Unit(benchmark::kMillisecond)->UseRealTime();
  for (Integrator method : {Integrator::symplectic_euler, Integrator::midpoint, Integrator::rk4}) {
    sizes(benchmark::RegisterBenchmark(("W1/" + std::string(name(method))).c_str(), w1_engine, method));
  }
}

const int registered = (register_w1(), 0);

}  // namespace
}  // namespace plume::bench
