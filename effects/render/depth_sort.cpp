#include "effects/render/depth_sort.hpp"

#include <algorithm>

#include "core/parallel.hpp"

namespace plume {
namespace {

constexpr int kDigits = 256;
// Keys per chunk: large enough that a chunk's 256 counters are cheap beside its keys,
// small enough that a million keys make sixteen tasks to share out.
constexpr std::size_t kChunk = 65536;

}  // namespace

void DepthSort::sort(std::span<std::uint64_t> keys) {
  const std::size_t n = keys.size();
  if (n < 2) return;
  if (scratch_.size() < n) scratch_.resize(n);
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  counts_.resize(chunks * kDigits);

  std::uint64_t* from = keys.data();
  std::uint64_t* to = scratch_.data();
  std::uint32_t* counts = counts_.data();
  for (int shift = 32; shift < 64; shift += 8) {
    parallel_blocks(chunks, 1, [=](std::size_t first, std::size_t last) {
      for (std::size_t c = first; c < last; ++c) {
        std::uint32_t* count = counts + c * kDigits;
        std::fill_n(count, kDigits, 0u);
        const std::size_t end = std::min(n, (c + 1) * kChunk);
        for (std::size_t i = c * kChunk; i < end; ++i) ++count[(from[i] >> shift) & 0xff];
      }
    });
    // Digit by digit, chunk by chunk: each chunk's first slot for each digit.
    std::uint32_t next = 0;
    bool one_digit = false;
    for (int d = 0; d < kDigits; ++d) {
      const std::uint32_t start = next;
      for (std::size_t c = 0; c < chunks; ++c) {
        const std::uint32_t count = counts[c * kDigits + static_cast<std::size_t>(d)];
        counts[c * kDigits + static_cast<std::size_t>(d)] = next;
        next += count;
      }
      if (next - start == n) one_digit = true;
    }
    if (one_digit) continue;  // every key has this digit: the pass would move nothing
    parallel_blocks(chunks, 1, [=](std::size_t first, std::size_t last) {
      for (std::size_t c = first; c < last; ++c) {
        std::uint32_t* slot = counts + c * kDigits;
        const std::size_t end = std::min(n, (c + 1) * kChunk);
        for (std::size_t i = c * kChunk; i < end; ++i) to[slot[(from[i] >> shift) & 0xff]++] = from[i];
      }
    });
    std::swap(from, to);
  }
  if (from != keys.data()) std::copy_n(from, n, keys.data());
}

}  // namespace plume
