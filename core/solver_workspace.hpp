#pragma once
// The scratch states a solver needs (stage derivatives, trial states), kept between steps
// so that stepping never allocates once the first step has sized them.
#include <cstddef>
#include <deque>

namespace plume {

template <class State>
class SolverWorkspace {
 public:
  // The i-th scratch state, sized to the system's dimension. Allocates only on first use
  // or when the system grew.
  template <class System>
  State& state(std::size_t i, const System& system) {
    if (i >= states_.size()) states_.resize(i + 1);
    System::Algebra::resize(states_[i], system.dimension());
    return states_[i];
  }

 private:
  std::deque<State> states_;  // growing a deque keeps references to earlier states valid
};

}  // namespace plume
