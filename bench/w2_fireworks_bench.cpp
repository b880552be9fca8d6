// W2 fireworks: a 1,000,000-capacity fireworks effect at steady state, spawning, bursting
// and dying every step. Time per step, the whole effect step: integrate (explicit Euler,
// as W1/euler), age, the sparks' fade, recording the rockets' deaths, compaction, the
// bursts and the rockets' emission.
//
// 240 rockets a second at dt = 1/240 s is a burst every step on average; each bursts into
// 2000 sparks living 1.5-2.1 s, so ~864,000 sparks are alive at steady state and ~2000 are
// born and ~2000 die every step. The sparks' pool is capped at 1,000,000 (its sizing bound
// would be 1.25 M), the headroom for the ups and downs of the burst rate.
#include <benchmark/benchmark.h>

#include "bench/bench_arena.hpp"
#include "effects/presets/effect_builder.hpp"

namespace plume::bench {
namespace {

constexpr double kStep = 1.0 / 240.0;
constexpr std::size_t kCapacity = 1'000'000;
constexpr double kWarmUp = 3.0;  // seconds: longer than a rocket's fuse plus a spark's life

FireworksParameters w2_fireworks() {
  FireworksParameters p;
  p.rate = 240.0;
  p.lifetime = {1.0f, 1.4f};
  p.sparks = 2000;
  p.spark_lifetime = {1.5f, 2.1f};
  p.max_particles = kCapacity;
  return p;
}

void w2_fireworks_step(benchmark::State& state) {
  const EffectSpec description{"w2", "fireworks", EffectPlacement{}, FireworksEffect{w2_fireworks()}};
  Effect effect = build_effect(description, SceneContext{{}, {}, kStep, 1, {}});
  double t = 0.0;
  const auto step = [&] {
    effect.step(Integrator::euler, kStep);
    t += kStep;
  };
  arena().execute([&] {
    while (t < kWarmUp) step();
  });
  const std::uint64_t spawned = effect.spawned(), dropped = effect.overflowed();
  for (auto _ : state) arena().execute(step);
  benchmark::DoNotOptimize(effect.alive());
  const auto steps = static_cast<double>(state.iterations());
  state.counters["sparks"] = static_cast<double>(effect.system(1)->pool().alive());
  state.counters["capacity"] = static_cast<double>(effect.system(1)->pool().capacity());
  state.counters["spawned/step"] = static_cast<double>(effect.spawned() - spawned) / steps;
  state.counters["dropped/step"] = static_cast<double>(effect.overflowed() - dropped) / steps;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * effect.alive()));
}

const int registered = (benchmark::RegisterBenchmark("W2/fireworks/1000000", w2_fireworks_step)
                            ->Unit(benchmark::kMillisecond)
                            ->UseRealTime(),
                        0);

}  // namespace
}  // namespace plume::bench
