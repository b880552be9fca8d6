#pragma once
// NeighbourGrid: every particle's neighbours within a radius r, found the same way at any
// thread count.
//
// A uniform grid of cubic cells at least r wide covers the particles' bounding box, so the
// neighbours of a particle lie in its own cell and the 26 around it. Cells are numbered
// x-fastest (c = ix + nx (iy + ny iz)), which makes the three cells ix-1..ix+1 of one row a
// single run of the sorted order: a particle's candidates are 9 runs, not 27 cells.
//
// build() is a counting sort of the particle indices by cell, in parallel phases:
//   bounds    the live particles' box (min and max are exact, so any split gives the same box);
//   cells     each particle's cell, clamped into the grid (a non-finite position lands in a
//             border cell and, since every comparison with NaN fails, meets no neighbour);
//   count     kSortBlocks fixed blocks of particles, each counting its cells into its own
//             histogram: a fixed number of blocks, not one per thread, so nothing depends on
//             how many threads run them;
//   offsets   one prefix sum over (cell, block): block b's particles of cell c start where
//             block b-1's end, so within a cell particles stay in index order;
//   place     each block writes its particles' indices to their slots; with keys, each cell's
//             run is then sorted by key; each slot then gathers its position.
// Integers add exactly, so the sorted order is a pure function of the positions.
//
// The visit is a gather: each particle walks its 9 runs in a fixed order and accumulates into
// its own outputs, so no two tasks write one place and every sum adds in one order. No
// atomics, no scatter: bit-identical at 1, 2 or 7 threads.
//
// The grid has at most max(capacity, kMinCells) cells. When the box would need more cells of
// width r (a stray particle far away), the cells are made wider: still correct, since a pair
// within r is still in adjacent cells, only with more candidates to test. reserve() sizes
// every buffer once; build() and the visits never allocate.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/aligned_buffer.hpp"
#include "core/parallel.hpp"

namespace plume {

// Positions of n particles, column by column, and optionally a key each (a pool's serials).
// With keys, the particles of a cell are in key order instead of index order, so every visit
// is the same whatever order the pool holds its particles in: reordering the pool for
// locality (ParticlePool::permute) changes no result.
struct PositionColumns {
  std::size_t n = 0;
  const float* x = nullptr;
  const float* y = nullptr;
  const float* z = nullptr;
  const std::uint64_t* key = nullptr;  // distinct keys, or null for index order
};

class NeighbourGrid {
 public:
  // The count phase's fixed number of blocks: enough tasks for 8 threads, few enough that
  // their histograms (kSortBlocks ints a cell) stay a small part of the grid's memory.
  static constexpr std::size_t kSortBlocks = 8;
  // Small pools still get a grid fine enough to separate their clusters.
  static constexpr std::size_t kMinCells = 4096;
  // A visit costs hundreds of nanoseconds a particle (tens of neighbours, ~200 candidates):
  // 256 particles are tens of microseconds a task.
  static constexpr std::size_t kVisitGrain = 256;
  // The scan reads whole groups of 4 slots; the sorted positions have 3 more.
  static constexpr std::size_t kScanPad = 3;

  // Sizes the grid for up to `capacity` particles. Allocates; call it outside the step.
  void reserve(std::size_t capacity);
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }

  // Sorts the particles [0, p.n) by cell for neighbours within `radius` (> 0). p.n must not
  // exceed capacity(). Runs in the caller's task arena.
  void build(const PositionColumns& p, float radius);

  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  [[nodiscard]] float radius() const noexcept { return radius_; }
  [[nodiscard]] float cell_width() const noexcept { return cell_; }
  [[nodiscard]] std::size_t cell_count() const noexcept { return dims_[0] * dims_[1] * dims_[2]; }

  // The sorted order: the particle index at each slot. Permuting a pool by it
  // (ParticlePool::permute) puts every cell's particles next to each other in every column.
  [[nodiscard]] std::span<const std::uint32_t> order() const noexcept { return {order_.data(), n_}; }
  // Says the pool was just permuted by order(): the particle at slot s is now index s.
  void follow_permuted_pool();

  // Calls fn(i, slot) once for every particle i, in parallel blocks of the sorted order
  // (neighbouring particles together, for the cache); `slot` is what for_each_neighbour takes.
  template <class Fn>
  void for_each_particle(Fn&& fn) const {
    parallel_blocks(n_, kVisitGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t s = b; s < e; ++s) fn(static_cast<std::size_t>(order_[s]), s);
    });
  }

  // Calls visit(j, dx, dy, dz, r2) for every other particle j with r2 = |x_j - x_i|^2 < r^2,
  // where (dx, dy, dz) = x_j - x_i and i is the particle at `slot`; always in the same order.
  template <class Visit>
  void for_each_neighbour(std::size_t slot, Visit&& visit) const {
    const std::uint32_t c = slot_cell_[slot];
    const std::size_t nx = dims_[0], ny = dims_[1];
    visit_runs(sx_[slot], sy_[slot], sz_[slot], {c % nx, (c / nx) % ny, c / (nx * ny)}, slot, visit);
  }

  // How many slots for_each_neighbour(slot, ...) tests against r: its candidates, the 9 runs'
  // lengths (what the benchmarks report beside the pairs within r).
  [[nodiscard]] std::size_t candidates(std::size_t slot) const {
    const std::uint32_t c = slot_cell_[slot];
    const std::size_t nx = dims_[0], ny = dims_[1];
    std::size_t count = 0;
    for_each_run({c % nx, (c / nx) % ny, c / (nx * ny)}, [&](std::uint32_t begin, std::uint32_t end) { count += end - begin; });
    return count;
  }

  // The same for any point p, particles at p included: visit(j, dx, dy, dz, r2) with
  // (dx, dy, dz) = x_j - p. A point outside the particles' box is clamped to its border
  // cells, which still hold every particle within r of it (clamping never moves two cells
  // further apart).
  template <class Visit>
  void for_each_near(float px, float py, float pz, Visit&& visit) const {
    visit_runs(px, py, pz, {axis_cell(px, 0), axis_cell(py, 1), axis_cell(pz, 2)}, n_, visit);
  }

 private:
  // The cell of coordinate v along axis a: floor((v - origin) / w), clamped into the grid;
  // NaN fails the comparison and lands in cell 0.
  [[nodiscard]] std::size_t axis_cell(float v, std::size_t a) const noexcept {
    const float c = std::floor((v - origin_[a]) * inv_cell_);
    const float top = static_cast<float>(dims_[a] - 1);
    return c >= 0.0f ? static_cast<std::size_t>(c < top ? c : top) : 0;
  }

  // Calls run(begin, end) for the slots of the 9 runs of cells around `cell` (3 x 3 rows of
  // 3), in z, y, x order.
  template <class Run>
  void for_each_run(std::array<std::size_t, 3> cell, Run&& run) const {
    const std::size_t nx = dims_[0], ny = dims_[1], nz = dims_[2];
    const auto [ix, iy, iz] = cell;
    const std::size_t x0 = ix > 0 ? ix - 1 : 0, x1 = ix + 1 < nx ? ix + 1 : ix;
    for (std::size_t z = iz > 0 ? iz - 1 : 0; z <= iz + 1 && z < nz; ++z) {
      for (std::size_t y = iy > 0 ? iy - 1 : 0; y <= iy + 1 && y < ny; ++y) {
        const std::size_t row = nx * (y + ny * z);
        run(cell_start_[row + x0], cell_start_[row + x1 + 1]);
      }
    }
  }

  // Candidates within r wait in a buffer of kKept slots, filled across runs and visited when
  // full and at the end: one loop of visits a particle, not one a run.
  static constexpr std::uint32_t kKept = 128;
  struct Kept {
    std::uint32_t slot[kKept + 4];
    std::uint32_t count = 0;
  };

  // Visits the particles within r of (xi, yi, zi) in the 9 runs around `cell`, in slot
  // order, skipping `skip`.
  template <class Visit>
  void visit_runs(float xi, float yi, float zi, std::array<std::size_t, 3> cell, std::size_t skip,
                  Visit& visit) const {
    const float r2_max = radius_ * radius_;
    Kept kept;
    const auto flush = [&] {
      for (std::uint32_t k = 0; k < kept.count; ++k) {
        const std::uint32_t s = kept.slot[k];
        if (s != skip) {
          const float dx = sx_[s] - xi, dy = sy_[s] - yi, dz = sz_[s] - zi;
          visit(static_cast<std::size_t>(order_[s]), dx, dy, dz, dx * dx + dy * dy + dz * dz);
        }
      }
      kept.count = 0;
    };
    for_each_run(cell,
                 [&](std::uint32_t begin, std::uint32_t end) { scan_run(begin, end, xi, yi, zi, r2_max, kept, flush); });
    flush();
  }

  // For each 4-bit mask: the lanes set, in order (the rest 0), and how many.
  static constexpr auto kPackedLanes = [] {
    std::array<std::array<std::uint8_t, 4>, 16> lanes{};
    for (std::uint32_t m = 0; m < 16; ++m) {
      std::uint8_t n = 0;
      for (std::uint8_t k = 0; k < 4; ++k) {
        if ((m >> k) & 1u) lanes[m][n++] = k;
      }
    }
    return lanes;
  }();
  static constexpr std::array<std::uint8_t, 16> kLaneCount{0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};

  // The lanes of a group of four that lie inside a run with 0, 1, 2, 3 or 4+ slots left.
  static constexpr std::array<std::uint32_t, 5> kInside{0x0, 0x1, 0x3, 0x7, 0xf};

  // Adds the slots [t, end) within r of (xi, yi, zi) to `kept`, in slot order. Four
  // candidates are tested at once, branch-free: their |x_j - x_i|^2 (the same IEEE
  // operations, in the same order, as the scalar visit gets) compared with r^2 gives a 4-bit
  // mask, and only its set lanes are kept. Most candidates fail, so one branch each would
  // mispredict as often as it is taken. The last group reads up to 3 slots past the run (the
  // columns are padded) and masks them off.
  template <class Flush>
  void scan_run(std::uint32_t t, std::uint32_t end, float xi, float yi, float zi, float r2_max, Kept& kept,
                Flush& flush) const {
#if defined(__SSE2__)
    const __m128 px = _mm_set1_ps(xi), py = _mm_set1_ps(yi), pz = _mm_set1_ps(zi), limit = _mm_set1_ps(r2_max);
    for (; t < end; t += 4) {
      if (kept.count > kKept - 4) flush();
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(sx_.data() + t), px);
      const __m128 dy = _mm_sub_ps(_mm_loadu_ps(sy_.data() + t), py);
      const __m128 dz = _mm_sub_ps(_mm_loadu_ps(sz_.data() + t), pz);
      const __m128 r2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      const auto mask = static_cast<std::uint32_t>(_mm_movemask_ps(_mm_cmplt_ps(r2, limit))) &
                        kInside[std::min<std::uint32_t>(end - t, 4)];
      // Left-pack the group's kept slots: four stores that do not depend on one another, and
      // one add carried to the next group.
      for (std::uint32_t k = 0; k < 4; ++k) kept.slot[kept.count + k] = t + kPackedLanes[mask][k];
      kept.count += kLaneCount[mask];
    }
#else
    for (; t < end; ++t) {
      if (kept.count == kKept) flush();
      const float dx = sx_[t] - xi, dy = sy_[t] - yi, dz = sz_[t] - zi;
      if (dx * dx + dy * dy + dz * dz < r2_max) kept.slot[kept.count++] = t;
    }
#endif
  }

  void find_bounds(const PositionColumns& p);
  void find_cells(const PositionColumns& p);
  void count_cells();
  void prefix_offsets();
  void place(const PositionColumns& p);
  void sort_cells_by_key(const std::uint64_t* key);
  [[nodiscard]] std::size_t block_begin(std::size_t b) const noexcept { return n_ * b / kSortBlocks; }

  std::size_t capacity_ = 0;
  std::size_t max_cells_ = 0;
  std::size_t n_ = 0;
  float radius_ = 0.0f;
  float cell_ = 0.0f;
  float inv_cell_ = 0.0f;
  std::array<float, 3> origin_{};
  std::array<std::size_t, 3> dims_{1, 1, 1};
  AlignedBuffer<std::uint32_t> cell_of_;      // by particle index
  AlignedBuffer<std::uint32_t> histogram_;    // kSortBlocks x cells, then each block's next slot
  AlignedBuffer<std::uint32_t> cell_start_;   // cells + 1: where each cell's run begins
  AlignedBuffer<std::uint32_t> order_;        // by slot: the particle index
  AlignedBuffer<std::uint32_t> slot_cell_;    // by slot: the cell
  AlignedBuffer<float> sx_, sy_, sz_;         // by slot: the position, for a contiguous scan (+ kScanPad)
  AlignedBuffer<std::uint64_t> range_total_;  // the offsets phase's per-range sums
  std::array<std::array<float, 6>, kSortBlocks> block_bounds_{};
};

}  // namespace plume
