#pragma once
// An OdeSystem that forwards to another and counts its derivative evaluations, the unit a
// solver's cost is measured in: the accuracy study reports it for every method alike.
#include <cstddef>

#include "core/ode_system.hpp"

namespace plume {

template <OdeSystem S>
class CountingSystem {
 public:
  using State = typename S::State;
  using Algebra = typename S::Algebra;
  static constexpr bool second_order = SecondOrderSystem<S>;

  explicit CountingSystem(S& inner) : inner_(&inner) {}

  [[nodiscard]] std::size_t dimension() const { return inner_->dimension(); }
  [[nodiscard]] double time() const { return inner_->time(); }
  void set_time(double t) { inner_->set_time(t); }
  void get_state(State& x) const { inner_->get_state(x); }
  void set_state(const State& x) { inner_->set_state(x); }
  // The inner system's state in place, where it hands it out (an InPlaceSystem).
  State& state()
    requires InPlaceSystem<S>
  {
    return inner_->state();
  }
  void derivative(State& dx) {
    ++evaluations_;
    inner_->derivative(dx);
  }
  // The inner system's Jacobian, where it has one (implicit solvers look for it).
  template <class Matrix>
    requires requires(const S& s, Matrix& j) { s.jacobian(j); }
  void jacobian(Matrix& j) const {
    inner_->jacobian(j);
  }

  [[nodiscard]] std::size_t evaluations() const noexcept { return evaluations_; }

 private:
  S* inner_;
  std::size_t evaluations_ = 0;
};

}  // namespace plume
