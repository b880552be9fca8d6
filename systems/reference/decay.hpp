#pragma once
// The lecture's stiffness example: x' = -k x, exact solution x(t) = x(0) e^{-k t}. Euler's
// update x <- (1 - hk) x oscillates once h > 1/k and diverges once h > 2/k: the step size
// is limited by the stiffness, not by the accuracy wanted.
#include <Eigen/Core>
#include <cmath>

#include "core/eigen_algebra.hpp"

namespace plume {

class DecayProblem {
 public:
  using Algebra = EigenAlgebra<double>;
  using State = Algebra::State;
  static constexpr bool second_order = false;

  explicit DecayProblem(double k, double x0 = 1.0) : k_(k), x0_(x0), x_(State::Constant(1, x0)) {}

  [[nodiscard]] std::size_t dimension() const { return 1; }
  [[nodiscard]] double time() const { return t_; }
  void set_time(double t) { t_ = t; }
  void get_state(State& x) const { x = x_; }
  void set_state(const State& x) { x_ = x; }
  void derivative(State& dx) const { dx = -k_ * x_; }

  [[nodiscard]] double value() const { return x_[0]; }
  [[nodiscard]] double exact(double t) const { return x0_ * std::exp(-k_ * t); }
  [[nodiscard]] double stiffness() const { return k_; }

 private:
  double k_;
  double x0_;
  State x_;
  double t_ = 0.0;
};

}  // namespace plume
