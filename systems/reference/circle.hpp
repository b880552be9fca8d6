#pragma once
// The lecture's first example: x' = [[0, 1], [-1, 0]] x, whose exact solutions go round the
// origin on circles, x(t) = R(t) x(0) with R(t) = [[cos t, sin t], [-sin t, cos t]].
// Euler spirals outwards, its radius growing by sqrt(1 + h^2) a step, (1 + h^2)^(pi/h) a
// revolution; better methods stay on the circle longer. It is also the unit harmonic
// oscillator q' = p, p' = -q, so it is a second-order system: x[0] is the position and x[1]
// the velocity.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "systems/reference/reference_state.hpp"

namespace plume {

class CircleProblem : public ReferenceState {
 public:
  static constexpr bool second_order = true;

  explicit CircleProblem(double x0 = 1.0, double x1 = 0.0) : ReferenceState(2), initial_(2) {
    initial_ << x0, x1;
    x_ = initial_;
  }

  void derivative(State& dx) const {
    dx << x_[1], -x_[0];
  }
  void jacobian(Eigen::MatrixXd& j) const {
    j.resize(2, 2);
    j << 0.0, 1.0, -1.0, 0.0;
  }

  [[nodiscard]] State exact(double t) const {
    State x(2);
    x << initial_[0] * std::cos(t) + initial_[1] * std::sin(t),
        -initial_[0] * std::sin(t) + initial_[1] * std::cos(t);
    return x;
  }
  // q^2/2 + p^2/2: constant along exact solutions.
  [[nodiscard]] double energy() const { return 0.5 * x_.squaredNorm(); }

 private:
  State initial_;
};

}  // namespace plume
