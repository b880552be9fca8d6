#pragma once
// The pattern of a sparse matrix of 3x3 blocks, one block row per particle (block
// compressed rows): where each row's blocks are and which column each stands in. The
// implicit spring step's double system (block_sparse_matrix.hpp) and the multigrid's single
// precision levels (float_block_matrix.hpp) share it.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace plume {

struct BlockPattern {
  std::vector<std::uint32_t> row_start;  // block row -> its first block; rows() + 1 entries
  std::vector<std::uint32_t> column;     // block -> its block column, ascending along a row
  std::vector<std::uint32_t> diagonal;   // block row -> index of its diagonal block

  [[nodiscard]] std::size_t rows() const noexcept { return diagonal.size(); }

  // Sets the pattern from each block row's sorted, distinct columns (the row's own among
  // them). columns_of(i) returns a range of std::uint32_t.
  template <class ColumnsOf>
  void set_pattern(std::size_t rows, ColumnsOf&& columns_of) {
    row_start.assign(1, 0);
    column.clear();
    diagonal.assign(rows, 0);
    for (std::size_t i = 0; i < rows; ++i) {
      for (std::uint32_t j : columns_of(i)) {
        if (j == i) diagonal[i] = static_cast<std::uint32_t>(column.size());
        column.push_back(j);
      }
      row_start.push_back(static_cast<std::uint32_t>(column.size()));
    }
  }
};

}  // namespace plume
