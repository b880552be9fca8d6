// plume_w4_stability: for each integrator, the largest step that stays stable on the W4
// cloth (bench/w4_cloth.hpp) and what one simulated second costs at that step.
//   plume_w4_stability [--threads=T] [--side=N]   (defaults: all cores, 64)
//
// Stable (systems/stability_search.hpp): over one simulated second and at least 100 steps,
// every position and velocity finite, no spring beyond 1.5 times its rest length, and the
// mechanical energy never above its initial value by more than 1% of M g L (M the cloth's
// mass, L its side: the scale of the potential energy the sag releases). The search starts
// at W4's 1/60 s, brackets the limit by halving or doubling within [1e-6 s, 1 s], and
// bisects it in log h to 2%. The cost is the mean wall time of a step,
// timed over at least 20 steps and 0.2 s on a fresh cloth, divided by the step.
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench/w4_cloth.hpp"
#include "systems/stability_search.hpp"

namespace {

using plume::Integrator;

constexpr double kLowest = 1e-6;
constexpr double kHighest = 1.0;
constexpr double kTolerance = 0.02;

double seconds_per_step(std::uint32_t side, Integrator method, double h) {
  plume::ParticleSystem cloth = plume::bench::w4_cloth(side);
  cloth.step(method, h);  // sizes the scratch and the solver's pattern
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  int steps = 0;
  double elapsed = 0.0;
  while (steps < 20 || elapsed < 0.2) {
    cloth.step(method, h);
    ++steps;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return elapsed / steps;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = tbb::task_arena::automatic;
  std::uint32_t side = 64;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--threads=", 10) == 0) {
      threads = std::atoi(argv[i] + 10);
    } else if (std::strncmp(argv[i], "--side=", 7) == 0 && std::atoi(argv[i] + 7) >= 2) {
      side = static_cast<std::uint32_t>(std::atoi(argv[i] + 7));
    } else {
      std::fprintf(stderr, "usage: plume_w4_stability [--threads=T] [--side=N (>= 2)]\n");
      return 2;
    }
  }
  tbb::task_arena arena(threads);
  const double mass = 1e-3 * side * side;
  const double length = 0.05 * (side - 1);
  plume::StabilityCriterion criterion;
  criterion.horizon = 1.0;
  criterion.min_steps = 100;
  criterion.max_stretch = 1.5;
  criterion.energy_slack = 0.01 * mass * 9.81 * length;
  std::printf("W4 cloth %u x %u on %d threads: largest stable step (1 s simulated, >= 100 steps, stretch <= 1.5,\n"
              "energy <= initial + %.3g J), bracketed from 1/60 s and bisected in log h to 2%%, and the cost of\n"
              "one simulated second there\n\n",
              side, side, arena.max_concurrency(), criterion.energy_slack);
  std::printf("%-17s %14s %14s %14s %13s %6s\n", "integrator", "stable dt (s)", "steps / s", "ms / step", "s / sim s",
              "runs");
  arena.execute([&] {
    for (Integrator method : plume::kAllIntegrators) {
      const auto make = [side] { return plume::bench::w4_cloth(side); };
      const auto found =
          plume::largest_stable_step(make, method, plume::bench::kW4Step, kLowest, kHighest, kTolerance, criterion);
      if (!found) {
        std::printf("%-17s %14s\n", std::string(plume::name(method)).c_str(), "< 1e-06");
        continue;
      }
      const double per_step = seconds_per_step(side, method, found->h);
      std::printf("%-17s %13.3g%s %14.0f %14.4f %13.4g %6d\n", std::string(plume::name(method)).c_str(), found->h,
                  found->capped ? "+" : " ", 1.0 / found->h, 1e3 * per_step, per_step / found->h, found->runs);
      std::fflush(stdout);
    }
  });
  std::printf("\n+: stable at the top of the range searched, so the step is a lower bound\n");
  return 0;
}
