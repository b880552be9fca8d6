#pragma once
#include "core/butcher_tableau.hpp"
#include "core/ode_system.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

// The lecture's q-stage Runge-Kutta step from any explicit Butcher tableau:
//   k_i = f(x + h sum_{j<i} a_ij k_j, t + c_i h),   x(t+h) = x + h sum_i b_i k_i.
// Written once on the system's Algebra, so it steps Eigen vectors and particle pools alike.
// Stages beyond the last non-zero weight of b only serve an embedded error estimate and are
// skipped: Dormand-Prince at fixed steps costs six evaluations, not seven.
// The tableau must be valid (ButcherTableau::validate); workspace states: 0 the start
// state, 1 the stage state, 2.. the stage derivatives.
template <OdeSystem S>
void explicit_runge_kutta_step(const ButcherTableau& tableau, S& sys, double h,
                               SolverWorkspace<typename S::State>& w) {
  using A = typename S::Algebra;
  const std::size_t stages = tableau.solution_stages();
  auto& x0 = w.state(0, sys);
  auto& y = w.state(1, sys);
  const auto k = w.states(2, stages, sys);
  const double t = sys.time();
  sys.get_state(x0);
  sys.derivative(w.state(2, sys));  // c_1 = 0: the first stage is the start state
  for (std::size_t i = 1; i < stages; ++i) {
    A::combine_n(y, x0, h, std::span(tableau.a[i]).first(i), k.first(i));
    sys.set_state(y);
    sys.set_time(t + tableau.c[i] * h);
    sys.derivative(w.state(2 + i, sys));
  }
  A::combine_n(y, x0, h, std::span(tableau.b).first(stages), k);
  sys.set_state(y);
  sys.set_time(t + h);
}

}  // namespace plume
