#pragma once
// A parallel, stable radix sort of 64-bit sort keys by their upper 32 bits (the renderer's
// back-to-front depth), the lower 32 (an index) riding along. Stability keeps equal depths
// in index order, so the result equals a full sort of the unique keys, and it is the same
// at any thread count: every chunk of the input counts its digits and scatters them to
// offsets fixed by the counts, in chunk order. Four passes of 8 bits, a pass skipped where
// every key shares its digit (the exponent byte of depths in one range, say).
#include <cstdint>
#include <span>
#include <vector>

namespace plume {

class DepthSort {
 public:
  // Sorts `keys` ascending by key >> 32, in the caller's task arena.
  void sort(std::span<std::uint64_t> keys);

 private:
  std::vector<std::uint64_t> scratch_;
  std::vector<std::uint32_t> counts_;  // per chunk, per digit; then each one's first slot
};

}  // namespace plume
