#pragma once
#include "core/ode_system.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

// Velocity Verlet (kick-drift-kick):
//   v' = v + h/2 a(x, v, t);  x(t+h) = x + h v';  v(t+h) = v' + h/2 a(x(t+h), v*, t+h).
// For forces that depend only on position this is the classic second-order symplectic
// method. Drag and wind also depend on velocity, and there the closing kick would want the
// unknown v(t+h); evaluating it at v' would cost an order, so it uses the Euler prediction
// v* = v + h a(x, v, t) instead, which keeps the method second order for every force.
// The closing acceleration is not reused next step: colliders and emitters change the state
// between steps.
template <SecondOrderSystem S>
void velocity_verlet_step(S& sys, double h, SolverWorkspace<typename S::State>& w) {
  using A = typename S::Algebra;
  auto& x = w.state(0, sys);
  auto& k = w.state(1, sys);
  auto& predicted = w.state(2, sys);
  const double t = sys.time();
  sys.derivative(k);
  sys.get_state(x);
  A::add_part(x, Part::velocity, 0.5 * h, k, Part::velocity);
  A::add_part(x, Part::position, h, x, Part::velocity);
  A::copy(predicted, x);
  A::add_part(predicted, Part::velocity, 0.5 * h, k, Part::velocity);
  sys.set_state(predicted);
  sys.set_time(t + h);
  sys.derivative(k);
  A::add_part(x, Part::velocity, 0.5 * h, k, Part::velocity);
  sys.set_state(x);
}

}  // namespace plume
