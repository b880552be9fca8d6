#pragma once
// oneTBB's task_arena, declared as oneTBB 2021 declares it, so that WorldOptions can take
// the host's arena without the public headers pulling in oneTBB's 400 headers. Plume's own
// sources include the real <tbb/task_arena.h> beside this, so a oneTBB whose layout differs
// fails Plume's build rather than a host's.
namespace tbb {
namespace detail::d1 {
class task_arena;
}  // namespace detail::d1
inline namespace v1 {
using detail::d1::task_arena;
}  // namespace v1
}  // namespace tbb
