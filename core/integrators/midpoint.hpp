#pragma once
#include "core/integrators/set_combined_state.hpp"
#include "core/ode_system.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

// The lecture's midpoint method: take half an Euler step, evaluate f there, and use that
// slope for the whole step. k1 = f(x, t); k2 = f(x + h/2 k1, t + h/2); x += h k2. Second order.
template <OdeSystem S>
void midpoint_step(S& sys, double h, SolverWorkspace<typename S::State>& w) {
  auto& x0 = w.state(0, sys);
  auto& k = w.state(1, sys);
  auto& y = w.state(2, sys);
  const double t = sys.time();
  sys.get_state(x0);
  sys.derivative(k);
  set_combined_state<S, 1>(sys, y, x0, {0.5 * h}, {&k});
  sys.set_time(t + 0.5 * h);
  sys.derivative(k);
  set_combined_state<S, 1>(sys, y, x0, {h}, {&k});
  sys.set_time(t + h);
}

}  // namespace plume
