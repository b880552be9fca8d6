#pragma once
// The state every reference problem keeps: a flat vector of doubles and the time, behind the
// lecture's solver interface (dimension, get/set state, get/set time). A problem derives from
// it and adds its derivative (and, for implicit Euler, its Jacobian) and its exact solution.
#include <Eigen/Core>
#include <cstddef>
#include <utility>

#include "core/eigen_algebra.hpp"

namespace plume {

class ReferenceState {
 public:
  using Algebra = EigenAlgebra<double>;
  using State = Algebra::State;

  [[nodiscard]] std::size_t dimension() const { return static_cast<std::size_t>(x_.size()); }
  [[nodiscard]] double time() const { return t_; }
  void set_time(double t) { t_ = t; }
  void get_state(State& x) const { x = x_; }
  void set_state(const State& x) { x_ = x; }
  // The state in place (core/ode_system.hpp's InPlaceSystem): multi-stage solvers write
  // their trial states straight into it instead of through a copy a stage.
  State& state() { return x_; }

 protected:
  explicit ReferenceState(Eigen::Index dimension) : x_(State::Zero(dimension)) {}
  explicit ReferenceState(State x) : x_(std::move(x)) {}

  State x_;
  double t_ = 0.0;
};

}  // namespace plume
