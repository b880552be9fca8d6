#pragma once
// Solver arithmetic on ColumnState: every operation is a loop over particle blocks, run by
// the Executor (serially inside one chunk, or in parallel over a pool), and within a block a
// unit-stride loop per column that the compiler vectorises.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <span>

#include "core/column_state.hpp"
#include "core/max_or_nan.hpp"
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

  // y = x + h sum_j a_j k_j for a number of terms known only at run time (a row of a
  // Butcher tableau). The sum builds up in a tile of kTile entries, one unit-stride pass per
  // term, and is added to x at the end; a tile is written only after all of it was read, so
  // y may be x or one of the k.
  static void combine_n(State& y, const State& x, double h, std::span<const double> a,
                        std::span<const State* const> k) {
    const Scalar scale = Scalar(h);
    Executor::blocks(x.size(), kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t c = 0; c < State::kColumns; ++c) {
        const Scalar* xs = x.column(c);
        Scalar* ys = y.column(c);
        for (std::size_t t = b; t < e; t += kTile) {
          const std::size_t n = std::min(kTile, e - t);
          std::array<Scalar, kTile> sum{};
          for (std::size_t j = 0; j < a.size(); ++j) {
            const Scalar aj = Scalar(a[j]);
            const Scalar* ks = k[j]->column(c) + t;
            for (std::size_t i = 0; i < n; ++i) sum[i] += aj * ks[i];
          }
          for (std::size_t i = 0; i < n; ++i) ys[t + i] = xs[t + i] + scale * sum[i];
        }
      }
    });
  }

  // max_i |v_i| / (atol + rtol |x_i|), as EigenAlgebra::scaled_norm.
  static double scaled_norm(const State& v, const State& x, double atol, double rtol) {
    return reduce_max(v.size(), [&](std::size_t c, std::size_t i) {
      return std::abs(double(v.column(c)[i])) / (atol + rtol * std::abs(double(x.column(c)[i])));
    });
  }

  // max_i |y_i - z_i| / (atol + rtol max(|x_i|, |y_i|)), as EigenAlgebra::error_ratio.
  static double error_ratio(const State& y, const State& z, const State& x, double atol, double rtol) {
    return reduce_max(y.size(), [&](std::size_t c, std::size_t i) {
      const double yi = y.column(c)[i];
      const double scale = atol + rtol * std::max(std::abs(double(x.column(c)[i])), std::abs(yi));
      return std::abs(yi - double(z.column(c)[i])) / scale;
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

 private:
  // combine_n's tile: 256 running sums stay in L1 while every term streams past them.
  static constexpr std::size_t kTile = 256;

  // The largest term(c, i) over every column and particle, NaN if any is. Blocks merge
  // their maxima through one atomic: a maximum is the same in any order, so the result
  // does not depend on the thread count.
  template <class Term>
  static double reduce_max(std::size_t n, Term term) {
    std::atomic<double> result{0.0};
    Executor::blocks(n, kStreamGrain, [&](std::size_t b, std::size_t e) {
      double block = 0.0;
      for (std::size_t c = 0; c < State::kColumns; ++c) {
        for (std::size_t i = b; i < e; ++i) block = max_or_nan(block, term(c, i));
      }
      double seen = result.load(std::memory_order_relaxed);
      while (!result.compare_exchange_weak(seen, max_or_nan(seen, block), std::memory_order_relaxed)) {
      }
    });
    return result.load(std::memory_order_relaxed);
  }
};

}  // namespace plume
