#pragma once
// BDF2, the second-order backward difference formula, for systems whose state is an Eigen
// vector of doubles (the reference problems of `plume accuracy`). At a fixed step h it
// solves
//
//     x_{n+1} = (4 x_n - x_{n-1}) / 3 + (2h/3) f(x_{n+1}, t + h),
//
// which is an implicit Euler step of 2h/3 taken from x^ = (4 x_n - x_{n-1}) / 3 at time
// t + h/3: the same Newton iteration (implicit_euler.hpp) solves it. Its local error is
// -(2/9) h^3 x''' , so it converges at order 2; it is A-stable and L-stable like implicit
// Euler, but on an undamped oscillator of frequency w it shrinks the amplitude by only
// ~(wh)^4 / 4 a step where implicit Euler's shrinks it by ~(wh)^2 / 2.
//
// BDF2 needs the state one step back. The first step, and any step after the system was
// moved by something else (another method, a change of h, a state set from outside), is
// bootstrapped with implicit Euler: the history counts only when the system stands exactly
// where the last BDF2 step left it, at the same h.
#include <Eigen/Core>

#include <cmath>
#include <limits>

#include "core/integrators/implicit_euler.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

// What BDF2 keeps between steps: the Newton matrices, and its history.
struct Bdf2Scratch {
  ImplicitEulerScratch newton;
  Eigen::VectorXd previous;  // x_{n-1}
  Eigen::VectorXd last;      // x_n: where the last step left the system
  double step = 0.0;         // the h of the last step; 0 before one
  double time = std::numeric_limits<double>::quiet_NaN();  // where the last step ended
};

// One BDF2 step of h (implicit Euler when the history does not hold). Throws as
// implicit_euler_step does, leaving the system at its start. Workspace states: those of
// implicit_euler_step, and 7 for x_n.
template <EigenStateSystem S>
void bdf2_step(S& sys, double h, SolverWorkspace<Eigen::VectorXd>& w, const ImplicitEulerOptions& o = {}) {
  Bdf2Scratch& s = w.template solver_scratch<Bdf2Scratch>();
  Eigen::VectorXd& x = w.state(7, sys);
  const double t = sys.time();
  sys.get_state(x);
  const bool history = s.step == h && s.time == t && s.last.size() == x.size() && s.last == x;
  if (history) {
    s.last = (4.0 * x - s.previous) / 3.0;  // x^, in place of x_n until the step is taken
    sys.set_state(s.last);
    sys.set_time(t + h / 3.0);
    try {
      implicit_euler_step(sys, 2.0 * h / 3.0, w, s.newton, o);
    } catch (...) {
      sys.set_state(x);
      sys.set_time(t);
      s.step = 0.0;
      throw;
    }
  } else {
    implicit_euler_step(sys, h, w, s.newton, o);
  }
  sys.set_time(t + h);
  s.previous = x;
  sys.get_state(s.last);
  s.step = h;
  s.time = sys.time();
}

}  // namespace plume
