#pragma once
#include <array>
#include <cstddef>

#include "core/ode_system.hpp"

namespace plume {

// Sets the system's state to x + sum_j a_j k_j, the trial or final state of a multi-stage
// step. An InPlaceSystem gets it written straight into its state; any other system through
// the scratch state y and set_state. Both give the same bits.
template <OdeSystem S, std::size_t M>
void set_combined_state(S& sys, typename S::State& y, const typename S::State& x, const std::array<double, M>& a,
                        const std::array<const typename S::State*, M>& k) {
  using A = typename S::Algebra;
  if constexpr (InPlaceSystem<S>) {
    A::template combine<M>(sys.state(), x, a, k);
  } else {
    A::template combine<M>(y, x, a, k);
    sys.set_state(y);
  }
}

}  // namespace plume
