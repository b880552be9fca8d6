#pragma once
#include "core/integrators/set_combined_state.hpp"
#include "core/ode_system.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

// Classic fourth-order Runge-Kutta:
//   k1 = f(x, t)             k2 = f(x + h/2 k1, t + h/2)
//   k3 = f(x + h/2 k2, t + h/2)   k4 = f(x + h k3, t + h)
//   x(t+h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4)
template <OdeSystem S>
void runge_kutta4_step(S& sys, double h, SolverWorkspace<typename S::State>& w) {
  auto& x0 = w.state(0, sys);
  auto& k1 = w.state(1, sys);
  auto& k2 = w.state(2, sys);
  auto& k3 = w.state(3, sys);
  auto& k4 = w.state(4, sys);
  auto& y = w.state(5, sys);
  const double t = sys.time();
  sys.get_state(x0);
  sys.derivative(k1);
  set_combined_state<S, 1>(sys, y, x0, {0.5 * h}, {&k1});
  sys.set_time(t + 0.5 * h);
  sys.derivative(k2);
  set_combined_state<S, 1>(sys, y, x0, {0.5 * h}, {&k2});
  sys.derivative(k3);
  set_combined_state<S, 1>(sys, y, x0, {h}, {&k3});
  sys.set_time(t + h);
  sys.derivative(k4);
  set_combined_state<S, 4>(sys, y, x0, {h / 6, h / 3, h / 3, h / 6}, {&k1, &k2, &k3, &k4});
}

}  // namespace plume
