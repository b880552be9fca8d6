// W4 cloth: DESIGN's 64 x 64 cloth (bench/w4_cloth.hpp) at dt = 1/60 s, time per step for
// each integrator, with the largest spring stretch at the end (and the implicit methods' mean
// conjugate-gradient iterations a step and their mechanical energy
// after two seconds, 120 steps from the start, against the start's: the springs' damping and
// the method's own drain it, so less lost is less numerical damping). Only the implicit
// methods (implicit Euler, BDF2) are stable at this step (see plume_w4_stability for
// each method's largest stable step); the explicit methods' state runs off to infinity
// within a few steps, so whenever it is no longer finite the cloth is put back to its
// starting state, untimed, and the benchmark times the arithmetic of steps on a sane state.
// Every run times the same stretch, steps 2 to 241 (the first four seconds): an implicit
// step's cost falls as the cloth settles (fewer conjugate-gradient iterations), so a count
// of steps left to the benchmark library would time a faster build over later, cheaper steps.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "bench/bench_arena.hpp"
#include "bench/w4_cloth.hpp"
#include "systems/mechanical_energy.hpp"

namespace plume::bench {
namespace {

// Every this many steps the state is checked, untimed.
constexpr int kCheckEvery = 16;
constexpr benchmark::IterationCount kTimedSteps = 240;

// E(2 s) - E(0) in joules, stepped untimed on a fresh cloth.
double energy_change_in_two_seconds(std::uint32_t side, Integrator method) {
  ParticleSystem cloth = w4_cloth(side);
  const double start = mechanical_energy(cloth).total();
  arena().execute([&] {
    for (int i = 0; i < 120; ++i) cloth.step(method, kW4Step);
  });
  return mechanical_energy(cloth).total() - start;
}

void w4(benchmark::State& state, Integrator method) {
  const auto side = static_cast<std::uint32_t>(state.range(0));
  ParticleSystem cloth = w4_cloth(side);
  ParticlePool& pool = cloth.pool();
  std::vector<std::vector<float>> start;
  for (Attribute a : kStateAttributes) start.emplace_back(pool.column(a), pool.column(a) + pool.alive());
  const auto restart = [&] {
    for (std::size_t c = 0; c < kStateAttributes.size(); ++c) std::copy(start[c].begin(), start[c].end(), pool.column(kStateAttributes[c]));
    cloth.spring_history().clear();  // BDF2's history is of the state just replaced
  };
  arena().execute([&] { cloth.step(method, kW4Step); });  // warm-up sizes the scratch
  restart();
  std::int64_t restarts = 0, steps = 0, iterations = 0;
  for (auto _ : state) {
    arena().execute([&] { cloth.step(method, kW4Step); });
    iterations += cloth.last_solver_iterations();
    if (++steps % kCheckEvery == 0) {
      state.PauseTiming();
      if (!state_is_finite(pool)) {
        restart();
        ++restarts;
      }
      state.ResumeTiming();
    }
  }
  benchmark::DoNotOptimize(pool.column(Attribute::py));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pool.alive()));
  state.counters["restarts"] = static_cast<double>(restarts);
  state.counters["stable"] = state_is_finite(pool) && max_spring_stretch(cloth) < 1.5 ? 1 : 0;
  state.counters["max_stretch"] = max_spring_stretch(cloth);
  if (method == Integrator::implicit_euler || method == Integrator::bdf2) {
    state.counters["cg_iterations"] = static_cast<double>(iterations) / steps;
    state.counters["energy_2s"] = energy_change_in_two_seconds(side, method);
  }
}

void register_w4() {
  for (Integrator method : kAllIntegrators) {
    benchmark::RegisterBenchmark(("W4/" + std::string(name(method))).c_str(), w4, method)
        ->Arg(64)
        ->Iterations(kTimedSteps)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

const int registered = (register_w4(), 0);

}  // namespace
}  // namespace plume::bench
