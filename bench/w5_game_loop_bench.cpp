// W5 game loop: the 60 Hz loop of effects/examples/game_loop_demo.hpp (snow, a campfire, a
// moving smoke plume and fireworks triggered every half second, ~200,000 live particles),
// after a 16 s warm-up. Time per frame (triggers, moves, the camera and World::advance's
// four steps); p50 and p99 of the frames as counters, and the heap allocations per frame
// counted by the test suite's allocation counter (the binary links --wrap=malloc).
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "bench/bench_arena.hpp"
#include "effects/examples/game_loop_demo.hpp"
#include "tests/core/allocation_counter.hpp"

namespace plume::bench {
namespace {

constexpr std::size_t kFrames = 600;  // 10 s of game time

void w5_game_loop(benchmark::State& state) {
  GameLoopDemo demo(0, &arena());
  demo.warm_up();
  std::vector<double> milliseconds;
  milliseconds.reserve(kFrames);
  const std::size_t allocations = test_support::heap_allocations();
  for (auto _ : state) {
    const auto started = std::chrono::steady_clock::now();
    demo.frame();
    milliseconds.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
  }
  const auto frames = static_cast<double>(state.iterations());
  state.counters["allocations/frame"] = static_cast<double>(test_support::heap_allocations() - allocations) / frames;
  state.counters["p50_ms"] = percentile(milliseconds, 0.50);
  state.counters["p99_ms"] = percentile(milliseconds, 0.99);
  state.counters["live"] = static_cast<double>(demo.world().alive());
}
BENCHMARK(w5_game_loop)->Name("W5/game_loop")->Iterations(kFrames)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace plume::bench
