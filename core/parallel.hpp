#pragma once
// The one shape of every parallel loop in Plume: a tbb::parallel_for over a blocked range
// of indices with a grain size chosen (and justified) where the loop is written. Blocks are
// independent and write disjoint outputs, so results never depend on how TBB splits the
// range or how many threads run it. Threads come from the caller's tbb::task_arena. A run of
// many short passes (the implicit spring solve) holds the arena's threads in a PassTeam
// instead (core/pass_team.hpp), with the same rule for its blocks.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>

namespace plume {

// Streaming column arithmetic: 4096 floats are 16 KiB a column, enough work to hide the
// task overhead (~1 us) behind ~10 us of memory traffic, small enough to balance 1M items.
inline constexpr std::size_t kStreamGrain = 4096;

// Runs fn(begin, end) over [0, n) in blocks of at least `grain`.
template <class Fn>
void parallel_blocks(std::size_t n, std::size_t grain, Fn&& fn) {
  if (n == 0) return;
  if (n <= grain) {
    fn(std::size_t{0}, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) { fn(r.begin(), r.end()); });
}

// Executors choose how an algebra or a system runs its loops: Serial inside a cache-sized
// chunk that one task owns, Parallel over a whole pool.
struct SerialExecutor {
  template <class Fn>
  static void blocks(std::size_t n, std::size_t /*grain*/, Fn&& fn) {
    if (n != 0) fn(std::size_t{0}, n);
  }
};
struct ParallelExecutor {
  template <class Fn>
  static void blocks(std::size_t n, std::size_t grain, Fn&& fn) {
    parallel_blocks(n, grain, fn);
  }
};

}  // namespace plume
