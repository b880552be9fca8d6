// plume_bench: every Plume workload (W1-W6 of the design notes) in one binary, so that the
// ratios between them are measured side by side in one run.
//   --threads=T   run the simulation in a task arena of T threads (default: all cores)
#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "bench/bench_arena.hpp"

namespace plume::bench {

tbb::task_arena& arena() {
  static tbb::task_arena instance(thread_count());
  return instance;
}

int& thread_count() {
  static int threads = tbb::task_arena::automatic;
  return threads;
}

}  // namespace plume::bench

int main(int argc, char** argv) {
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--threads=", 10) == 0) {
      plume::bench::thread_count() = std::atoi(argv[i] + 10);
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("threads", std::to_string(plume::bench::arena().max_concurrency()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
