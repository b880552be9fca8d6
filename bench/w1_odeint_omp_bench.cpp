// W1/odeint_rk4_omp/N: W1 rain under Boost.Odeint's runge_kutta4 with its OpenMP algebra,
// the parallel peer of W1/rk4/N: the same interleaved std::vector<float> state, system,
// ground and dt as W1/odeint_rk4 (w1_peers_bench.cpp), every loop an OpenMP loop on as
// many threads as the benchmark arena has (--threads). Odeint's algebra loops use
// schedule(runtime); the benchmark sets that schedule to static, the right one for equal
// iterations, and so does the system function's own loop.
#include <benchmark/benchmark.h>
#include <omp.h>

// Odeint's OpenMP headers build on its core ones: the core first.
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/openmp/openmp.hpp>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bench/bench_arena.hpp"
#include "bench/w1_interleaved_rain.hpp"

namespace plume::bench {
namespace {

// dx/dt = v, dv/dt = g - k v for unit masses, one OpenMP loop over the particles.
struct RainOde {
  void operator()(const std::vector<float>& s, std::vector<float>& ds, double /*t*/) const {
    const auto n = static_cast<std::int64_t>(s.size() / 6);
#pragma omp parallel for schedule(runtime)
    for (std::int64_t i = 0; i < n; ++i) {
      rain_derivative(&s[static_cast<std::size_t>(6 * i)], &ds[static_cast<std::size_t>(6 * i)]);
    }
  }
};

void w1_odeint_rk4_omp(benchmark::State& state) {
  namespace odeint = boost::numeric::odeint;
  using State = std::vector<float>;
  const auto n = static_cast<std::int64_t>(state.range(0));
  omp_set_num_threads(arena().max_concurrency());
  omp_set_schedule(omp_sched_static, 0);
  State s = interleaved_rain_state(static_cast<std::size_t>(n));
  std::vector<float> y_before(static_cast<std::size_t>(n));
  odeint::runge_kutta4<State, float, State, double, odeint::openmp_range_algebra> stepper;
  double t = 0.0;
  const auto step = [&] {
#pragma omp parallel for schedule(runtime)
    for (std::int64_t i = 0; i < n; ++i) y_before[static_cast<std::size_t>(i)] = s[static_cast<std::size_t>(6 * i + 1)];
    stepper.do_step(RainOde{}, s, t, kRainStep);
    t += kRainStep;
    // The ground plane, as in W1/odeint_rk4.
#pragma omp parallel for schedule(runtime)
    for (std::int64_t i = 0; i < n; ++i) {
      rain_ground_contact(s[static_cast<std::size_t>(6 * i + 1)], s[static_cast<std::size_t>(6 * i + 4)],
                          y_before[static_cast<std::size_t>(i)]);
    }
  };
  step();  // warm-up sizes the stepper's own states and starts the OpenMP threads
  for (auto _ : state) step();
  benchmark::DoNotOptimize(s.data());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["threads"] = omp_get_max_threads();
}

const int registered = (benchmark::RegisterBenchmark("W1/odeint_rk4_omp", w1_odeint_rk4_omp)
                            ->Arg(1'000'000)
                            ->Unit(benchmark::kMillisecond)
                            ->UseRealTime(),
                        0);

}  // namespace
}  // namespace plume::bench
