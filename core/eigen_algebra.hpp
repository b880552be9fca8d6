#pragma once
// Solver arithmetic on a flat Eigen vector: the algebra of small double-precision systems
// (reference problems, accuracy studies). A second-order state of dimension 2m holds the
// positions in its first m entries and the velocities in the last m.
#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "core/ode_system.hpp"

namespace plume {

template <class Scalar>
struct EigenAlgebra {
  using State = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  static void resize(State& s, std::size_t dimension) {
    if (static_cast<std::size_t>(s.size()) != dimension) s.resize(static_cast<Eigen::Index>(dimension));
  }
  static void copy(State& y, const State& x) { y = x; }

  // y = x + sum_j a_j k_j, evaluated in one pass over the entries.
  template <std::size_t M>
  static void combine(State& y, const State& x, const std::array<double, M>& a,
                      const std::array<const State*, M>& k) {
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      Scalar sum = 0;
      for (std::size_t j = 0; j < M; ++j) sum += Scalar(a[j]) * (*k[j])[i];
      y[i] = x[i] + sum;
    }
  }

  // y[py] += a k[pk]: one half of a second-order state updated from a half of another.
  static void add_part(State& y, Part py, double a, const State& k, Part pk) {
    auto dst = segment(y, py);
    dst += Scalar(a) * segment(k, pk);
  }

  static Scalar max_abs(const State& x) { return x.size() == 0 ? Scalar(0) : x.cwiseAbs().maxCoeff(); }

 private:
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
