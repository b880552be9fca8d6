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
#include "emitters/rain_block.hpp"

namespace plume::bench {
namespace {

constexpr double kStep = 1.0 / 240.0;
constexpr float kGravity = -9.81f;
constexpr float kDrag = 0.1f;
constexpr float kRestitution = 0.5f;
constexpr float kContactEpsilon = 1e-3f;

std::vector<float> rain_state(std::size_t n) {
  ParticlePool pool({n, {}});
  spawn_rain_block(pool, n);
  std::vector<float> state(6 * n);
  const Attribute columns[6] = {Attribute::px, Attribute::py, Attribute::pz,
                                Attribute::vx, Attribute::vy, Attribute::vz};
  for (std::size_t c = 0; c < 6; ++c) {
    const float* column = pool.column(columns[c]);
    for (std::size_t i = 0; i < n; ++i) state[6 * i + c] = column[i];
  }
  return state;
}

// dx/dt = v, dv/dt = g - k v for unit masses, one OpenMP loop over the particles.
struct RainOde {
  void operator()(const std::vector<float>& s, std::vector<float>& ds, double /*t*/) const {
    const auto n = static_cast<std::int64_t>(s.size() / 6);
#pragma omp parallel for schedule(runtime)
    for (std::int64_t i = 0; i < n; ++i) {
      const float* p = &s[static_cast<std::size_t>(6 * i)];
      float* d = &ds[static_cast<std::size_t>(6 * i)];
      d[0] = p[3];
      d[1] = p[4];
      d[2] = p[5];
      d[3] = -kDrag * p[3];
      d[4] = kGravity - kDrag * p[4];
      d[5] = -kDrag * p[5];
    }
  }
};

void w1_odeint_rk4_omp(benchmark::State& state) {
  namespace odeint = boost::numeric::odeint;
  using State = std::vector<float>;
  const auto n = static_cast<std::int64_t>(state.range(0));
  omp_set_num_threads(arena().max_concurrency());
  omp_set_schedule(omp_sched_static, 0);
  State s = rain_state(static_cast<std::size_t>(n));
  std::vector<float> y_before(static_cast<std::size_t>(n));
  odeint::runge_kutta4<State, float, State, double, odeint::openmp_range_algebra> stepper;
  double t = 0.0;
  const auto step = [&] {
#pragma omp parallel for schedule(runtime)
    for (std::int64_t i = 0; i < n; ++i) y_before[static_cast<std::size_t>(i)] = s[static_cast<std::size_t>(6 * i + 1)];
    stepper.do_step(RainOde{}, s, t, kStep);
    t += kStep;
    // The ground plane, as in W1/odeint_rk4.
#pragma omp parallel for schedule(runtime)
    for (std::int64_t i = 0; i < n; ++i) {
      float& py = s[static_cast<std::size_t>(6 * i + 1)];
      float& vy = s[static_cast<std::size_t>(6 * i + 4)];
      if (py < kContactEpsilon && vy < 0.0f) {
        vy = y_before[static_cast<std::size_t>(i)] < kContactEpsilon ? 0.0f : -kRestitution * vy;
        if (py < 0.0f) py = 0.0f;
      }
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
