#pragma once
// A unit mass on a damped spring: x'' = -k x - c x'. Underdamped (c^2 < 4k), it rings down
// at the damped frequency w = sqrt(k - g^2) inside the envelope e^{-g t}, g = c/2:
//   x(t) = e^{-g t} (A cos wt + B sin wt),   A = x(0),  B = (v(0) + g x(0)) / w
//   v(t) = e^{-g t} ((w B - g A) cos wt - (w A + g B) sin wt).
// A second-order system: x[0] is the position and x[1] the velocity.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "systems/reference/reference_state.hpp"

namespace plume {

class DampedSpringProblem : public ReferenceState {
 public:
  static constexpr bool second_order = true;

  DampedSpringProblem(double stiffness, double damping, double x0 = 1.0, double v0 = 0.0)
      : ReferenceState(2), k_(stiffness), c_(damping), initial_(2) {
    if (!(stiffness > 0.0 && damping >= 0.0 && damping * damping < 4.0 * stiffness)) {
      throw std::invalid_argument("DampedSpringProblem needs k > 0 and 0 <= c < 2 sqrt(k) (underdamped)");
    }
    initial_ << x0, v0;
    x_ = initial_;
  }

  void derivative(State& dx) const { dx << x_[1], -k_ * x_[0] - c_ * x_[1]; }
  void jacobian(Eigen::MatrixXd& j) const {
    j.resize(2, 2);
    j << 0.0, 1.0, -k_, -c_;
  }

  [[nodiscard]] State exact(double t) const {
    const double g = 0.5 * c_;
    const double w = std::sqrt(k_ - g * g);
    const double a = initial_[0];
    const double b = (initial_[1] + g * initial_[0]) / w;
    const double envelope = std::exp(-g * t);
    const double cs = std::cos(w * t), sn = std::sin(w * t);
    State x(2);
    x << envelope * (a * cs + b * sn), envelope * ((w * b - g * a) * cs - (w * a + g * b) * sn);
    return x;
  }
  // v^2/2 + k x^2/2, which the damping drains at the rate c v^2.
  [[nodiscard]] double energy() const { return 0.5 * x_[1] * x_[1] + 0.5 * k_ * x_[0] * x_[0]; }

 private:
  double k_;
  double c_;
  State initial_;
};

}  // namespace plume
