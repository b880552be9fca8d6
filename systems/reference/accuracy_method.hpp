#pragma once
// The ways the accuracy study integrates a reference problem, each under the name the
// `plume accuracy` command takes: Plume's fixed-step integrators, any explicit tableau at
// fixed steps, the embedded pairs with adaptive steps, and Boost.Odeint's runge_kutta4 and
// controlled runge_kutta_dopri5 as peers of Plume's rk4 and dopri54.
#include <span>
#include <string>
#include <string_view>

#include "core/butcher_tableau.hpp"
#include "core/integrator.hpp"

namespace plume {

struct AccuracyMethod {
  enum class Kind {
    integrator,     // step(integrator, ...) at fixed steps
    tableau,        // explicit_runge_kutta_step(tableau, ...) at fixed steps
    adaptive,       // integrate_adaptive(tableau, ...) to a tolerance
    odeint_rk4,     // Boost.Odeint runge_kutta4 at fixed steps
    odeint_dopri5,  // Boost.Odeint controlled runge_kutta_dopri5 to a tolerance
  };

  std::string name;
  Kind kind = Kind::integrator;
  Integrator integrator = Integrator::euler;  // kind integrator
  ButcherTableau tableau;                     // kinds tableau and adaptive
  std::string peer_of;                        // an Odeint method: the Plume method it is measured against

  // Steps to a tolerance (a run per --tol) rather than at a fixed step (a run per --dt).
  [[nodiscard]] bool adaptive() const noexcept { return kind == Kind::adaptive || kind == Kind::odeint_dopri5; }
  // Implicit Euler and BDF2: the methods whose numerical damping `plume accuracy` reports.
  [[nodiscard]] bool implicit() const noexcept {
    return kind == Kind::integrator && (integrator == Integrator::implicit_euler || integrator == Integrator::bdf2);
  }
  [[nodiscard]] bool needs_second_order() const noexcept {
    return kind == Kind::integrator && plume::needs_second_order(integrator);
  }
};

// A fixed-step method of the tableau, named by it.
AccuracyMethod tableau_method(const ButcherTableau& tableau);
// An adaptive method of the embedded pair, named by it.
AccuracyMethod adaptive_method(const ButcherTableau& pair);

// Every built-in method: euler, midpoint, heun, ralston, kutta3, rk4, rk38, dopri5 (the
// Dormand-Prince 5th-order solution at fixed steps), symplectic_euler, verlet,
// implicit_euler, bdf2, bs32 and dopri54 (adaptive), odeint_rk4, odeint_dopri5.
std::span<const AccuracyMethod> accuracy_methods();
const AccuracyMethod* find_accuracy_method(std::string_view name);

}  // namespace plume
