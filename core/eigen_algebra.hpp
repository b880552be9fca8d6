#pragma once
// Solver arithmetic on a flat Eigen vector: the algebra of small double-precision systems
// (reference problems, accuracy studies). A second-order state of dimension 2m holds the
// positions in its first m entries and the velocities in the last m.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <utility>

#include "core/max_or_nan.hpp"
#include "core/ode_system.hpp"

namespace plume {

template <class Scalar>
struct EigenAlgebra {
  using State = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  static void resize(State& s, std::size_t dimension) {
    if (static_cast<std::size_t>(s.size()) != dimension) s.resize(static_cast<Eigen::Index>(dimension));
  }
  static void copy(State& y, const State& x) { y = x; }

  // y = x + sum_j a_j k_j, evaluated in one vectorised pass over the entries as
  // x + ((a_0 k_0 + a_1 k_1) + ...).
  template <std::size_t M>
  static void combine(State& y, const State& x, const std::array<double, M>& a,
                      const std::array<const State*, M>& k) {
    [&]<std::size_t... J>(std::index_sequence<J...>) {
      y = x + (... + (Scalar(a[J]) * *k[J]));
    }(std::make_index_sequence<M>{});
  }

  // y = x + h sum_j a_j k_j for a number of terms known only at run time (a row of a
  // Butcher tableau), as x + h ((a_0 k_0 + a_1 k_1) + ...). Up to kUnrolledTerms terms, as
  // every preset's rows are, it is one vectorised pass with the count fixed at compile
  // time; longer rows go entry by entry. Either way y may be x or one of the k.
  static void combine_n(State& y, const State& x, double h, std::span<const double> a,
                        std::span<const State* const> k) {
    if (combine_fixed_count(y, x, h, a, k, std::make_index_sequence<kUnrolledTerms>{})) return;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      Scalar sum = 0;
      for (std::size_t j = 0; j < a.size(); ++j) sum += Scalar(a[j]) * (*k[j])[i];
      y[i] = x[i] + Scalar(h) * sum;
    }
  }

  // max_i |v_i| / (atol + rtol |x_i|): v measured against the tolerances at state x. Below 1
  // it is within them.
  static double scaled_norm(const State& v, const State& x, double atol, double rtol) {
    double norm = 0.0;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      norm = max_or_nan(norm, std::abs(double(v[i])) / (atol + rtol * std::abs(double(x[i]))));
    }
    return norm;
  }

  // The error of an embedded Runge-Kutta pair as a step controller reads it:
  //   max_i |y_i - z_i| / (atol + rtol max(|x_i|, |y_i|))
  // with y the step's solution, z the embedded one and x the state the step began from. A
  // step is accepted when it is at most 1. The max norm (odeint's choice too) is what
  // ColumnAlgebra can reduce identically on any number of threads.
  static double error_ratio(const State& y, const State& z, const State& x, double atol, double rtol) {
    double norm = 0.0;
    for (Eigen::Index i = 0; i < y.size(); ++i) norm = max_or_nan(norm, scaled_difference(y[i] - z[i], x[i], y[i], atol, rtol));
    return norm;
  }

  // error_ratio(y, z, x) for the embedded solution z = x + h sum_j b_hat_j k_j of a step whose
  // solution y took the weights b, without forming z: y - z = h sum_j (b_j - b_hat_j) k_j, one
  // pass where forming z and comparing would take two.
  static double embedded_error_ratio(const State& y, const State& x, double h, std::span<const double> b,
                                     std::span<const double> b_hat, std::span<const State* const> k, double atol,
                                     double rtol) {
    double norm = 0.0;
    if (embedded_error_fixed_count(norm, y, x, h, b, b_hat, k, atol, rtol, std::make_index_sequence<kUnrolledTerms>{})) {
      return norm;
    }
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      Scalar sum = 0;
      for (std::size_t j = 0; j < b.size(); ++j) sum += Scalar(b[j] - b_hat[j]) * (*k[j])[i];
      norm = max_or_nan(norm, scaled_difference(Scalar(h) * sum, x[i], y[i], atol, rtol));
    }
    return norm;
  }

  // y[py] += a k[pk]: one half of a second-order state updated from a half of another.
  static void add_part(State& y, Part py, double a, const State& k, Part pk) {
    auto dst = segment(y, py);
    dst += Scalar(a) * segment(k, pk);
  }

  static Scalar max_abs(const State& x) { return x.size() == 0 ? Scalar(0) : x.cwiseAbs().maxCoeff(); }

 private:
  static constexpr std::size_t kUnrolledTerms = 8;

  template <std::size_t M>
  static void combine_unrolled(State& y, const State& x, double h, std::span<const double> a,
                               std::span<const State* const> k) {
    [&]<std::size_t... J>(std::index_sequence<J...>) {
      y = x + Scalar(h) * (... + (Scalar(a[J]) * *k[J]));
    }(std::make_index_sequence<M>{});
  }

  // The unrolled combination for a.size() terms, if there is one. Direct calls, not a table
  // of pointers, so that a caller's loop can inline them (a flattened solver loop does).
  template <std::size_t... M>
  static bool combine_fixed_count(State& y, const State& x, double h, std::span<const double> a,
                                  std::span<const State* const> k, std::index_sequence<M...>) {
    return ((a.size() == M + 1 ? (combine_unrolled<M + 1>(y, x, h, a, k), true) : false) || ...);
  }

  // |d| / (atol + rtol max(|x|, |y|)): one entry of the error ratio, d its y - z.
  static double scaled_difference(Scalar d, Scalar x, Scalar y, double atol, double rtol) {
    return std::abs(double(d)) / (atol + rtol * std::max(std::abs(double(x)), std::abs(double(y))));
  }

  template <std::size_t M>
  static double embedded_error_unrolled(const State& y, const State& x, double h, std::span<const double> b,
                                        std::span<const double> b_hat, std::span<const State* const> k,
                                        double atol, double rtol) {
    std::array<Scalar, M> e;
    for (std::size_t j = 0; j < M; ++j) e[j] = Scalar(b[j] - b_hat[j]);
    double norm = 0.0;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      const Scalar d = [&]<std::size_t... J>(std::index_sequence<J...>) {
        return Scalar(h) * (... + (e[J] * (*k[J])[i]));
      }(std::make_index_sequence<M>{});
      norm = max_or_nan(norm, scaled_difference(d, x[i], y[i], atol, rtol));
    }
    return norm;
  }

  template <std::size_t... M>
  static bool embedded_error_fixed_count(double& norm, const State& y, const State& x, double h,
                                         std::span<const double> b, std::span<const double> b_hat,
                                         std::span<const State* const> k, double atol, double rtol,
                                         std::index_sequence<M...>) {
    return ((b.size() == M + 1 ? (norm = embedded_error_unrolled<M + 1>(y, x, h, b, b_hat, k, atol, rtol), true)
                               : false) ||
            ...);
  }

  template <class V>
  static auto segment(V& v, Part p) {
    const Eigen::Index half = v.size() / 2;
    switch (p) {
      case Part::position: return v.segment(0, half);
      case Part::velocity: return v.segment(half, half);
      default: return v.segment(0, v.size());
    }
  }
};

}  // namespace plume
