#pragma once
// A block system in single precision, for the multigrid preconditioner
// (aggregation_multigrid.hpp): the same block compressed rows as BlockSparseMatrix, with
// each 3x3 block kept as three columns of four floats (the fourth zero) and each vector as
// four floats a block row. A block times a vector is then three 4-wide multiplies and adds,
// where a double 3x3 block takes nine scalar ones, and a block is 48 bytes instead of 72.
//
// A preconditioner only has to approximate A: its rounding changes how many iterations
// conjugate gradient takes, not the system it solves, which stays in double.
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "systems/block_pattern.hpp"

namespace plume {

struct FloatBlockMatrix : BlockPattern {
  using Block = Eigen::Matrix<float, 4, 3>;  // row 3 is zero
  using Row = Eigen::Vector4f;               // x, y, z of one block row, and a zero

  std::vector<Block> blocks;

  // Sets the pattern (BlockPattern::set_pattern, or a copy of another's) with zero blocks.
  template <class ColumnsOf>
  void set_pattern(std::size_t rows, ColumnsOf&& columns_of) {
    BlockPattern::set_pattern(rows, columns_of);
    blocks.assign(column.size(), Block::Zero());
  }
  void set_pattern(const BlockPattern& p) {
    static_cast<BlockPattern&>(*this) = p;
    blocks.assign(column.size(), Block::Zero());
  }

  // (A x) of block row i.
  [[nodiscard, gnu::always_inline]] Row row_times(std::size_t i, const Row* x) const noexcept {
    Row sum = Row::Zero();
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) sum += times(blocks[k], x[column[k]]);
    return sum;
  }

  [[gnu::always_inline]] static Row times(const Block& b, const Row& x) noexcept {
    return b.col(0) * x[0] + b.col(1) * x[1] + b.col(2) * x[2];
  }
  static Block padded(const Eigen::Matrix3d& m) noexcept {
    Block b = Block::Zero();
    b.topRows<3>() = m.cast<float>();
    return b;
  }
};

}  // namespace plume
