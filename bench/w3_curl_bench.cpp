// W3 curl: W1's particles, forces and ground with curl-noise turbulence added, the
// compute-bound workload (three lattice value noises and their gradients per particle per
// force evaluation). Run at one thread and at every thread of the machine in one process,
// so the ratio is the engine's parallel scaling: W3/curl/1000000/threads:T.
#include <benchmark/benchmark.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <cstddef>

#include "emitters/rain_block.hpp"
#include "systems/particle_system.hpp"

namespace plume::bench {
namespace {

constexpr double kStep = 1.0 / 240.0;

ParticleModel w3_model() {
  ParticleModel model;
  CurlNoise curl;
  curl.amplitude = 4.0f;  // m/s^2: swirls as strong as a third of gravity
  curl.scale = 5.0f;
  model.forces = {Gravity{{0.0f, -9.81f, 0.0f}}, Drag{0.1f}, curl};
  Plane ground;
  ground.restitution = 0.5f;
  model.planes = {ground};
  return model;
}

void w3_curl(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  tbb::task_arena arena(static_cast<int>(state.range(1)));
  ParticleSystem system({n, {}}, w3_model());
  spawn_rain_block(system.pool(), n);
  arena.execute([&] { system.step(Integrator::symplectic_euler, kStep); });
  for (auto _ : state) {
    arena.execute([&] { system.step(Integrator::symplectic_euler, kStep); });
  }
  benchmark::DoNotOptimize(system.pool().column(Attribute::py));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void register_w3() {
  const int all = tbb::info::default_concurrency();
  auto* b = benchmark::RegisterBenchmark("W3/curl", w3_curl);
  b->ArgNames({"", "threads"})->Args({1'000'000, 1});
  if (all > 1) b->Args({1'000'000, all});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

const int registered = (register_w3(), 0);

}  // namespace
}  // namespace plume::bench
