#pragma once
// The task arena every benchmark runs its simulation in, sized by --threads.
#include <tbb/task_arena.h>

namespace plume::bench {

int& thread_count();
tbb::task_arena& arena();

}  // namespace plume::bench
