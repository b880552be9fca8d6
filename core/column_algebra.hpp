#pragma once
// Solver arithmetic on ColumnState: every operation is a loop over particle blocks, run by
// the Executor (serially inside one chunk, or in parallel over a pool), and within a block a
// unit-stride loop per column that the compiler vectorises.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "core/column_state.hpp"
#include "core/parallel.hpp"

namespace plume {

template <class Scalar, class Executor>
struct ColumnAlgebra {
  using State = ColumnState<Scalar>;

  static void resize(State& s, std::size_t dimension) { s.resize(dimension / State::kColumns); }

  static void copy(State& y, const State& x) {
    Executor::blocks(x.size(), kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t c = 0; c < State::kColumns; ++c) {
        std::copy(x.column(c) + b, x.column(c) + e, y.column(c) + b);
      }
    });
  }

  // y = x + sum_j a_j k_j in one pass: each column is read once per term and written once.
  template <std::size_t M>
  static void combine(State& y, const State& x, const std::array<double, M>& a,
                      const std::array<const State*, M>& k) {
    std::array<Scalar, M> coef;
    for (std::size_t j = 0; j < M; ++j) coef[j] = Scalar(a[j]);
    Executor::blocks(x.size(), kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t c = 0; c < State::kColumns; ++c) {
        const Scalar* xs = x.column(c);
        Scalar* ys = y.column(c);
        std::array<const Scalar*, M> ks;
        for (std::size_t j = 0; j < M; ++j) ks[j] = k[j]->column(c);
        for (std::size_t i = b; i < e; ++i) {
          Scalar sum = 0;
          for (std::size_t j = 0; j < M; ++j) sum += coef[j] * ks[j][i];
          ys[i] = xs[i] + sum;
        }
      }
    });
  }

  // y[py] += a k[pk] for the position or velocity half (the drift and kick of symplectic
  // solvers).
  static void add_part(State& y, Part py, double a, const State& k, Part pk) {
    const auto dst = State::columns_of(py);
    const auto src = State::columns_of(pk);
    const Scalar s = Scalar(a);
    Executor::blocks(y.size(), kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t c = 0; c < dst[1] - dst[0]; ++c) {
        Scalar* ys = y.column(dst[0] + c);
        const Scalar* ks = k.column(src[0] + c);
        for (std::size_t i = b; i < e; ++i) ys[i] += s * ks[i];
      }
    });
  }

  static Scalar max_abs(const State& x) {
    Scalar m = 0;
    for (std::size_t c = 0; c < State::kColumns; ++c) {
      for (std::size_t i = 0; i < x.size(); ++i) m = std::max(m, std::abs(x.column(c)[i]));
    }
    return m;
  }
};

}  // namespace plume
