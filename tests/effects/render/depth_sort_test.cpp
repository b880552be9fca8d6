#include "effects/render/depth_sort.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace plume {
namespace {

// Keys as the renderer makes them: a depth key above, the index below. Few distinct depths,
// so ties are many and stability shows.
std::vector<std::uint64_t> keys(std::size_t n, std::uint32_t depths) {
  std::vector<std::uint64_t> out(n);
  std::uint64_t state = 88172645463325252ull;
  for (std::size_t i = 0; i < n; ++i) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    out[i] = (std::uint64_t{static_cast<std::uint32_t>(state % depths) * 2654435761u} << 32) | i;
  }
  return out;
}

TEST(DepthSort, EqualsAFullSortOfTheKeysAtAnyThreadCount) {
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1000}, std::size_t{300001}}) {
    const std::vector<std::uint64_t> input = keys(n, 5000);
    std::vector<std::uint64_t> expected = input;
    std::sort(expected.begin(), expected.end());
    for (const int threads : {1, 4}) {
      std::vector<std::uint64_t> sorted = input;
      DepthSort sort;
      tbb::task_arena(threads).execute([&] { sort.sort(sorted); });
      EXPECT_EQ(sorted, expected) << n << " keys on " << threads << " threads";
    }
  }
}

TEST(DepthSort, KeysThatShareEveryDigitButOneStillSort) {
  std::vector<std::uint64_t> input = {(7ull << 32) | 0, (3ull << 32) | 1, (7ull << 32) | 2, (1ull << 32) | 3};
  DepthSort sort;
  sort.sort(input);
  EXPECT_EQ(input, (std::vector<std::uint64_t>{(1ull << 32) | 3, (3ull << 32) | 1, (7ull << 32) | 0, (7ull << 32) | 2}));
}

}  // namespace
}  // namespace plume
