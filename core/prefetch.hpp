#pragma once
// Software prefetch of a run of columns. A chunked step does its work in several passes
// over data in cache; only the first pass touches memory, and while the later passes
// compute the memory bus sits idle. Asking for the next chunk's lines at the start of this
// one overlaps its fetch with this chunk's compute. A prefetch changes no value.
#include <cstddef>

#include "core/aligned_buffer.hpp"

namespace plume {

// Prefetches [p, p + count) into L2 (locality 2), for writing when `write` (the step
// updates its state in place: owning the line up front saves the upgrade later).
template <bool kWrite, class T>
inline void prefetch_run(const T* p, std::size_t count) noexcept {
  const char* bytes = reinterpret_cast<const char*>(p);
  const std::size_t size = count * sizeof(T);
  for (std::size_t offset = 0; offset < size; offset += kCacheLine) {
    __builtin_prefetch(bytes + offset, kWrite ? 1 : 0, 2);
  }
}

}  // namespace plume
