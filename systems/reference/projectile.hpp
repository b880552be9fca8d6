#pragma once
// A 3D projectile of unit mass under gravity g and linear drag f = -b v:
//   x'' = g - b x'.
// The velocity relaxes towards the terminal velocity v_inf = g / b:
//   v(t) = v_inf + (v(0) - v_inf) e^{-bt}
//   x(t) = x(0) + v_inf t + (v(0) - v_inf) (1 - e^{-bt}) / b,
// with 1 - e^{-bt} written as -expm1(-bt) so that small bt keeps its digits. A second-order
// system: x[0..2] the position, x[3..5] the velocity.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "systems/reference/reference_state.hpp"

namespace plume {

class ProjectileProblem : public ReferenceState {
 public:
  static constexpr bool second_order = true;

  ProjectileProblem(const Eigen::Vector3d& gravity, double drag, const Eigen::Vector3d& x0,
                    const Eigen::Vector3d& v0)
      : ReferenceState(6), g_(gravity), b_(drag), x0_(x0), v0_(v0) {
    if (!(drag > 0.0)) throw std::invalid_argument("ProjectileProblem needs a positive drag coefficient");
    x_.head<3>() = x0;
    x_.tail<3>() = v0;
  }

  void derivative(State& dx) const {
    dx.head<3>() = x_.tail<3>();
    dx.tail<3>() = g_ - b_ * x_.tail<3>();
  }
  void jacobian(Eigen::MatrixXd& j) const {
    j.setZero(6, 6);
    j.topRightCorner<3, 3>().setIdentity();
    j.bottomRightCorner<3, 3>().diagonal().setConstant(-b_);
  }

  [[nodiscard]] State exact(double t) const {
    const Eigen::Vector3d terminal = g_ / b_;
    const double relaxed = -std::expm1(-b_ * t);  // 1 - e^{-bt}
    State x(6);
    x.head<3>() = x0_ + terminal * t + (v0_ - terminal) * (relaxed / b_);
    x.tail<3>() = terminal + (v0_ - terminal) * std::exp(-b_ * t);
    return x;
  }

 private:
  Eigen::Vector3d g_;
  double b_;
  Eigen::Vector3d x0_;
  Eigen::Vector3d v0_;
};

}  // namespace plume
