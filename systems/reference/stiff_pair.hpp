#pragma once
// The stiff linear pair
//   x0' = -101 x0 - 100 x1,   x1' = x0,
// x' = A x with eigenvalues -1 and -100: a slow mode that sets the accuracy wanted and a
// fast one that sets the stability limit of explicit methods (Euler needs h < 2/100). With
// the eigenvectors (-1, 1) and (-100, 1) the matrix exponential is
//   e^{At} = ( e^{-t} [[-1, -100], [1, 100]] + e^{-100t} [[100, 100], [-1, -1]] ) / 99,
// and x(t) = e^{At} x(0).
#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "systems/reference/reference_state.hpp"

namespace plume {

class StiffPairProblem : public ReferenceState {
 public:
  static constexpr bool second_order = false;

  explicit StiffPairProblem(double x0 = 0.0, double x1 = 1.0) : ReferenceState(2), initial_(2) {
    initial_ << x0, x1;
    x_ = initial_;
  }

  void derivative(State& dx) const { dx << -101.0 * x_[0] - 100.0 * x_[1], x_[0]; }
  void jacobian(Eigen::MatrixXd& j) const {
    j.resize(2, 2);
    j << -101.0, -100.0, 1.0, 0.0;
  }

  [[nodiscard]] State exact(double t) const {
    Eigen::Matrix2d slow, fast;
    slow << -1.0, -100.0, 1.0, 100.0;
    fast << 100.0, 100.0, -1.0, -1.0;
    const Eigen::Matrix2d propagator = (std::exp(-t) * slow + std::exp(-100.0 * t) * fast) / 99.0;
    return propagator * initial_;
  }

 private:
  State initial_;
};

}  // namespace plume
