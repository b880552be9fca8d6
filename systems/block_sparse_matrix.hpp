#pragma once
// A sparse matrix of 3x3 blocks, one block row per particle (block compressed rows): the
// systems of the implicit spring step, where a particle's three rows couple to its spring
// neighbours' three columns. Storing a block per coupling, with one column index for nine
// values, keeps a row's products in registers (a 3x3 block times a 3-vector) and reads a
// third of the indices a scalar compressed-row matrix would.
//
// Vectors are flat doubles, three per block row (x, y, z of one particle). The products
// write disjoint rows, so they run in parallel and give the same bits at any thread count.
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "systems/block_pattern.hpp"

namespace plume {

struct BlockSparseMatrix : BlockPattern {
  using Block = Eigen::Matrix3d;

  std::vector<Block> blocks;

  // Sets the pattern (BlockPattern::set_pattern) and zeroes the blocks.
  template <class ColumnsOf>
  void set_pattern(std::size_t rows, ColumnsOf&& columns_of) {
    BlockPattern::set_pattern(rows, columns_of);
    blocks.assign(column.size(), Block::Zero());
  }

  // (A x) of block row i.
  [[nodiscard]] Eigen::Vector3d row_times(std::size_t i, const double* x) const noexcept {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      sum.noalias() += blocks[k] * Eigen::Map<const Eigen::Vector3d>(x + 3 * std::size_t{column[k]});
    }
    return sum;
  }

  // y = A x, in parallel over block rows.
  void multiply(const double* x, double* y) const;
};

}  // namespace plume
