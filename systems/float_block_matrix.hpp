#pragma once
// A block system in single precision, for the multigrid preconditioner
// (aggregation_multigrid.hpp): the same block compressed rows as BlockSparseMatrix, with
// each vector as four floats a block row (the fourth zero). A block keeps its upper triangle
// (systems/symmetric_block.hpp) in four floats a half, 32 bytes where a full 3x3 block of
// doubles takes 72. A block times a vector is three 4-wide multiplies and adds of lane
// rotations:
//   A x = d * x + o * (x1, x2, x0) + (a02, a01, a12) * (x2, x0, x1).
//
// A preconditioner only has to approximate A: its rounding changes how many iterations
// conjugate gradient takes, not the system it solves, which stays in double.
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "systems/block_pattern.hpp"
#include "systems/symmetric_block.hpp"

namespace plume {

struct FloatBlockMatrix : BlockPattern {
  using Row = Eigen::Vector4f;  // x, y, z of one block row, and a zero

  using Block = SymmetricBlock<Row>;

  std::vector<Block> blocks;

  // Sets the pattern (BlockPattern::set_pattern, or a copy of another's) with zero blocks.
  template <class ColumnsOf>
  void set_pattern(std::size_t rows, ColumnsOf&& columns_of) {
    BlockPattern::set_pattern(rows, columns_of);
    blocks.assign(column.size(), Block{});
  }
  void set_pattern(const BlockPattern& p) {
    static_cast<BlockPattern&>(*this) = p;
    blocks.assign(column.size(), Block{});
  }

  // The row (x, y, z, 0) of three doubles, built in a register: a row assembled in memory by
  // three narrow stores and read back by one wide load stalls on the failed forwarding.
  [[gnu::always_inline]] static Row row_of(const double* xyz) noexcept {
    Row out;
#if defined(__SSE2__)
    const __m128 xy = _mm_cvtpd_ps(_mm_loadu_pd(xyz));
    const __m128 z = _mm_cvtpd_ps(_mm_load_sd(xyz + 2));
    _mm_storeu_ps(out.data(), _mm_movelh_ps(xy, z));
#else
    out << static_cast<float>(xyz[0]), static_cast<float>(xyz[1]), static_cast<float>(xyz[2]), 0.0f;
#endif
    return out;
  }

  // (A x) of block row i.
  [[nodiscard, gnu::always_inline]] Row row_times(std::size_t i, const Row* x) const noexcept {
    Row sum = Row::Zero();
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) sum += times(blocks[k], x[column[k]]);
    return sum;
  }

  [[gnu::always_inline]] static Row times(const Block& b, const Row& x) noexcept {
#if defined(__SSE2__)
    const __m128 v = _mm_loadu_ps(x.data());
    const __m128 o = _mm_loadu_ps(b.off.data());
    const __m128 x_left = _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 0, 2, 1));   // x1, x2, x0, 0
    const __m128 x_right = _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 1, 0, 2));  // x2, x0, x1, 0
    const __m128 o_right = _mm_shuffle_ps(o, o, _MM_SHUFFLE(3, 1, 0, 2));  // a02, a01, a12, 0
    const __m128 y = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_loadu_ps(b.diagonal.data()), v), _mm_mul_ps(o, x_left)),
                                _mm_mul_ps(o_right, x_right));
    Row out;
    _mm_storeu_ps(out.data(), y);
    return out;
#else
    return b.diagonal.cwiseProduct(x) + b.off.cwiseProduct(Row(x[1], x[2], x[0], 0.0f)) +
           Row(b.off[2], b.off[0], b.off[1], 0.0f).cwiseProduct(Row(x[2], x[0], x[1], 0.0f));
#endif
  }
};

}  // namespace plume
