#pragma once
#include "core/ode_system.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

// The lecture's Euler step: x(t+h) = x(t) + h f(x, t). First order; on x' = -kx it
// oscillates for h > 1/k and diverges for h > 2/k.
template <OdeSystem S>
void explicit_euler_step(S& sys, double h, SolverWorkspace<typename S::State>& w) {
  using A = typename S::Algebra;
  auto& k = w.state(1, sys);
  const double t = sys.time();
  sys.derivative(k);
  if constexpr (InPlaceSystem<S>) {
    A::template combine<1>(sys.state(), sys.state(), {h}, {&k});
  } else {
    auto& x = w.state(0, sys);
    sys.get_state(x);
    A::template combine<1>(x, x, {h}, {&k});
    sys.set_state(x);
  }
  sys.set_time(t + h);
}

}  // namespace plume
