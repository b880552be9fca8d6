#pragma once
#include "core/ode_system.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

// Symplectic (semi-implicit) Euler: kick the velocity with the acceleration at the start,
// then drift the position with the new velocity:
//   v(t+h) = v + h a(x, v, t);  x(t+h) = x + h v(t+h).
// First order, but it preserves phase-space area, so oscillators keep a bounded energy.
template <SecondOrderSystem S>
void symplectic_euler_step(S& sys, double h, SolverWorkspace<typename S::State>& w) {
  using A = typename S::Algebra;
  auto& k = w.state(1, sys);
  const double t = sys.time();
  sys.derivative(k);
  const auto kick_and_drift = [&](auto& x) {
    A::add_part(x, Part::velocity, h, k, Part::velocity);
    A::add_part(x, Part::position, h, x, Part::velocity);
  };
  if constexpr (InPlaceSystem<S>) {
    kick_and_drift(sys.state());
  } else {
    auto& x = w.state(0, sys);
    sys.get_state(x);
    kick_and_drift(x);
    sys.set_state(x);
  }
  sys.set_time(t + h);
}

}  // namespace plume
