#pragma once
// A sparse matrix of 3x3 blocks, one block row per particle (block compressed rows): the
// systems of the implicit spring step, where a particle's three rows couple to its spring
// neighbours' three columns. Storing a block per coupling, with one column index for nine
// values, keeps a row's products in registers (a 3x3 block times a 3-vector) and reads a
// third of the indices a scalar compressed-row matrix would.
//
// The spring systems' blocks are symmetric, so a block keeps its upper triangle
// (systems/symmetric_block.hpp): 48 bytes where a full 3x3 block of doubles takes 72.
//
// Vectors are flat doubles, three per block row (x, y, z of one particle). The products
// write disjoint rows, so they run in parallel and give the same bits at any thread count.
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "systems/block_pattern.hpp"
#include "systems/symmetric_block.hpp"

namespace plume {

struct BlockSparseMatrix : BlockPattern {
  // A symmetric block (systems/symmetric_block.hpp) of doubles.
  using Block = SymmetricBlock<Eigen::Vector3d>;

  std::vector<Block> blocks;

  // Sets the pattern (BlockPattern::set_pattern) and zeroes the blocks.
  template <class ColumnsOf>
  void set_pattern(std::size_t rows, ColumnsOf&& columns_of) {
    BlockPattern::set_pattern(rows, columns_of);
    blocks.assign(column.size(), Block{});
  }

  // (A x) of block row i.
  [[nodiscard]] Eigen::Vector3d row_times(std::size_t i, const double* x) const noexcept {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) sum += times(blocks[k], x + 3 * std::size_t{column[k]});
    return sum;
  }

  static Eigen::Vector3d times(const Block& b, const double* x) noexcept {
    return {b.diagonal[0] * x[0] + b.off[0] * x[1] + b.off[2] * x[2], b.off[0] * x[0] + b.diagonal[1] * x[1] + b.off[1] * x[2],
            b.off[2] * x[0] + b.off[1] * x[1] + b.diagonal[2] * x[2]};
  }

  // y = A x, in parallel over block rows.
  void multiply(const double* x, double* y) const;
};

}  // namespace plume
