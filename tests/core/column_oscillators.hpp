#pragma once
// A test system on particle-pool columns: independent unit oscillators x'' = -x, position
// column c paired with velocity column c + 3, so solvers can be checked on ColumnAlgebra.
#include <cstddef>

#include "core/column_algebra.hpp"
#include "core/column_state.hpp"

namespace plume {

template <class Executor>
class ColumnOscillators {
 public:
  using State = ColumnState<float>;
  using Algebra = ColumnAlgebra<float, Executor>;
  static constexpr bool second_order = true;

  explicit ColumnOscillators(std::size_t n) : x_(n) {
    for (std::size_t c = 0; c < State::kColumns; ++c) {
      for (std::size_t i = 0; i < n; ++i) x_.column(c)[i] = 0.001f * static_cast<float>((i * 7 + c * 13) % 1000);
    }
  }
  [[nodiscard]] std::size_t dimension() const { return x_.dimension(); }
  [[nodiscard]] double time() const { return t_; }
  void set_time(double t) { t_ = t; }
  void get_state(State& x) const { Algebra::copy(x, x_); }
  void set_state(const State& x) { Algebra::copy(x_, x); }
  void derivative(State& dx) const {
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t i = 0; i < x_.size(); ++i) {
        dx.column(c)[i] = x_.column(c + 3)[i];
        dx.column(c + 3)[i] = -x_.column(c)[i];
      }
    }
  }
  [[nodiscard]] const State& state() const { return x_; }

 private:
  State x_;
  double t_ = 0.0;
};

}  // namespace plume
