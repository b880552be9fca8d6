#include "core/neighbours/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace plume {
namespace {

// Cells are a little wider than r, and at most kMaxAxisCells along an axis, so that rounding
// can never put a pair closer than r two cells apart: (x - origin) / w is off by at most
// 2^-24 (x - origin) / w + 2^-24 of its value, under 1.3e-4 of a cell for 2048 cells, while
// the margin below leaves two particles within r at most 1 - 9.8e-4 of a cell apart.
constexpr float kCellMargin = 1.0f + 0x1.0p-10f;
constexpr std::size_t kMaxAxisCells = 2048;

// Offsets phase: 16384 cells (8 histograms of 64 KiB) a task.
constexpr std::size_t kOffsetGrain = 16384;
// Key sort: a cell holds a few tens of particles at most in a well-sized grid; 4096 cells
// are tens of microseconds a task.
constexpr std::size_t kKeySortGrain = 4096;

}  // namespace

void NeighbourGrid::reserve(std::size_t capacity) {
  if (capacity > std::numeric_limits<std::uint32_t>::max() / 2) {
    throw std::length_error("a neighbour grid indexes particles with 32 bits");
  }
  capacity_ = capacity;
  max_cells_ = std::max(capacity, kMinCells);
  cell_of_.reset(capacity);
  order_.reset(capacity);
  slot_cell_.reset(capacity);
  sx_.reset(capacity + kScanPad);
  sy_.reset(capacity + kScanPad);
  sz_.reset(capacity + kScanPad);
  histogram_.reset(kSortBlocks * max_cells_);
  cell_start_.reset(max_cells_ + 1);
  range_total_.reset(max_cells_ / kOffsetGrain + 2);
}

void NeighbourGrid::build(const PositionColumns& p, float radius) {
  if (p.n > capacity_) throw std::length_error("more particles than the neighbour grid was reserved for");
  if (!(radius > 0.0f) || !std::isfinite(radius)) throw std::invalid_argument("a neighbour radius must be positive");
  n_ = p.n;
  radius_ = radius;
  find_bounds(p);
  find_cells(p);
  count_cells();
  prefix_offsets();
  place(p);
}

// The box of the finite positions, and the grid over it: cells of width r (with the
// rounding margin) unless that would need more cells than reserved, then wider ones.
void NeighbourGrid::find_bounds(const PositionColumns& p) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  parallel_blocks(kSortBlocks, 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t b = first; b < last; ++b) {
      std::array<float, 6> box{kInf, kInf, kInf, -kInf, -kInf, -kInf};
      const float* axes[3] = {p.x, p.y, p.z};
      for (std::size_t a = 0; a < 3; ++a) {
        for (std::size_t i = block_begin(b), e = block_begin(b + 1); i < e; ++i) {
          const float v = axes[a][i];
          if (std::isfinite(v)) {
            box[a] = std::min(box[a], v);
            box[3 + a] = std::max(box[3 + a], v);
          }
        }
      }
      block_bounds_[b] = box;
    }
  });
  std::array<float, 6> box{kInf, kInf, kInf, -kInf, -kInf, -kInf};
  for (const auto& b : block_bounds_) {
    for (std::size_t a = 0; a < 3; ++a) {
      box[a] = std::min(box[a], b[a]);
      box[3 + a] = std::max(box[3 + a], b[3 + a]);
    }
  }
  std::array<double, 3> extent{};
  double longest = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    const bool any = box[a] <= box[3 + a];
    origin_[a] = any ? box[a] : 0.0f;
    extent[a] = any ? static_cast<double>(box[3 + a]) - static_cast<double>(box[a]) : 0.0;
    longest = std::max(longest, extent[a]);
  }
  double width = std::max(static_cast<double>(radius_) * kCellMargin, longest / static_cast<double>(kMaxAxisCells - 1));
  const auto cells_at = [&](double w) {
    double cells = 1.0;
    for (std::size_t a = 0; a < 3; ++a) cells *= std::floor(extent[a] / w) + 1.0;
    return cells;
  };
  while (cells_at(width) > static_cast<double>(max_cells_)) width *= 1.25;
  cell_ = static_cast<float>(width);
  inv_cell_ = 1.0f / cell_;
  for (std::size_t a = 0; a < 3; ++a) dims_[a] = static_cast<std::size_t>(std::floor(extent[a] / width)) + 1;
}

// Each particle's cell, x fastest.
void NeighbourGrid::find_cells(const PositionColumns& p) {
  const std::size_t nx = dims_[0], ny = dims_[1];
  std::uint32_t* cell = cell_of_.data();
  parallel_blocks(n_, kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      cell[i] = static_cast<std::uint32_t>(axis_cell(p.x[i], 0) + nx * (axis_cell(p.y[i], 1) + ny * axis_cell(p.z[i], 2)));
    }
  });
}

// Block b counts its particles' cells into histogram row b.
void NeighbourGrid::count_cells() {
  const std::size_t cells = cell_count();
  parallel_blocks(kSortBlocks, 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t b = first; b < last; ++b) {
      std::uint32_t* row = histogram_.data() + b * cells;
      std::fill(row, row + cells, 0u);
      const std::uint32_t* cell = cell_of_.data();
      for (std::size_t i = block_begin(b), e = block_begin(b + 1); i < e; ++i) ++row[cell[i]];
    }
  });
}

// Exclusive prefix sum over (cell, block), cell-major: histogram[b][c] becomes the slot where
// block b's first particle of cell c goes, and cell_start[c] where cell c's run begins. Two
// passes over fixed ranges of cells: their totals, a serial scan of those, then the offsets.
void NeighbourGrid::prefix_offsets() {
  const std::size_t cells = cell_count();
  std::uint32_t* h = histogram_.data();
  const std::size_t ranges = (cells + kOffsetGrain - 1) / kOffsetGrain;
  parallel_blocks(ranges, 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t r = first; r < last; ++r) {
      std::uint64_t total = 0;
      for (std::size_t c = r * kOffsetGrain, e = std::min(cells, (r + 1) * kOffsetGrain); c < e; ++c) {
        for (std::size_t b = 0; b < kSortBlocks; ++b) total += h[b * cells + c];
      }
      range_total_[r] = total;
    }
  });
  std::uint64_t running = 0;
  for (std::size_t r = 0; r < ranges; ++r) {
    const std::uint64_t total = range_total_[r];
    range_total_[r] = running;
    running += total;
  }
  parallel_blocks(ranges, 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t r = first; r < last; ++r) {
      auto slot = static_cast<std::uint32_t>(range_total_[r]);
      for (std::size_t c = r * kOffsetGrain, e = std::min(cells, (r + 1) * kOffsetGrain); c < e; ++c) {
        cell_start_[c] = slot;
        for (std::size_t b = 0; b < kSortBlocks; ++b) {
          const std::uint32_t count = h[b * cells + c];
          h[b * cells + c] = slot;
          slot += count;
        }
      }
    }
  });
  cell_start_[cells] = static_cast<std::uint32_t>(n_);
}

// Block b walks its particles in index order and takes the next slot of each one's cell;
// then every slot gathers its particle's cell and position. Placing writes one column at
// scattered slots, the gather reads four at scattered particles and writes in order: random
// reads overlap where random writes would each own a cache line first.
void NeighbourGrid::place(const PositionColumns& p) {
  const std::size_t cells = cell_count();
  const std::uint32_t* cell = cell_of_.data();
  parallel_blocks(kSortBlocks, 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t b = first; b < last; ++b) {
      std::uint32_t* next = histogram_.data() + b * cells;
      for (std::size_t i = block_begin(b), e = block_begin(b + 1); i < e; ++i) {
        order_[next[cell[i]]++] = static_cast<std::uint32_t>(i);
      }
    }
  });
  if (p.key != nullptr) sort_cells_by_key(p.key);
  parallel_blocks(n_, kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t s = b; s < e; ++s) {
      const std::uint32_t i = order_[s];
      slot_cell_[s] = cell[i];
      sx_[s] = p.x[i];
      sy_[s] = p.y[i];
      sz_[s] = p.z[i];
    }
  });
}

// Insertion sort of each cell's run by key: runs are short, and nearly sorted already when the
// pool was last permuted into cell order, where insertion sort does one comparison a particle.
void NeighbourGrid::sort_cells_by_key(const std::uint64_t* key) {
  parallel_blocks(cell_count(), kKeySortGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t c = b; c < e; ++c) {
      std::uint32_t* run = order_.data() + cell_start_[c];
      const std::size_t length = cell_start_[c + 1] - cell_start_[c];
      for (std::size_t k = 1; k < length; ++k) {
        const std::uint32_t index = run[k];
        const std::uint64_t at = key[index];
        std::size_t m = k;
        for (; m > 0 && key[run[m - 1]] > at; --m) run[m] = run[m - 1];
        run[m] = index;
      }
    }
  });
}

void NeighbourGrid::follow_permuted_pool() {
  parallel_blocks(n_, kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t s = b; s < e; ++s) order_[s] = static_cast<std::uint32_t>(s);
  });
}

}  // namespace plume
