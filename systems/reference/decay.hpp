#pragma once
// The lecture's stiffness example: x' = -k x, exact solution x(t) = x(0) e^{-k t}. Euler's
// update x <- (1 - hk) x oscillates once h > 1/k and diverges once h > 2/k: the step size
// is limited by the stiffness, not by the accuracy wanted. Implicit Euler's x <- x / (1 + hk)
// decays for every h.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "systems/reference/reference_state.hpp"

namespace plume {

class DecayProblem : public ReferenceState {
 public:
  static constexpr bool second_order = false;

  explicit DecayProblem(double k, double x0 = 1.0) : ReferenceState(State::Constant(1, x0)), k_(k), x0_(x0) {}

  void derivative(State& dx) const { dx = -k_ * x_; }
  void jacobian(Eigen::MatrixXd& j) const { j.setConstant(1, 1, -k_); }

  [[nodiscard]] double value() const { return x_[0]; }
  [[nodiscard]] State exact(double t) const { return State::Constant(1, x0_ * std::exp(-k_ * t)); }
  [[nodiscard]] double stiffness() const { return k_; }

 private:
  double k_;
  double x0_;
};

}  // namespace plume
