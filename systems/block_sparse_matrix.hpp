#pragma once
// A sparse matrix of 3x3 blocks, one block row per particle (block compressed rows): the
// systems of the implicit spring step, where a particle's three rows couple to its spring
// neighbours' three columns. Storing a block per coupling, with one column index for nine
// values, keeps a row's products in registers (a 3x3 block times a 3-vector) and reads a
// third of the indices a scalar compressed-row matrix would.
//
// The spring systems' blocks are symmetric (every spring's coupling is a multiple of I plus
// one of u u^T), so a block keeps its upper triangle, 48 bytes where a full 3x3 block of
// doubles takes 72: a product streams the blocks through the cache, and its bytes are its
// cost.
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
  // A symmetric 3x3 block: its diagonal (a00, a11, a22) and off-diagonal (a01, a12, a02).
  struct Block {
    Eigen::Vector3d diagonal = Eigen::Vector3d::Zero();
    Eigen::Vector3d off = Eigen::Vector3d::Zero();

    // s I + c u u^T.
    static Block scaled_outer(double s, double c, const Eigen::Vector3d& u) noexcept {
      const Eigen::Vector3d cu = c * u;
      return {cu.cwiseProduct(u).array() + s, Eigen::Vector3d(cu[0] * u[1], cu[1] * u[2], cu[0] * u[2])};
    }
    // The upper triangle of m.
    static Block of(const Eigen::Matrix3d& m) noexcept {
      return {m.diagonal(), Eigen::Vector3d(m(0, 1), m(1, 2), m(0, 2))};
    }
    [[nodiscard]] Eigen::Matrix3d matrix() const noexcept {
      Eigen::Matrix3d m;
      m << diagonal[0], off[0], off[2], off[0], diagonal[1], off[1], off[2], off[1], diagonal[2];
      return m;
    }
    Block& operator+=(const Block& b) noexcept {
      diagonal += b.diagonal;
      off += b.off;
      return *this;
    }
    Block& operator-=(const Block& b) noexcept {
      diagonal -= b.diagonal;
      off -= b.off;
      return *this;
    }
    [[nodiscard]] Eigen::Vector3d times(const double* x) const noexcept {
      return {diagonal[0] * x[0] + off[0] * x[1] + off[2] * x[2], off[0] * x[0] + diagonal[1] * x[1] + off[1] * x[2],
              off[2] * x[0] + off[1] * x[1] + diagonal[2] * x[2]};
    }
  };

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
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) sum += blocks[k].times(x + 3 * std::size_t{column[k]});
    return sum;
  }

  // y = A x, in parallel over block rows.
  void multiply(const double* x, double* y) const;
};

}  // namespace plume
